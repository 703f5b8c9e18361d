#pragma once
/// \file
/// The value-gradient policies (3.18-3.21, 4.8-4.11, D.5, D.6): greedy in V through the input
/// gain ∂f/∂u, which comes from the learned dynamics model (D.9) or the exact plant,
///   u = s_u(∂f/∂u' ∂V/∂x' + n_u),   w = s_w(-∂f/∂w' ∂V/∂x' + n_w)   (robust scheme)
/// with s = S'⁻¹ (Ω'⁻¹) of the problem's costs, and its standard counterpart (w = 0).

#include <Eigen/Core>
#include <optional>
#include <utility>

#include "rrl/approx/features.h"
#include "rrl/learn/actor_disturber.h"
#include "rrl/learn/model.h"
#include "rrl/learn/settings.h"
#include "rrl/plant/jacobian.h"

namespace rrl::learn {

/// What the value-gradient family reads of the settings.
struct ValueGradientParameters {
  NoisePlacement noise = NoisePlacement::kOnAction;
  bool robust = true;           ///< the disturbance acts (vg-robust); false: vg-standard
  bool charge_noise = false;    ///< the reward charges the noisy actions (3.3), else the greedy
  bool gain_from_model = true;  ///< ∂f/∂u from the learned model (D.9), else the plant's
  double dt = 0.01, eta_model = 10.0;

  static ValueGradientParameters of(const LearnerSettings& s) {
    return {s.noise,        s.scheme == Scheme::kValueGradientRobust,
            s.charge_noise, s.input_gain == InputGain::kLearnedModel,
            s.dt,           s.eta_model};
  }
};

/// `Model` meets the approximator concept, takes (x, u) and predicts ẋ - ∂f/∂w w: the learned
/// dynamics model (model.h), which this policy owns and learns, and which is absent when the
/// plant's input gain is used.
template <class Task, class Model>
class ValueGradientPolicy {
  using Plant = typename Task::Plant;
  using State = plant::StateOf<Plant>;
  static constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;

 public:
  using Control = plant::ControlOf<Plant>;
  using Disturbance = plant::DisturbanceOf<Plant>;
  using Noise = Eigen::Matrix<double, m, 1>;
  using DisturbanceNoise = Eigen::Matrix<double, l, 1>;
  using Models = DynamicsModel<Model, n, m>;

  ValueGradientPolicy(std::optional<Model> model, const ValueGradientParameters& p) : p_(p) {
    if (model) model_.emplace(std::move(*model));
  }

  /// The dynamics model's approximator, or null.
  const Model* model() const { return model_ ? &model_->approximator() : nullptr; }
  Model* model() { return model_ ? &model_->approximator() : nullptr; }
  /// The dynamics model itself (its input gains), or null.
  const Models* dynamics() const { return model_ ? &*model_ : nullptr; }
  /// Whether the disturbance acts (vg-robust).
  bool robust() const { return p_.robust; }
  /// Whether ∂f/∂u comes from the learned model (else the plant's).
  bool gain_from_model() const { return p_.gain_from_model && model_; }

  /// The action at x with value gradient dv = ∂V/∂x and noise nu, nw; `robust`: whether the
  /// disturbance acts. Keeps the plant's gains at x and the greedy actions for charged() and
  /// learn().
  void act(const Task& task, const State& x, const double* dv, bool robust, const Noise& nu,
           const DisturbanceNoise& nw, Control* u, Disturbance* w) {
    gains_ = plant::plant_jacobians(task.plant, x, Control::Zero(), Disturbance::Zero());
    const Gain gu = gain_from_model() ? model_->input_gain_from_features(x) : gains_.dfdu;
    actions(task, gains_, gu, dv, robust, nu, nw, u, w, &u_greedy_, &w_greedy_);
  }

  /// The noise-free action at x, as act() with zero noise, keeping nothing: `chi` is the scratch
  /// for the model's features.
  void greedy(const Task& task, const State& x, const double* dv, bool robust,
              approx::Features* chi, Control* u, Disturbance* w) const {
    const auto gains = plant::plant_jacobians(task.plant, x, Control::Zero(), Disturbance::Zero());
    const Gain gu = gain_from_model() ? model_->input_gain_from_features(x, chi) : gains.dfdu;
    Control ug;
    Disturbance wg;
    actions(task, gains, gu, dv, robust, Noise::Zero(), DisturbanceNoise::Zero(), u, w, &ug, &wg);
  }

  /// What the reward charges (3.3) for the last act()'s actions (u, w): those, or, unless
  /// charge_noise, the same actions without their noise (docs/DEVIATIONS.md#charge_noise).
  std::pair<const Control*, const Disturbance*> charged(const Control& u,
                                                        const Disturbance& w) const {
    if (p_.charge_noise) return {&u, &w};
    return {&u_greedy_, &w_greedy_};
  }

  /// The model's update (D.8) for the transition x → next under the last act()'s (u, w): the
  /// target is the measured ẋ less the disturbance's part, ∂f/∂w w at x (4.3, D.7).
  void learn(const State& x, const State& next, const Control& u, const Disturbance& w) {
    if (!model_) return;
    const State measured = (next - x) / p_.dt;
    const State target = measured - gains_.dfdw * w;  // (4.3, D.7)
    model_->learn(x, u, target, p_.eta_model * p_.dt, gain_from_model());
  }

 private:
  using Gain = Eigen::Matrix<double, n, m>;

  // (3.18-3.21, D.5, D.6) at the gains `gains` and input gain `gu`: the actions with noise nu,
  // nw into u, w and without it into ug, wg.
  void actions(const Task& task, const plant::PlantJacobians<Plant>& gains, const Gain& gu,
               const double* dv_data, bool robust, const Noise& nu, const DisturbanceNoise& nw,
               Control* u, Disturbance* w, Control* ug, Disturbance* wg) const {
    const Eigen::Map<const Eigen::Matrix<double, n, 1>> dv(dv_data);
    for (int i = 0; i < m; ++i) (*ug)[i] = task.control_cost[i].greedy(gu.col(i).dot(dv));
    for (int j = 0; j < l; ++j)
      (*wg)[j] = robust ? task.disturbance_cost[j].greedy(-gains.dfdw.col(j).dot(dv)) : 0.0;
    for (int i = 0; i < m; ++i)  // (3.18, 3.20, D.5)
      (*u)[i] = task.control_cost[i].admissible(
          with_noise(p_.noise, gu.col(i).dot(dv), nu[i], task.control_cost[i].curvature(),
                     [&](double z) { return task.control_cost[i].greedy(z); }));
    for (int j = 0; j < l; ++j)  // (3.19, 3.21, D.6)
      (*w)[j] = robust ? task.disturbance_cost[j].admissible(with_noise(
                             p_.noise, -gains.dfdw.col(j).dot(dv), nw[j],
                             task.disturbance_cost[j].curvature(),
                             [&](double z) { return task.disturbance_cost[j].greedy(z); }))
                       : 0.0;
  }

  ValueGradientParameters p_;
  std::optional<Models> model_;
  plant::PlantJacobians<Plant> gains_;
  Control u_greedy_ = Control::Zero();
  Disturbance w_greedy_ = Disturbance::Zero();
};

}  // namespace rrl::learn
