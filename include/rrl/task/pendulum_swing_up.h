#pragma once
/// \file
/// The pendulum swing-up task of section 4.2 and appendix A.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "rrl/approx/ngnet.h"
#include "rrl/learn/learner.h"
#include "rrl/plant/pendulum.h"
#include "rrl/reward/costs.h"
#include "rrl/task/task.h"

namespace rrl {

/// Swing-up of the pendulum (A.2) with the reward (A.3)
///   q = (cos θ - 1) - R u² + γ² w²,  R = 0.05.
/// Trials of 20 s from θ(0) ~ U(-π, π), θ̇(0) = 0; over-rotation |θ| > 5π ends a trial with
/// r = -2 for 0.5 s; t_up is the time with |θ| < π/4, θ wrapped (4.2.1).
/// γ = ∞ (the standard policy) means no disturbance and no Ω term.
struct PendulumSwingUp {
  using Plant = Pendulum;
  static constexpr const char* kName = "pendulum_swing_up";

  Pendulum plant;
  std::array<QuadraticCost, 1> control_cost{{{0.05}}};             // R
  std::array<QuadraticCost, 1> disturbance_cost{{{0.25 * 0.25}}};  // γ²
  double trial_duration = 20.0;
  double over_rotation = 5 * kPi;
  double up_angle = kPi / 4;
  double terminal_reward = -2.0;
  double terminal_duration = 0.5;
  double success_time = 5.0;        ///< a test trial succeeds when t_up > success_time (4.2.3)
  double test_angle = 5 * kPi / 6;  ///< θ(0) of the robustness tests (Fig. 7, Table 1)

  static constexpr bool kHasGamma = true;  ///< Ω(w) = γ² w² (3.4)
  double gamma() const { return std::sqrt(disturbance_cost[0].weight); }
  void set_gamma(double g) { disturbance_cost[0].weight = g * g; }

  double state_reward(const Eigen::Vector2d& x) const { return std::cos(x[0]) - 1.0; }  // (A.3)
  bool failed(const Eigen::Vector2d& x) const { return std::abs(x[0]) > over_rotation; }
  bool up(const Eigen::Vector2d& x) const { return std::abs(wrap_angle(x[0])) < up_angle; }
  template <class Rng>
  Eigen::Vector2d initial_state(Rng& rng) const {
    std::uniform_real_distribution<double> u(-kPi, kPi);
    return Eigen::Vector2d(u(rng), 0.0);
  }
  /// The state at rest at angle theta0 (Fig. 7 and Table 1 start from 5π/6).
  Eigen::Vector2d start_at(double theta0) const { return Eigen::Vector2d(theta0, 0.0); }
  static constexpr int kAngle = 0;  ///< θ's index in the state

  /// 21×21 bases over (θ, θ̇) (4.2): θ periodic, 21 centres over [-π, π); θ̇ over [-2π, 2π].
  /// (The paper gives the counts only; the θ̇ range covers the speeds of a swing-up, ~ 2√(g/l).)
  static std::vector<Axis> value_grid() {
    return {{-kPi, kPi, 21, true}, {-2 * kPi, 2 * kPi, 21, false}};
  }
  /// 4×4×2 bases over (θ, θ̇, u) for the dynamics model (4.2): θ periodic, θ̇ over [-2π, 2π], u
  /// over [-10, 10] N·m. With two centres on u the model is a sigmoid in u, near-linear over
  /// |u| < 10 (slope set by the spacing): the range covers the torques the learners use.
  static std::vector<Axis> model_grid() {
    return {{-kPi, kPi, 4, true}, {-2 * kPi, 2 * kPi, 4, false}, {-10.0, 10.0, 2, false}};
  }
  /// The learning settings of 4.2.1 for a scheme (LearnerSettings' defaults are these), with
  /// the noise on the action (learner.h, NoisePlacement).
  static LearnerSettings paper_settings(Scheme scheme) {
    LearnerSettings s;
    s.scheme = scheme;
    return s;
  }
  /// What pendulum_swingup learns with: paper_settings with two changes, the same as the
  /// cart-pole's (docs/PENDULUM.md has the runs; `--setting sigma_w=1.5 --setting
  /// charge_noise=true` gives the printed settings back):
  ///  - σ_w = 0.5 instead of 1.5 (robust schemes). With the noise on the action, σ_w is a torque
  ///    [N·m]; the reward pays the disturber's noise its cost γ² n_w² as a credit to the
  ///    controller, γ² σ_w² a second where σ_w is at its maximum, i.e. near upright (2.25/s at
  ///    γ = 1 with 1.5). With 1.5 neither scheme acquires the swing-up at γ = 1.0 (8 of 10
  ///    learners needed: the actor-disturber-critic's all diverge, 6 of 10 value-gradient ones
  ///    swing up), although the paper lowered γ from 1.0; and the actor-disturber-critic learns at
  ///    γ = 0.45 only in some seeds (mean t_up 9.0 s, one run diverging). With 0.5 both schemes
  ///    acquire at γ = 1.0, and the actor-disturber-critic's disturber still learns (its |w| on
  ///    the grid is up to 1.8 N·m; its controllers swing up a 10% heavier pendulum than the
  ///    actor-critic's).
  ///  - charge_noise = false (value-gradient schemes): their critics are charged for the greedy
  ///    actions. The value-gradient disturber is greedy (4.9): its noise is not needed to learn
  ///    it, and charging it only biases V. With σ_w = 0.5 and the noise charged, Fig. 7 holds in
  ///    5 of 10 pairs instead of 9.
  static LearnerSettings default_settings(Scheme scheme) {
    LearnerSettings s = paper_settings(scheme);
    if (is_robust(scheme)) s.sigma_w = 0.5;
    if (is_value_gradient(scheme)) s.charge_noise = false;
    return s;
  }
  /// γ of 4.2.1: 0.45 for the actor-disturber-critic, 0.25 for the value-gradient policy, ∞ for
  /// the standard schemes.
  static double paper_gamma(Scheme scheme) {
    switch (scheme) {
      case Scheme::kActorDisturberCritic:
        return 0.45;
      case Scheme::kValueGradientRobust:
        return 0.25;
      default:
        return std::numeric_limits<double>::infinity();
    }
  }

  void validate() const {
    validate_parameters(plant);
    control_cost[0].validate();
    disturbance_cost[0].validate();
  }
};

}  // namespace rrl
