#pragma once
/// \file
/// The Furuta (rotary inverted) pendulum: an arm turned by a motor about the vertical, and a
/// pendulum on the arm's tip swinging in the plane across the arm. A zoo plant: its swing-up
/// problem and its recipe, written from the sources and not tuned (examples/zoo/rules.h).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

#include "rrl/learn/ngnet_learner.h"
#include "rrl/plant/jacobian_check.h"
#include "rrl/plant/parameters.h"
#include "rrl/plant/plant.h"
#include "rrl/problem/problem.h"
#include "rrl/random.h"
#include "rules.h"

namespace zoo {

using rrl::reward::kPi;

/// x = (θ, θ̇, α, α̇): θ the arm's angle, α the pendulum's (α = 0 upright; α > 0 tips the
/// pendulum the way θ > 0 turns the arm's tip); u the motor's torque on the arm [N·m], w a
/// disturbance torque on the pendulum's joint [N·m]. Lagrange's equations of the model of
/// Cazzolato & Prime 2011 ("On the dynamics of the Furuta pendulum", J. Control Science and
/// Engineering) in the slender-pendulum form of the Quanser QUBE-Servo 2 rotary pendulum
/// workbook, with ℓ = L_p/2 the pendulum's centre of mass, J_r = m_r L_r²/12 the arm's and
/// I_p = m_p L_p²/3 the pendulum's inertia about its joint (a uniform rod):
///   M(α) (θ̈, α̈)' = (h₁, h₂)',
///   M₁₁ = J_r + m_p L_r² + m_p ℓ² sin²α,  M₁₂ = m_p L_r ℓ cos α,  M₂₂ = I_p,
///   h₁ = u - D_r θ̇ - 2 m_p ℓ² sin α cos α θ̇ α̇ + m_p L_r ℓ sin α α̇²,
///   h₂ = w - D_p α̇ + m_p ℓ² sin α cos α θ̇² + m_p g ℓ sin α,
/// solved with det M = M₁₁ M₂₂ - M₁₂² > 0. The energy ½ q̇'M q̇ + m_p g ℓ cos α is conserved
/// when D_r = D_p = 0 and u = w = 0. Input-affine in u and w; no angle is wrapped.
/// Parameters: the QUBE-Servo 2's (Quanser, qube2_rotpen_param.m of the workbook): arm m_r =
/// 0.095 kg, L_r = 0.085 m; pendulum m_p = 0.024 kg, L_p = 0.129 m; g = 9.81 m/s². The motor's
/// torque bound is the workbook's "maximum torque for 10 V", k_t · 10 V / R_m = 0.042 · 10 / 8.4
/// = 0.05 N·m (FurutaSwingUp). The damping is that of Blue River Technology's simulator of the
/// same hardware (quanser-openai-driver, gym_brt/quanser/qube_simulator.py), D_r = 0.00027 and
/// D_p = 0.00005 N·m·s/rad, with the motor's back-EMF k_m²/R_m = 0.00021 N·m·s/rad added to
/// D_r, since u is the torque at zero speed (τ = k_t (V - k_m θ̇)/R_m): D_r = 0.00048. The
/// workbook's own D_r = 0.0015 and D_p = 0.0005 leave no swing-up at the bound: an energy pump
/// levels off below 135° (tests/examples/zoo_test.cc, docs/ZOO.md). The parameter to vary: the
/// pendulum's mass m_p (`--param m_p`).
struct FurutaPendulum {
  static constexpr int kStates = 4, kControls = 1, kDisturbances = 1;
  static constexpr const char* kName = "furuta_pendulum";
  double m_r = 0.095, L_r = 0.085, D_r = 0.00048;  // arm, back-EMF included
  double m_p = 0.024, L_p = 0.129, D_p = 0.00005;  // pendulum
  double g = 9.81;

  static std::array<bool, 4> periodic() { return {false, false, true, false}; }
  static std::array<const char*, 4> state_names() {
    return {"arm_angle", "arm_speed", "pendulum_angle", "pendulum_speed"};
  }
  static auto parameters() {
    using P = FurutaPendulum;
    return std::array<rrl::plant::Parameter<P>, 7>{
        {{"m_r", "kg", "arm mass (J_r = m_r L_r^2 / 12)", &P::m_r, 0.0, false},
         {"L_r", "m", "arm length, joint to pendulum joint", &P::L_r, 0.0, false},
         {"D_r", "N*m*s/rad", "arm viscous damping", &P::D_r, 0.0, true},
         {"m_p", "kg", "pendulum mass (a uniform rod)", &P::m_p, 0.0, false},
         {"L_p", "m", "pendulum length", &P::L_p, 0.0, false},
         {"D_p", "N*m*s/rad", "pendulum viscous damping", &P::D_p, 0.0, true},
         {"g", "m/s^2", "gravity", &P::g, 0.0, true}}};
  }
  double arm_inertia() const { return m_r * L_r * L_r * (1.0 / 12.0); }      ///< J_r [kg·m²]
  double pendulum_inertia() const { return m_p * L_p * L_p * (1.0 / 3.0); }  ///< I_p [kg·m²]

