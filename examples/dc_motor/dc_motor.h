#pragma once
/// \file
/// A pendulum driven through a DC motor with inductance: a 3-state plant rrl does not ship, its
/// swing-up problem and its recipe (docs/TUTORIAL.md#11-the-dc-motor-example). The recipe sets no
/// learning rate of its own: the critic's η follows LearnerSettings' default rule (eta_rule =
/// feature_energy, docs/TUTORIAL.md#the-critics-learning-rate).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rrl/learn/ngnet_learner.h"
#include "rrl/plant/jacobian_check.h"
#include "rrl/plant/parameters.h"
#include "rrl/problem/problem.h"
#include "rrl/random.h"
#include "rrl/reward/channel_cost.h"

namespace dc {

using rrl::reward::kPi;

/// x = (θ, θ̇, i), u = the motor voltage [V], w = a disturbance torque [N·m]; θ = 0 upright:
///   m l² θ̈ = m g l sin θ - μ θ̇ + k i + w,   L di/dt = u - R i - k θ̇.
/// The defaults: the paper's pendulum (1 kg, 1 m) on a motor whose stall torque at the supply's
/// 10 V, k u_max / R = 5 N·m, is half of m g l = 9.8 N·m, so it must pump; its electrical time
/// constant L/R = 0.1 s is ten of rrl's 0.01 s RK4 steps; the back-EMF damps k²/R = 0.25
/// N·m·s/rad. Input-affine in u and w, as the value-gradient policies need; θ is not wrapped.
struct DcMotorPendulum {
  static constexpr int kStates = 3, kControls = 1, kDisturbances = 1;
  static constexpr const char* kName = "dc_motor_pendulum";
  double m = 1.0, l = 1.0, g = 9.8, mu = 0.01;  // as rrl::plant::Pendulum
  double k = 0.5, R = 1.0, L = 0.1;             // motor constant, winding resistance, inductance

  static std::array<bool, 3> periodic() { return {true, false, false}; }
  static std::array<const char*, 3> state_names() { return {"theta", "theta_dot", "current"}; }
  static auto parameters() {
    using P = DcMotorPendulum;
    return std::array<rrl::plant::Parameter<P>, 7>{
        {{"m", "kg", "pendulum mass", &P::m, 0.0, false},
         {"l", "m", "pendulum length", &P::l, 0.0, false},
         {"g", "m/s^2", "gravity", &P::g, 0.0, true},
         {"mu", "N*m*s/rad", "viscous friction", &P::mu, 0.0, true},
         {"k", "N*m/A", "motor torque constant (= back-EMF constant, V*s/rad)", &P::k, 0.0, false},
         {"R", "ohm", "winding resistance", &P::R, 0.0, false},
         {"L", "H", "winding inductance", &P::L, 0.0, false}}};
  }
  /// For T = double and ceres::Jet: constants meet T only through *, + and - (plant.h).
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    using std::sin;
    const double inv_ml2 = 1.0 / (m * l * l), inv_L = 1.0 / L;
    xdot[0] = x[1];
    xdot[1] = (g / l) * sin(x[0]) - (mu * inv_ml2) * x[1] + (k * inv_ml2) * x[2] + inv_ml2 * w[0];
    xdot[2] = inv_L * u[0] - (R * inv_L) * x[2] - (k * inv_L) * x[1];
  }
};

/// The pendulum's swing-up (rrl/problem/pendulum_swing_up.h) on this plant: r = (cos θ - 1) -
/// S(u) + Ω(w) with S the saturating cost of a 10 V supply (c = 2·0.005·10 = 0.1) and Ω the
/// saturating cost of a disturber bounded by the rule of rrl/problem/linear_game.h: a fifth of
/// the 5 N·m the motor holds at the goal, w_max = 1 N·m, priced γ² w² near 0; 20 s trials from
/// θ(0) ~ U(-π, π) at rest with no current; |θ| > 5π ends one with r = -2 for 0.5 s; t_up counts
/// |θ| < π/4; a test from rest at 5π/6 succeeds when t_up > 5 s and it does not over-rotate.
struct DcMotorSwingUp {
  using Plant = DcMotorPendulum;
  using State = Eigen::Vector3d;
  static constexpr const char* kName = "dc_motor_swing_up";
  Plant plant;
  std::array<rrl::reward::ChannelCost, 1> control_cost{
      {rrl::reward::ChannelCost::saturating(0.005, 10.0)}};  // S''(0)/2, u_max [V]
  std::array<rrl::reward::ChannelCost, 1> disturbance_cost{
      {rrl::reward::ChannelCost::saturating(1.0, 1.0)}};  // γ², w_max [N·m]
  double trial_duration = 20.0, over_rotation = 5 * kPi, up_angle = kPi / 4;
  double terminal_reward = -2.0, terminal_duration = 0.5;
  double success_time = 5.0, test_angle = 5 * kPi / 6;

