#pragma once
/// \file
/// The pendulum swing-up task of section 4.2 and appendix A.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

#include "rrl/plant/pendulum.h"
#include "rrl/problem/problem.h"
#include "rrl/random.h"
#include "rrl/reward/costs.h"

namespace rrl::problem {

/// Swing-up of the pendulum (A.2) with the reward (A.3)
///   q = (cos θ - 1) - R u² + γ² w²,  R = 0.05.
/// Trials of 20 s from θ(0) ~ U(-π, π), θ̇(0) = 0; over-rotation |θ| > 5π ends a trial with
/// r = -2 for 0.5 s; t_up is the time with |θ| < π/4, θ wrapped (4.2.1).
/// γ = ∞ (the standard policy) means no disturbance and no Ω term.
struct PendulumSwingUp {
  using Plant = plant::Pendulum;
  static constexpr const char* kName = "pendulum_swing_up";

  plant::Pendulum plant;
  std::array<reward::QuadraticCost, 1> control_cost{{{0.05}}};             // R
  std::array<reward::QuadraticCost, 1> disturbance_cost{{{0.25 * 0.25}}};  // γ²
  double trial_duration = 20.0;
  double over_rotation = 5 * reward::kPi;
  double up_angle = reward::kPi / 4;
  double terminal_reward = -2.0;
  double terminal_duration = 0.5;
  double success_time =
      5.0;  ///< a test succeeds when t_up > success_time (4.2.3) and no failure (learn/success.h)
  double test_angle = 5 * reward::kPi / 6;  ///< θ(0) of the robustness tests (Fig. 7, Table 1)

  static constexpr bool kHasGamma = true;  ///< Ω(w) = γ² w² (3.4)
  double gamma() const { return std::sqrt(disturbance_cost[0].weight); }
  void set_gamma(double g) { disturbance_cost[0].weight = g * g; }

  double state_reward(const Eigen::Vector2d& x) const { return std::cos(x[0]) - 1.0; }  // (A.3)
  bool failed(const Eigen::Vector2d& x) const { return std::abs(x[0]) > over_rotation; }
  bool up(const Eigen::Vector2d& x) const { return std::abs(wrap_angle(x[0])) < up_angle; }
  template <class Rng>
  Eigen::Vector2d initial_state(Rng& rng) const {
    return Eigen::Vector2d(uniform(rng, -reward::kPi, reward::kPi), 0.0);
  }
  /// The state at rest at angle theta0 (Fig. 7 and Table 1 start from 5π/6).
  Eigen::Vector2d start_at(double theta0) const { return Eigen::Vector2d(theta0, 0.0); }
  static constexpr int kAngle = 0;  ///< θ's index in the state

  void validate() const {
    plant::validate_parameters(plant);
    control_cost[0].validate();
    disturbance_cost[0].validate();
  }
};

}  // namespace rrl::problem
