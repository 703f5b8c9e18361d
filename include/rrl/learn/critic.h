#pragma once
/// \file
/// The TD critic (3.7-3.10): a linear-in-parameters approximator of V, its eligibility trace and
/// the features of the current and the next state. Over the transition x_k → x_{k+1} with
/// augmented reward q_k (Euler steps of the learning dynamics,
/// docs/PAPER_NOTES.md#td-discretisation):
///   δ_k = q_k - V(x_{k+1})/τ + (V(x_{k+1}) - V(x_k))/Δt          (3.7)
///   e ← (1 - Δt/κ) e + Δt ∂V(x_k)/∂v                              (3.10)
///   v ← v + Δt η δ_k e                                              (3.9)
/// Both values in δ_k use the current weights; the lazy trace (trace.h) makes a step cost
/// O(active features).

#include <stdexcept>
#include <type_traits>
#include <utility>

#include "rrl/approx/feature_energy.h"
#include "rrl/approx/features.h"
#include "rrl/learn/settings.h"
#include "rrl/learn/trace.h"

namespace rrl::learn {

namespace internal {
template <class Approx, class = void>
struct HasFeatureEnergy : std::false_type {};
template <class Approx>
struct HasFeatureEnergy<
    Approx, std::void_t<decltype(approx::mean_feature_energy(std::declval<const Approx&>()))>>
    : std::true_type {};
}  // namespace internal

/// The critic's learning rate η (3.9) that the settings' eta and eta_rule give for `critic`:
/// eta itself, or eta / E|φ|² (EtaRule::kFeatureEnergy, for approximators with bounded features
/// whose mean energy approx/feature_energy.h knows, i.e. the NGnet).
template <class Approx>
double critic_rate(const LearnerSettings& s, const Approx& critic) {
  if (s.eta_rule == EtaRule::kFixed) return s.eta;
  if constexpr (internal::HasFeatureEnergy<Approx>::value) {
    return s.eta / approx::mean_feature_energy(critic);
  } else {
    throw std::invalid_argument(
        "setting eta_rule = feature_energy needs a critic of bounded features (an NGnet); "
        "this one needs eta_rule = fixed");
  }
}

template <class Approx, int n>
class TdCritic {
 public:
  /// `eta` and `tau` are η and τ; the trace decays by 1 - Δt/κ per step of Δt.
  TdCritic(Approx approx, double dt, double kappa, double eta, double tau)
      : approx_(std::move(approx)),
        trace_(approx_.size(), 1.0 - dt / kappa, dt),
        eta_(eta),
        step_scale_(dt * eta),
        tau_(tau) {
    phi_ = approx_.make_features();
    phi_next_ = approx_.make_features();
    // ∂V/∂x is read only through value_at (weighted_sums), so the approximator may store ∂φ/∂x
    // factored: the same numbers, a fraction of the memory traffic.
    phi_.factored_gradient = phi_next_.factored_gradient = true;
  }

  const Approx& approximator() const { return approx_; }
  Approx& approximator() { return approx_; }
  /// η, the learning rate (3.9).
  double rate() const { return eta_; }
  /// The features of the current state (an actor on the critic's grid reads them).
  const approx::Features& features() const { return phi_; }

  /// Start of a trial at x: a zero trace and the features of x (with ∂φ/∂x if `gradient`).
  void begin(const double* x, bool gradient) {
    trace_.reset();
    approx_.features(x, &phi_, gradient);
  }
  /// Moves to state x without learning (a greedy trial's step).
  void move_to(const double* x, bool gradient) { approx_.features(x, &phi_, gradient); }

  /// V at the current state with the weights as updated so far in this trial, and ∂V/∂x into
  /// `grad` unless it is null. One pass: each effective weight is read once for both.
  double value_at(double* grad) const { return value_at(phi_, grad); }
  /// The same at the state whose features are `f` (computed by features_at).
  double value_at(const approx::Features& f, double* grad) const {
    if (!grad) return value_of(f);
    const double* folded = approx_.weights().data();
    return approx::weighted_sums<n>(
        f, n, [&](int k) { return trace_.weight_of(folded, k); }, grad);
  }
  /// V(x_{k+1}) with the current weights; keeps its features for advance().
  double next_value(const double* next, bool gradient) {
    approx_.features(next, &phi_next_, gradient);
    return value_of(phi_next_);
  }
  /// (3.9, 3.10) with the TD error δ of the transition from the current state.
  void learn(double td) { trace_.step(phi_, step_scale_ * td, approx_.weights()); }
  /// The next state becomes the current one.
  void advance() { std::swap(phi_, phi_next_); }
  /// The terminal phase after a failure: `steps` updates at the frozen state with reward
  /// `reward` and V̇ = 0, δ = reward - V/τ.
  void learn_terminal(double reward, int steps) {
    for (int t = 0; t < steps; ++t) learn(reward - value_of(phi_) / tau_);
  }
  /// Writes every pending update into the weights (trace.h); true if they are all finite.
  bool fold() {
    trace_.fold(approx_.weights());
    return approx_.weights().allFinite();
  }

  // ---- queries: const, into a caller's features, callable during a trial ----

  /// Features for queries, laid out as the trial's (∂φ/∂x factored).
  approx::Features make_features() const {
    approx::Features f = approx_.make_features();
    f.factored_gradient = true;
    return f;
  }
  /// The features of x into `f`, with ∂φ/∂x if `gradient`.
  void features_at(const double* x, approx::Features* f, bool gradient) const {
    approx_.features(x, f, gradient);
  }
  /// V(x) with the weights as updated so far, `f` the scratch for x's features. Outside a trial
  /// (every update folded) it is the approximator's own value, which the outputs were always
  /// written with; within one, the lazy trace's pending updates count too.
  double value(const double* x, approx::Features* f) const {
    approx_.features(x, f, false);
    return trace_.pending() ? value_of(*f) : approx_.value(*f);
  }
  /// V(x) and ∂V/∂x into `grad`, `f` the scratch for x's features.
  double value_and_gradient(const double* x, double* grad, approx::Features* f) const {
    approx_.features(x, f);
    return value_at(*f, grad);
  }

  /// The heap memory of the trace [bytes]: two values per weight.
  double trace_bytes() const { return 2.0 * sizeof(double) * approx_.size(); }

 private:
  // V with the weights as updated so far in this trial (rows = 1: contiguous).
  double value_of(const approx::Features& f) const {
    return trace_.dot(approx_.weights().data(), f, f.b.data(), 1);
  }

  Approx approx_;
  LazyTdTrace trace_;
  approx::Features phi_, phi_next_;
  double eta_;
  double step_scale_;  // Δt η
  double tau_;
};

}  // namespace rrl::learn
