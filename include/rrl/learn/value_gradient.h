#pragma once
/// \file
/// The value-gradient policies (3.18-3.21, 4.8-4.11, D.5, D.6): greedy in V through the input
/// gain ∂f/∂u, which comes from the learned dynamics model (D.9) or the exact plant,
///   u = s_u(∂f/∂u' ∂V/∂x' + n_u),   w = s_w(-∂f/∂w' ∂V/∂x' + n_w)   (robust scheme)
/// with s = S'⁻¹ (Ω'⁻¹) of the problem's costs, and its standard counterpart (w = 0).

#include <Eigen/Core>

#include "rrl/approx/features.h"
#include "rrl/learn/actor_disturber.h"
#include "rrl/learn/settings.h"
#include "rrl/plant/jacobian.h"

namespace rrl::learn {

template <class Task>
class ValueGradientPolicy {
  using Plant = typename Task::Plant;
  using State = plant::StateOf<Plant>;
  static constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;

 public:
  using Control = plant::ControlOf<Plant>;
  using Disturbance = plant::DisturbanceOf<Plant>;

  explicit ValueGradientPolicy(const LearnerSettings& s) : s_(s) {}

  using Noise = Eigen::Matrix<double, m, 1>;
  using DisturbanceNoise = Eigen::Matrix<double, l, 1>;

  /// The action at x with value gradient dv = ∂V/∂x and noise nu, nw; `robust`: whether the
  /// disturbance acts. `model`: the learned model when it is the input-gain source, else null
  /// (the problem's plant gives ∂f/∂u). Keeps the plant's gains at x and the greedy actions.
  template <class Model>
  void act(const Task& task, const State& x, const double* dv, bool robust, const Noise& nu,
           const DisturbanceNoise& nw, Model* model, Control* u, Disturbance* w) {
    gains_ = plant::plant_jacobians(task.plant, x, Control::Zero(), Disturbance::Zero());
    const Gain gu = model ? model->input_gain_from_features(x) : gains_.dfdu;
    actions(task, gains_, gu, dv, robust, nu, nw, u, w, &u_greedy_, &w_greedy_);
  }

  /// The noise-free action at x, as act() with zero noise, keeping nothing: `model` as for
  /// act(), `chi` the scratch for its features.
  template <class Model>
  void greedy(const Task& task, const State& x, const double* dv, bool robust, const Model* model,
              approx::Features* chi, Control* u, Disturbance* w) const {
    const auto gains = plant::plant_jacobians(task.plant, x, Control::Zero(), Disturbance::Zero());
    const Gain gu = model ? model->input_gain_from_features(x, chi) : gains.dfdu;
    Control ug;
    Disturbance wg;
    actions(task, gains, gu, dv, robust, Noise::Zero(), DisturbanceNoise::Zero(), u, w, &ug, &wg);
  }

  /// The plant's gains at the state of the last act() (∂f/∂w for the model's target).
  const plant::PlantJacobians<Plant>& gains() const { return gains_; }
  /// The actions of the last act() without their noise.
  const Control& greedy_control() const { return u_greedy_; }
  const Disturbance& greedy_disturbance() const { return w_greedy_; }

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
          with_noise(s_.noise, gu.col(i).dot(dv), nu[i], task.control_cost[i].curvature(),
                     [&](double z) { return task.control_cost[i].greedy(z); }));
    for (int j = 0; j < l; ++j)  // (3.19, 3.21, D.6)
      (*w)[j] = robust ? task.disturbance_cost[j].admissible(with_noise(
                             s_.noise, -gains.dfdw.col(j).dot(dv), nw[j],
                             task.disturbance_cost[j].curvature(),
                             [&](double z) { return task.disturbance_cost[j].greedy(z); }))
                       : 0.0;
  }

  LearnerSettings s_;
  plant::PlantJacobians<Plant> gains_;
  Control u_greedy_ = Control::Zero();
  Disturbance w_greedy_ = Disturbance::Zero();
};

}  // namespace rrl::learn
