#pragma once
/// \file
/// The cart-pole swing-up task of section 4.3 and appendix C.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

#include "rrl/plant/cart_pole.h"
#include "rrl/problem/problem.h"
#include "rrl/random.h"
#include "rrl/reward/costs.h"

namespace rrl::problem {

/// Swing-up of the cart-pole (C.1-C.6) with the saturating costs of (C.7-C.10):
///   q = 0.5 (cos θ - 1) - S(u) + Σ_j Ω_j(w_j),  S(u) = c ∫₀ᵘ s⁻¹(a/u_max) da,
///   Ω_j(w_j) = d_j ∫₀^{w_j} s⁻¹(a/w_j^max) da,  u_max = 20 N, w^max = (1.0, 10.0), c = d = 1.
/// Greedy policies (4.10, 4.11): u = u_max s((1/c) ∂f/∂u' ∂V/∂x'), w_j = w_j^max s(-(1/d_j)
/// ∂f/∂w_j' ∂V/∂x'). A terminal reward r = -1 for 0.5 s when the cart leaves the track or
/// |θ| > 5π; 20 s trials from (0, 0, θ(0), 0), θ(0) ~ U(-π, π); t_up is the time with |θ| < 12°
/// (θ wrapped).
struct CartPoleSwingUp {
  using Plant = plant::CartPole;
  static constexpr const char* kName = "cart_pole_swing_up";

  plant::CartPole plant;
  std::array<reward::SaturatingCost, 1> control_cost{{{1.0, 20.0}}};  // c, u_max
  std::array<reward::SaturatingCost, 2> disturbance_cost{
      {{1.0, 1.0}, {1.0, 10.0}}};  // d_j, w_j^max
  double trial_duration = 20.0;
  double over_rotation = 5 * reward::kPi;
  double up_angle = 12.0 * reward::kPi / 180.0;
  double terminal_reward = -1.0;
  double terminal_duration = 0.5;
  double success_time =
      5.0;  ///< a test succeeds when t_up > 5 s (4.3) and it does not fail (learn/success.h)
  double test_angle = reward::kPi;  ///< θ(0) of Fig. 9

  /// The cart-pole's robust policy has no γ: its robustness is set by d_j and w^max (C.9).
  static constexpr bool kHasGamma = false;

  double state_reward(const Eigen::Vector4d& x) const {
    return 0.5 * (std::cos(x[2]) - 1.0);
  }  // (C.7)
  bool failed(const Eigen::Vector4d& x) const {
    return std::abs(x[0]) > plant.track || std::abs(x[2]) > over_rotation;
  }
  bool up(const Eigen::Vector4d& x) const { return std::abs(wrap_angle(x[2])) < up_angle; }
  template <class Rng>
  Eigen::Vector4d initial_state(Rng& rng) const {
    return Eigen::Vector4d(0.0, 0.0, uniform(rng, -reward::kPi, reward::kPi), 0.0);
  }
  Eigen::Vector4d start_at(double theta0) const { return Eigen::Vector4d(0.0, 0.0, theta0, 0.0); }
  static constexpr int kAngle = 2;  ///< θ's index in the state

  void validate() const {
    plant::validate_parameters(plant);
    control_cost[0].validate();
    for (const auto& d : disturbance_cost) d.validate();
  }
};

}  // namespace rrl::problem
