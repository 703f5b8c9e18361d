#pragma once
/// \file
/// The actor-disturber-critic's policy (3.11-3.14) and the actor-critic's (no disturber):
/// linear-in-parameters actor A_u(x) and disturber A_w(x) with output functions s_u, s_w,
///   u = s_u(A_u(x) + n_u),  w = s_w(A_w(x) + n_w)                   (3.11, 3.12)
///   v^u ← v^u + Δt η_u δ n^u ∂A_u/∂v^u,  v^w ← v^w - Δt η_w δ n^w ∂A_w/∂v^w   (3.13, 3.14)

#include <optional>
#include <stdexcept>
#include <utility>

#include "rrl/approx/features.h"
#include "rrl/learn/settings.h"

namespace rrl::learn {

/// s(z + n) or s(z + k n) with k = S''(0) (1 for identity outputs), as `placement` says.
template <class Output>
double with_noise(NoisePlacement placement, double z, double noise, double curvature,
                  const Output& s) {
  return placement == NoisePlacement::kInsideOutput ? s(z + noise) : s(z + curvature * noise);
}

/// What the actor-disturber family reads of the settings.
struct ActorDisturberParameters {
  NoisePlacement noise = NoisePlacement::kOnAction;
  ActorOutput output = ActorOutput::kGreedyInverse;
  bool disturbed = true;  ///< the actor-disturber-critic (robust); false: the actor-critic
  double dt = 0.01, eta_u = 5.0, eta_w = 5.0;

  static ActorDisturberParameters of(const LearnerSettings& s) {
    return {s.noise, s.actor_output, s.scheme == Scheme::kActorDisturberCritic,
            s.dt,    s.eta_u,        s.eta_w};
  }
};

/// `Task` gives the costs S_i, Ω_j whose derivatives define greedy-inverse outputs; `Actor`
/// meets the approximator concept (approx/features.h) and takes the state. It acts from the
/// critic's features, is charged for the actions taken (3.3) and learns from δ (3.13, 3.14).
template <class Task, class Actor, int m, int l>
class ActorDisturberPolicy {
 public:
  using Noise = Eigen::Matrix<double, m, 1>;
  using DisturbanceNoise = Eigen::Matrix<double, l, 1>;

  /// `disturber` may be std::nullopt (actor-critic); `critic` decides which of the two read the
  /// critic's features (shares_features).
  template <class Critic>
  ActorDisturberPolicy(std::optional<Actor> actor, std::optional<Actor> disturber,
                       const Critic& critic, const ActorDisturberParameters& p)
      : actor_(std::move(actor)), disturber_(std::move(disturber)), p_(p) {
    // An actor or disturber on the critic's grid and window reads the critic's features at x
    // instead of computing its own (every task here).
    // Unqualified after the using-declaration, so that an overload for the approximators' own
    // pair (NGnet's, approx/ngnet.h, or a user's) is found by argument-dependent lookup.
    using approx::shares_features;
    actor_shares_ = actor_ && shares_features(critic, *actor_);
    disturber_shares_ = disturber_ && shares_features(critic, *disturber_);
    if (actor_) psi_u_ = actor_->make_features();
    if (disturber_) psi_w_ = disturber_->make_features();
  }

  const Actor* actor() const { return actor_ ? &*actor_ : nullptr; }
  Actor* actor() { return actor_ ? &*actor_ : nullptr; }
  const Actor* disturber() const { return disturber_ ? &*disturber_ : nullptr; }
  Actor* disturber() { return disturber_ ? &*disturber_ : nullptr; }
  /// Whether the disturber acts (the actor-disturber-critic).
  bool robust() const { return p_.disturbed; }
  /// What the reward charges (3.3): the actions taken, noise included, which the updates (3.13,
  /// 3.14) correlate with δ (docs/DEVIATIONS.md#charge_noise).
  template <class Control, class Disturbance>
  std::pair<const Control*, const Disturbance*> charged(const Control& u,
                                                        const Disturbance& w) const {
    return {&u, &w};
  }

