#pragma once
/// \file
/// The online dynamics model of the value-gradient policy (4.3-4.5, D.7-D.9): an approximator
/// f̂(x, u) of ẋ - ∂f/∂w w, learned from the measured ẋ = (x_{k+1} - x_k)/Δt, what a learner on
/// a real plant would see, and its input gain ∂f̂/∂u at u = 0.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <utility>

#include "rrl/approx/features.h"
#include "rrl/autodiff.h"

namespace rrl::learn {

/// `Approx` takes (x, u) (n + m inputs) and has n outputs.
template <class Approx, int n, int m>
class DynamicsModel {
 public:
  using State = Eigen::Matrix<double, n, 1>;
  using Gain = Eigen::Matrix<double, n, m>;

  explicit DynamicsModel(Approx approx) : approx_(std::move(approx)) {
    chi_ = approx_.make_features();
  }
  const Approx& approximator() const { return approx_; }
  Approx& approximator() { return approx_; }

  /// ∂f̂/∂u at (x, u = 0) through Jets (D.9). The learning loop gets the same derivative from
  /// the feature gradient (input_gain_from_features); tests/learn/model_test.cc checks they agree.
  Gain input_gain(const State& x) const {
    Gain gain;
    const double zero[m > 0 ? m : 1] = {};
    evaluate_jacobian<m, n>(InControl{&approx_, &x}, zero, nullptr, &gain);
    return gain;
  }

  /// ∂f̂/∂u at (x, u = 0) as Σ_k W_k ∂b_k/∂u from the double feature gradient. The features at
  /// (x, 0) stay for the update of the same step, which then recomputes only the control axes.
  Gain input_gain_from_features(const State& x) {
    const Gain gain = input_gain_from_features(x, &chi_);
    chi_state_ = x;
    return gain;
  }
  /// The same with `chi` as the features' scratch (a query's: the model is left as it was).
  Gain input_gain_from_features(const State& x, approx::Features* chi) const {
    double in[n + m];
    for (int i = 0; i < n; ++i) in[i] = x[i];
    for (int i = 0; i < m; ++i) in[n + i] = 0.0;
    approx_.features(in, chi, true);
    Gain gain = Gain::Zero();
    const double* weights = approx_.weights().data();  // n × K column-major
    for (int j = 0; j < chi->active; ++j) {
      const double* g = &chi->db[static_cast<size_t>(j) * (n + m) + n];
      const double* wk = weights + static_cast<size_t>(chi->index[j]) * n;
      for (int o = 0; o < n; ++o)
        for (int i = 0; i < m; ++i) gain(o, i) += wk[o] * g[i];
    }
    return gain;
  }
  /// Features for input_gain_from_features' queries.
  approx::Features make_features() const { return approx_.make_features(); }

  /// (D.8) for the transition x → next under u, with `target` = ẋ - ∂f/∂w w. `reuse_state`:
  /// whether input_gain_from_features(x) ran at this x (then only the control axes change).
  /// Integrated exactly over the step with the features held: along φ the error decays as
  /// exp(-η_M |φ|² t), so the step is (1 - exp(-η_M Δt |φ|²))/|φ|² instead of Euler's η_M Δt,
  /// which is unstable for unbounded features (docs/DEVIATIONS.md#model_update).
  template <class Control>
  void learn(const State& x, const Control& u, const State& target, double rate_dt,
             bool reuse_state) {
    double in[n + m];
    for (int i = 0; i < n; ++i) in[i] = x[i];
    for (int i = 0; i < m; ++i) in[n + i] = u[i];
    const bool same_state = reuse_state && chi_state_ == x;
    approx_.features(in, &chi_, false, same_state ? n : 0);
    double norm2 = 0.0;
    for (int j = 0; j < chi_.active; ++j) norm2 += chi_.b[j] * chi_.b[j];
    const double a = rate_dt * norm2;
    const double step = a > 1e-12 ? -std::expm1(-a) / norm2 : rate_dt;
    // All n outputs in one pass for the values and one for the update: the weights are
    // n × K column-major, so the n weights of a feature are adjacent.
    double* weights = approx_.weights().data();
    double predicted[n] = {};
    for (int j = 0; j < chi_.active; ++j) {
      const double* wk = weights + static_cast<size_t>(chi_.index[j]) * n;
      for (int o = 0; o < n; ++o) predicted[o] += wk[o] * chi_.b[j];
    }
    double gain[n];
    for (int o = 0; o < n; ++o) gain[o] = step * (target[o] - predicted[o]);
    for (int j = 0; j < chi_.active; ++j) {
      double* wk = weights + static_cast<size_t>(chi_.index[j]) * n;
      for (int o = 0; o < n; ++o) wk[o] += gain[o] * chi_.b[j];
    }
  }

 private:
  // The model seen as a map u -> f̂(x, u) for a fixed x, for evaluate_jacobian (D.9).
  struct InControl {
    const Approx* model;
    const State* x;
    template <class T>
    void operator()(const T* u, T* out) const {
      T in[n + m];
      for (int i = 0; i < n; ++i) in[i] = T((*x)[i]);
      for (int i = 0; i < m; ++i) in[n + i] = u[i];
      model->evaluate(static_cast<const T*>(in), out);
    }
  };

  Approx approx_;
  approx::Features chi_;
  State chi_state_ = State::Constant(std::numeric_limits<double>::quiet_NaN());
};

}  // namespace rrl::learn