  /// For T = double and ceres::Jet: constants meet T only through *, + and - (plant.h).
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    using std::cos;
    using std::sin;
    const double l = 0.5 * L_p, J_r = arm_inertia(), I_p = pendulum_inertia();
    const double a = m_p * l * l, b = m_p * L_r * l;  // ℓ² and L_r ℓ terms
    const T s = sin(x[2]), c = cos(x[2]), sc = s * c;
    const T M11 = (J_r + m_p * L_r * L_r) + a * (s * s), M12 = b * c;
    const T h1 = u[0] - D_r * x[1] - (2.0 * a) * (sc * x[1] * x[3]) + b * (s * x[3] * x[3]);
    const T h2 = w[0] - D_p * x[3] + a * (sc * x[1] * x[1]) + (m_p * g * l) * s;
    const T inv_det = rrl::plant::reciprocal(I_p * M11 - M12 * M12);
    xdot[0] = x[1];
    xdot[1] = (I_p * h1 - M12 * h2) * inv_det;
    xdot[2] = x[3];
    xdot[3] = (M11 * h2 - M12 * h1) * inv_det;
  }

  /// The mechanical energy ½ q̇'M q̇ + m_p g ℓ cos α [J] (the tests' conservation check).
  double energy(const Eigen::Vector4d& x) const {
    const double l = 0.5 * L_p, s = std::sin(x[2]);
    const double M11 = arm_inertia() + m_p * L_r * L_r + m_p * l * l * s * s;
    const double M12 = m_p * L_r * l * std::cos(x[2]);
    return 0.5 * (M11 * x[1] * x[1] + 2.0 * M12 * x[1] * x[3] + pendulum_inertia() * x[3] * x[3]) +
           m_p * g * l * std::cos(x[2]);
  }
  /// The motor's authority on the pendulum's joint: the torque on the joint that accelerates
  /// the pendulum as much as an arm torque u does, |M₁₂/M₁₁| u, largest upright (α = 0).
  double pendulum_torque_of(double u) const {
    const double l = 0.5 * L_p;
    return m_p * L_r * l / (arm_inertia() + m_p * L_r * L_r) * u;
  }
};

/// The swing-up from hanging: r = (cos α - 1) - 0.1 (θ/π)² - S(u) + Ω(w). The arm's term, a
/// tenth of the state reward's span at the arm's bound, keeps the arm near its range's middle.
/// The arm's range |θ| ≤ π is rrl's (as the cart-pole's track: one turn either way); leaving it
/// or |α| > 5π ends a trial with r = -2 for 0.5 s. 20 s trials from α(0) ~ U(-π, π) at rest,
/// arm at 0; t_up counts |α| < π/4 (wrapped); the test starts hanging, α(0) = π, and succeeds
/// when t_up > 5 s.
/// Control: S = ChannelCost::saturating(weight, 0.05 N·m), the weight of rules.h's rule for the
/// span 2: 0.25 · 2 / (0.951 · 0.05²) = 210 (so d = 2 · 210 · 0.05 = 21), i.e. pushing at 0.04
/// N·m costs 0.5 per second against hanging's 2.
/// Disturbance: Ω = ChannelCost::saturating(γ², w_max), γ = 1, w_max = 0.2 × the motor's
/// authority on the pendulum's joint, 0.2 × 0.571 × 0.05 = 0.0057 N·m (38 % of m_p g ℓ = 0.0152
/// N·m, the gravity torque at 90°).
struct FurutaSwingUp {
  using Plant = FurutaPendulum;
  using State = Eigen::Vector4d;
  static constexpr const char* kName = "furuta_swing_up";
  static constexpr double kTorqueBound = 0.042 * 10.0 / 8.4;  ///< k_t · 10 V / R_m [N·m]
  static constexpr double kRewardSpan = 2.0;                  ///< of cos α - 1
  Plant plant;
  std::array<rrl::reward::ChannelCost, 1> control_cost{
      {control_channel(kTorqueBound, kRewardSpan)}};
  std::array<rrl::reward::ChannelCost, 1> disturbance_cost{
      {disturbance_channel(1.0, Plant{}.pendulum_torque_of(kTorqueBound))}};
  double trial_duration = 20.0, over_rotation = 5 * kPi, up_angle = kPi / 4;
  double arm_range = kPi, arm_weight = 0.1;
  double terminal_reward = -2.0, terminal_duration = 0.5;
  double success_time = 5.0, test_angle = kPi;

