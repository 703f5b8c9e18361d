#pragma once
/// \file
/// The linear inverted pendulum task of section 4.1 and appendix B.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

#include "rrl/plant/pendulum.h"
#include "rrl/problem/problem.h"
#include "rrl/random.h"
#include "rrl/reward/costs.h"

namespace rrl::problem {

/// Balancing the linearised pendulum (B.1) with the quadratic reward (B.2)
///   q = -x'Qx - R u² + γ² w²,  Q = diag(0.5, 0),  R = 1, γ = 1.5 (4.1).
/// Trials start from θ(0), θ̇(0) ~ U(-π/6, π/6) and last 2 s, or end when |θ| > π/6.
/// Nothing is given on termination: the paper states no terminal reward for this task.
struct LinearBalance {
  using Plant = plant::LinearPendulum;
  static constexpr const char* kName = "linear_balance";

  plant::LinearPendulum plant;
  Eigen::Matrix2d Q = (Eigen::Matrix2d() << 0.5, 0.0, 0.0, 0.0).finished();
  std::array<reward::QuadraticCost, 1> control_cost{{{1.0}}};            // R
  std::array<reward::QuadraticCost, 1> disturbance_cost{{{1.5 * 1.5}}};  // γ²
  double trial_duration = 2.0;
  double start_range = reward::kPi / 6;  ///< θ(0), θ̇(0) ~ U(-start_range, start_range)
  double limit = reward::kPi / 6;        ///< the trial ends when |θ| > limit
  double terminal_reward = 0.0;
  double terminal_duration = 0.0;

  double gamma() const { return std::sqrt(disturbance_cost[0].weight); }
  void set_gamma(double g) { disturbance_cost[0].weight = g * g; }

  double state_reward(const Eigen::Vector2d& x) const { return -x.dot(Q * x); }
  bool failed(const Eigen::Vector2d& x) const { return std::abs(x[0]) > limit; }
  bool up(const Eigen::Vector2d& x) const { return std::abs(x[0]) <= limit; }
  template <class Rng>
  Eigen::Vector2d initial_state(Rng& rng) const {
    const double a = uniform(rng, -start_range, start_range);  // θ drawn first, then ω
    return Eigen::Vector2d(a, uniform(rng, -start_range, start_range));
  }
  void validate() const {
    plant::validate_parameters(plant);
    control_cost[0].validate();
    disturbance_cost[0].validate();
  }
};

}  // namespace rrl::problem
