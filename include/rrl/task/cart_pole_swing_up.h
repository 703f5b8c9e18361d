#pragma once
/// \file
/// The cart-pole swing-up task of section 4.3 and appendix C.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "rrl/approx/ngnet.h"
#include "rrl/learn/learner.h"
#include "rrl/plant/cart_pole.h"
#include "rrl/reward/costs.h"
#include "rrl/task/task.h"

namespace rrl {

/// Swing-up of the cart-pole (C.1-C.6) with the saturating costs of (C.7-C.10):
///   q = 0.5 (cos θ - 1) - S(u) + Σ_j Ω_j(w_j),  S(u) = c ∫₀ᵘ s⁻¹(a/u_max) da,
///   Ω_j(w_j) = d_j ∫₀^{w_j} s⁻¹(a/w_j^max) da,  u_max = 20 N, w^max = (1.0, 10.0), c = d = 1.
/// Greedy policies (4.10, 4.11): u = u_max s((1/c) ∂f/∂u' ∂V/∂x'), w_j = w_j^max s(-(1/d_j)
/// ∂f/∂w_j' ∂V/∂x'). A terminal reward r = -1 for 0.5 s when the cart leaves the track or
/// |θ| > 5π; 20 s trials from (0, 0, θ(0), 0), θ(0) ~ U(-π, π); t_up is the time with |θ| < 12°
/// (θ wrapped).
struct CartPoleSwingUp {
  using Plant = CartPole;
  static constexpr const char* kName = "cart_pole_swing_up";

  CartPole plant;
  std::array<SaturatingCost, 1> control_cost{{{1.0, 20.0}}};                  // c, u_max
  std::array<SaturatingCost, 2> disturbance_cost{{{1.0, 1.0}, {1.0, 10.0}}};  // d_j, w_j^max
  double trial_duration = 20.0;
  double over_rotation = 5 * kPi;
  double up_angle = 12.0 * kPi / 180.0;
  double terminal_reward = -1.0;
  double terminal_duration = 0.5;
  double success_time = 5.0;  ///< a test trial succeeds when t_up > 5 s (4.3)
  double test_angle = kPi;    ///< θ(0) of Fig. 9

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
    std::uniform_real_distribution<double> u(-kPi, kPi);
    return Eigen::Vector4d(0.0, 0.0, u(rng), 0.0);
  }
  Eigen::Vector4d start_at(double theta0) const { return Eigen::Vector4d(0.0, 0.0, theta0, 0.0); }
  static constexpr int kAngle = 2;  ///< θ's index in the state

  /// 7×7×21×21 = 21,609 bases over (x, v, θ, θ̇) (4.3): x over the track [-3.6, 3.6] m, v over
  /// [-3, 3] m/s, θ periodic with 21 centres over [-π, π), θ̇ over [-3π, 3π] rad/s. (The paper
  /// gives the counts only; the ranges cover what a swing-up visits.)
  static std::vector<Axis> value_grid() {
    return {{-3.6, 3.6, 7, false},
            {-3.0, 3.0, 7, false},
            {-kPi, kPi, 21, true},
            {-3 * kPi, 3 * kPi, 21, false}};
  }
  /// 2×2×4×2×4 bases over (x, v, θ, θ̇, u) for the dynamics model (4.3), u over ±u_max.
  static std::vector<Axis> model_grid() {
    return {{-3.6, 3.6, 2, false},
            {-3.0, 3.0, 2, false},
            {-kPi, kPi, 4, true},
            {-3 * kPi, 3 * kPi, 2, false},
            {-20.0, 20.0, 4, false}};
  }
  /// The settings of 4.3 as printed (value-gradient schemes only), with the noise of σ in action
  /// units at the centre of the sigmoid (NoisePlacement::kOnAction): σ_u = 2 N on the force,
  /// σ_w = 2 on w1 and w2, the actions staying inside ±u_max, ±w^max.
  static LearnerSettings paper_settings(Scheme scheme) {
    LearnerSettings s;
    s.scheme = scheme;
    s.eta = 20.0;
    s.tau = 1.0;
    s.kappa = 0.3;
    s.eta_model = 10.0;
    s.tau_n = 0.2;
    s.sigma_u = 2.0;
    s.sigma_w = 2.0;
    s.v0 = -1.0;
    s.v1 = 0.0;
    return s;
  }
  /// What cartpole_swingup learns with: paper_settings with three changes, each measured
  /// (docs/CARTPOLE.md has the runs; `--setting eta=20 --setting sigma_w=2 --setting
  /// charge_noise=true` gives the printed settings back):
  ///  - η = 100 instead of 20. A visited state's V moves by about η κ δ |φ(x)|²; with our basis
  ///    widths (the grid spacing; the paper gives none) the 4-D critic has a mean |φ|² of 0.029
  ///    against the pendulum's 0.162, so the printed η = 20 learns far more slowly than the
  ///    pendulum's η = 10 (no swing-up in 1000 trials; with η = 100 all 10 standard learners).
  ///  - σ_w = 0.5 instead of 2 (robust scheme): with the noise on the action, σ_w = 2 is twice
  ///    w1^max = 1, so the cart disturbance is mostly saturated noise. Over σ_w = 0, 0.5, 1, 2 the
  ///    learned robust controllers did best with 0.5 at every pole mass of Fig. 8.
  ///  - charge_noise = false (value-gradient schemes): the reward charges the greedy actions,
  ///    not their noise. For the robust scheme the disturbance noise's credit Ω(w) > 0 otherwise
  ///    lifts V near upright above 0 (V(0) ≈ +0.26); the standard scheme is charged the same
  ///    way, so that the two differ only in the disturber.
  /// The pendulum's default_settings make the same two changes to σ_w and charge_noise.
  static LearnerSettings default_settings(Scheme scheme) {
    LearnerSettings s = paper_settings(scheme);
    s.eta = 100.0;
    if (is_robust(scheme)) s.sigma_w = 0.5;
    if (is_value_gradient(scheme)) s.charge_noise = false;
    return s;
  }
  void validate() const {
    validate_parameters(plant);
    control_cost[0].validate();
    for (const auto& d : disturbance_cost) d.validate();
  }
};

}  // namespace rrl