  static constexpr bool kHasGamma = true;  ///< Ω(w) ≈ γ² w² near 0; γ = ∞: the standard policy
  static constexpr int kAngle = 2;         ///< α's index in the state
  double gamma() const { return std::sqrt(disturbance_cost[0].weight); }
  void set_gamma(double g) { disturbance_cost[0].weight = g * g; }
  double state_reward(const State& x) const {
    const double arm = x[0] / arm_range;
    return std::cos(x[2]) - 1.0 - arm_weight * arm * arm;
  }
  bool failed(const State& x) const {
    return std::abs(x[0]) > arm_range || std::abs(x[2]) > over_rotation;
  }
  bool up(const State& x) const { return std::abs(rrl::problem::wrap_angle(x[2])) < up_angle; }
  template <class Rng>
  State initial_state(Rng& rng) const {
    return {0.0, 0.0, rrl::uniform(rng, -kPi, kPi), 0.0};
  }
  State start_at(double alpha0) const { return {0.0, 0.0, alpha0, 0.0}; }
  void validate() const {
    rrl::plant::validate_parameters(plant);
    control_cost[0].validate();
    disturbance_cost[0].validate();
  }
};

/// How it is learned: a 7×7×21×21 value grid (21,609 bases, the cart-pole's size) over
/// (θ, θ̇, α, α̇): θ over the arm's range ±π; θ̇ over ±10π ≈ ±31 rad/s (the greedy tests' arm
/// reaches 32-40 rad/s before it leaves its range); α periodic, 21 centres; α̇ over ±10π
/// (passing the bottom with the upright's energy: 21.4 rad/s with the arm held, 32 rad/s with
/// the arm free). The model's 2×2×4×2×2 grid over (θ, θ̇, α, α̇, u), u over ±0.05 N·m.
/// LearnerSettings{} with only the scheme set. With them neither value-gradient scheme learns
/// the swing-up in 1000 trials (seeds 1-10): the greedy tests bring the pendulum up within
/// 0.2-0.6 s and do not catch it, the arm leaving its range within about a second. The
/// QUBE-Servo 2 is fast for the paper's Δt = 0.01 s and time constants: full torque takes the
/// arm from the middle of its range to an end in about 0.11 s (∂θ̈/∂u = 9,946 rad/s² per N·m at
/// the goal, the pendulum's coupling included: `zoo furuta robust-rule`'s B1), the upright's
/// unstable pole is 14.6 s⁻¹, the pendulum's period 0.59 s
/// (docs/ZOO.md#where-a-plant-misses-and-what-diagnose-shows).
struct FurutaRecipe {
  using Problem = FurutaSwingUp;
  static rrl::learn::NGnetArchitecture architecture() {
    const double u_max = Problem::kTorqueBound;
    rrl::learn::NGnetArchitecture a;
    a.value_grid = {{-kPi, kPi, 7, false},
                    {-10 * kPi, 10 * kPi, 7, false},
                    {-kPi, kPi, 21, true},
                    {-10 * kPi, 10 * kPi, 21, false}};
    a.model_grid = {{-kPi, kPi, 2, false},
                    {-10 * kPi, 10 * kPi, 2, false},
                    {-kPi, kPi, 4, true},
                    {-10 * kPi, 10 * kPi, 2, false},
                    {-u_max, u_max, 2, false}};
    return a;
  }
  static rrl::learn::LearnerSettings default_settings(rrl::learn::Scheme scheme) {
    return library_settings(scheme);
  }
  // No printed γ: a robust scheme learns with the rule's (rrl/problem/linear_game.h), as every
  // zoo plant; `zoo PLANT robust-rule` prints it.
};

/// The library's Jacobian check at points (θ, θ̇, α, α̇, u, w) where every term acts.
inline rrl::plant::JacobianCheck check_plant(const FurutaPendulum& plant) {
  using V1 = Eigen::Matrix<double, 1, 1>;
  using X = Eigen::Vector4d;
  return rrl::plant::check_jacobians<FurutaPendulum>(
      plant, {{X(0.3, 2.0, 0.4, -3.0), V1(0.02), V1(0.003)},
              {X(-1.0, -5.0, 2 * kPi / 3, 8.0), V1(-0.04), V1(-0.005)},
              {X(2.0, 10.0, -2.5, -15.0), V1(0.05), V1(0.001)},
              {X(-0.5, 1.0, kPi + 0.2, 20.0), V1(-0.01), V1(0.004)}});
}

}  // namespace zoo