  static constexpr bool kHasGamma = true;  ///< Ω''(0) = 2γ²; γ = ∞: the standard policy
  static constexpr int kAngle = 0;         ///< θ's index in the state
  double gamma() const { return std::sqrt(disturbance_cost[0].weight); }
  void set_gamma(double g) { disturbance_cost[0].weight = g * g; }
  double state_reward(const State& x) const { return std::cos(x[0]) - 1.0; }
  bool failed(const State& x) const { return std::abs(x[0]) > over_rotation; }
  bool up(const State& x) const { return std::abs(rrl::problem::wrap_angle(x[0])) < up_angle; }
  template <class Rng>
  State initial_state(Rng& rng) const {
    return {rrl::uniform(rng, -kPi, kPi), 0.0, 0.0};
  }
  State start_at(double theta0) const { return {theta0, 0.0, 0.0}; }
  void validate() const {
    rrl::plant::validate_parameters(plant);
    control_cost[0].validate();
    disturbance_cost[0].validate();
  }
};

/// How it is learned: a 21×31×15 value grid over (θ, θ̇, i) (θ̇ over the swing-up's speeds,
/// 2√(g/l) ≈ 2π as the pendulum's; i over the stall currents ±u_max/R) and a 4×4×2×2 model over
/// (θ, θ̇, i, u): the model is linear in i and u, two centres each suffice. The value grid must
/// resolve holding the top: the motor holds at most |θ| < asin(5/9.8) = 0.54 rad, through a
/// current that lags the voltage by L/R; with 21×21×7 (spacing 0.6 rad/s, 3.3 A) the standard
/// scheme swung up greedily for 3 of 6 seeds, with 21×31×15 for 9 of 10 (docs/TUTORIAL.md#11).
/// The settings are LearnerSettings{}'s with only the scheme chosen: no hand-tuned η; no printed
/// γ: a robust scheme learns with the rule's γ (rrl/problem/linear_game.h): 0.99 here, the price
/// of the bounded disturber (γ* of the linearised game is 0.185).
struct DcMotorRecipe {
  using Problem = DcMotorSwingUp;
  static rrl::learn::NGnetArchitecture architecture() {
    rrl::learn::NGnetArchitecture a;
    a.value_grid = {
        {-kPi, kPi, 21, true}, {-2 * kPi, 2 * kPi, 31, false}, {-10.0, 10.0, 15, false}};
    a.model_grid = {{-kPi, kPi, 4, true},
                    {-2 * kPi, 2 * kPi, 4, false},
                    {-10.0, 10.0, 2, false},
                    {-10.0, 10.0, 2, false}};
    return a;
  }
  static rrl::learn::LearnerSettings default_settings(rrl::learn::Scheme scheme) {
    rrl::learn::LearnerSettings s;
    s.scheme = scheme;
    return s;
  }
};

/// The library's Jacobian check (rrl/plant/jacobian_check.h) at points (θ, θ̇, i, u, w) where
/// every term acts: the Jets' f is the double f bit for bit, and the Jacobians equal central
/// differences.
inline rrl::plant::JacobianCheck check_plant(const DcMotorPendulum& plant) {
  using V1 = Eigen::Matrix<double, 1, 1>;
  using X = Eigen::Vector3d;
  return rrl::plant::check_jacobians<DcMotorPendulum>(plant,
                                                      {{X(0, 0, 0), V1(0), V1(0)},
                                                       {X(2 * kPi / 3, -1.5, 3), V1(6), V1(0.2)},
                                                       {X(kPi, 4, -8), V1(-9), V1(-1)},
                                                       {X(-1, 2, 0.5), V1(0.5), V1(0)}});
}

}  // namespace dc