  /// The action at x, whose critic features are `phi`, with noise nu, nw; `robust`: whether the
  /// disturber acts (else w = 0). Keeps the actor's and disturber's own features for learn().
  template <class Control, class Disturbance>
  void act(const Task& task, const double* x, const approx::Features& phi, bool robust,
           const Noise& nu, const DisturbanceNoise& nw, Control* u, Disturbance* w) {
    act(task, x, phi, robust, nu, nw, u, w, &psi_u_, &psi_w_);
  }
  /// The same with psi_u, psi_w as the scratch of features not shared with the critic (a
  /// query's: the policy is left as it was).
  template <class Control, class Disturbance>
  void act(const Task& task, const double* x, const approx::Features& phi, bool robust,
           const Noise& nu, const DisturbanceNoise& nw, Control* u, Disturbance* w,
           approx::Features* psi_u, approx::Features* psi_w) const {
    if (!actor_shares_) actor_->features(x, psi_u, false);
    const approx::Features& fu = actor_shares_ ? phi : *psi_u;
    for (int i = 0; i < m; ++i)  // (3.11, D.3)
      (*u)[i] = task.control_cost[i].admissible(
          with_noise(p_.noise, actor_->value(fu, i), nu[i], curvature_u(task, i),
                     [&](double z) { return output_u(task, i, z); }));
    if (robust && !disturber_shares_) disturber_->features(x, psi_w, false);
    const approx::Features& fw = disturber_shares_ ? phi : *psi_w;
    for (int j = 0; j < l; ++j)  // (3.12, D.4)
      (*w)[j] = robust ? task.disturbance_cost[j].admissible(with_noise(
                             p_.noise, disturber_->value(fw, j), nw[j], curvature_w(task, j),
                             [&](double z) { return output_w(task, j, z); }))
                       : 0.0;
  }
  /// Features for act()'s query form: the actor's and the disturber's (empty without one).
  approx::Features make_actor_features() const {
    return actor_ ? actor_->make_features() : approx::Features{};
  }
  approx::Features make_disturber_features() const {
    return disturber_ ? disturber_->make_features() : approx::Features{};
  }

  /// (3.13, 3.14) for the transition from the state of the last act(), whose critic features
  /// are still `phi` and whose action was (u, w) with noise (nu, nw). They correlate δ with the
  /// perturbation of A(x) before s: with the noise on the action that is s⁻¹(u) - A(x), not the
  /// action noise.
  template <class Control, class Disturbance>
  void learn(const Task& task, const approx::Features& phi, double td, const Control& u,
             const Disturbance& w, Noise nu, DisturbanceNoise nw) {
    const bool disturbed = p_.disturbed;
    if (p_.noise == NoisePlacement::kOnAction) {
      for (int i = 0; i < m; ++i)
        nu[i] = input_u(task, i, u[i]) - actor_->value(actor_features(phi), i);
      if (disturbed)
        for (int j = 0; j < l; ++j)
          nw[j] = input_w(task, j, w[j]) - disturber_->value(disturber_features(phi), j);
    }
    for (int i = 0; i < m; ++i) {
      const double gain = p_.dt * p_.eta_u * td * nu[i];
      const approx::Features& psi = actor_features(phi);
      for (int j = 0; j < psi.active; ++j) actor_->weights()(i, psi.index[j]) += gain * psi.b[j];
    }
    if (!disturbed) return;
    for (int k = 0; k < l; ++k) {
      const double gain = -p_.dt * p_.eta_w * td * nw[k];
      const approx::Features& psi = disturber_features(phi);
      for (int j = 0; j < psi.active; ++j)
        disturber_->weights()(k, psi.index[j]) += gain * psi.b[j];
    }
  }

 private:
  // The actor's and disturber's features at the state of the last act(), whose critic features
  // are phi.
  const approx::Features& actor_features(const approx::Features& phi) const {
    return actor_shares_ ? phi : psi_u_;
  }
  const approx::Features& disturber_features(const approx::Features& phi) const {
    return disturber_shares_ ? phi : psi_w_;
  }

  bool identity() const { return p_.output == ActorOutput::kIdentity; }
  // s_u⁻¹ and s_w⁻¹: the cost derivative S' (Ω') for greedy-inverse outputs, else identity.
  double input_u(const Task& t, int i, double a) const {
    return identity() ? a : t.control_cost[i].derivative(a);
  }
  double input_w(const Task& t, int j, double a) const {
    return identity() ? a : t.disturbance_cost[j].derivative(a);
  }
  // The inverse slope at 0 of the output functions.
  double curvature_u(const Task& t, int i) const {
    return identity() ? 1.0 : t.control_cost[i].curvature();
  }
  double curvature_w(const Task& t, int j) const {
    return identity() ? 1.0 : t.disturbance_cost[j].curvature();
  }
  double output_u(const Task& t, int i, double z) const {
    return identity() ? z : t.control_cost[i].greedy(z);
  }
  double output_w(const Task& t, int j, double z) const {
    return identity() ? z : t.disturbance_cost[j].greedy(z);
  }

  std::optional<Actor> actor_, disturber_;
  ActorDisturberParameters p_;
  approx::Features psi_u_, psi_w_;
  bool actor_shares_ = false, disturber_shares_ = false;
};

}  // namespace rrl::learn
