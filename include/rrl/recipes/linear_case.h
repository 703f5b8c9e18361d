#pragma once
/// \file
/// The linear-quadratic experiment of section 4.1: the learners of 4.1.1 and 4.1.2 over the
/// linear pendulum, built with the paper's parameters, and the matching analytic game.

#include <cmath>
#include <cstdint>

#include "rrl/approx/linear.h"
#include "rrl/hinf/game_riccati.h"
#include "rrl/learn/learner.h"
#include "rrl/problem/linear_balance.h"
#include "rrl/recipes/recipe.h"

namespace rrl::recipes {

/// Learner of the linear case: quadratic critic, linear actor and disturber, linear model.
using LinearLearner = learn::Learner<problem::LinearBalance, approx::QuadraticForm,
                                     approx::LinearMap, approx::LinearMap>;

/// Choices the paper leaves open, or where its literal settings miss the analytic solution.
struct LinearCaseOptions {
  /// τ_n: 0.005 s instead of the printed 0.02 s, whose noise, correlated over several steps,
  /// biases the critic's P (docs/DEVIATIONS.md#tau_n).
  double tau_n = 0.005;
  /// Critic V = -x'Px + c instead of (4.2)'s -x'Px: c absorbs the discounted running cost of the
  /// exploration noise, which would otherwise distort P (docs/DEVIATIONS.md#critic_offset).
  bool critic_offset = true;
};

/// The settings of 4.1 as printed: η = 1, η_u = η_w = 0.1, τ = 1, κ = 0.1, τ_n = 0.02, σ_u = 3,
/// σ_w = 2 without modulation; η_M = 10 (D.8); Δt = 0.01 s; identity outputs ("The output
/// functions s_u() and s_w() are identities"). The linear critic has no V0, V1 or initial V.
inline PrintedSettings linear_case_printed_settings(learn::Scheme scheme) {
  PrintedSettings p;
  learn::LearnerSettings& s = p.values;
  s.scheme = scheme;
  s.input_gain = learn::InputGain::kLearnedModel;
  s.actor_output = learn::ActorOutput::kIdentity;
  s.noise = learn::NoisePlacement::kInsideOutput;
  s.dt = 0.01;
  s.tau = 1.0;
  s.kappa = 0.1;
  s.eta_rule = learn::EtaRule::kFixed;  // linear features are unbounded: no feature energy
  s.eta = 1.0;
  s.eta_u = 0.1;
  s.eta_w = 0.1;
  s.eta_model = 10.0;
  s.tau_n = 0.02;
  s.sigma_u = 3.0;
  s.sigma_w = 2.0;
  s.charge_noise = true;  // q charges the actions taken, noise included (3.3)
  s.modulate_noise = false;
  s.v0 = -2.0;  // not printed, and unused: without modulation and for a quadratic critic
  s.v1 = 0.0;
  s.initial_value = 0.0;
  p.not_printed = {"v0", "v1", "initial_value"};
  return p;
}

/// What linear_hinf learns with: the printed settings with the noise on the action and
/// `options`' τ_n (docs/DEVIATIONS.md#noise, #tau_n).
inline learn::LearnerSettings linear_case_settings(learn::Scheme scheme,
                                                   const LinearCaseOptions& options) {
  learn::LearnerSettings s = linear_case_printed_settings(scheme).values;
  s.noise = learn::NoisePlacement::kOnAction;
  s.tau_n = options.tau_n;
  return s;
}

/// The critic's initial P (4.1.1): {p11, p12, p22} = {-1, -10, -1} printed in the convention
/// V = +x'Px, i.e. P = [[1, 10], [10, 1]] in rrl's V = -x'Px, consistent with the initial actor
/// u = -10θ - θ̇ = -R⁻¹B1'Px (docs/PAPER_NOTES.md#linear-initial-values).
inline approx::QuadraticForm linear_initial_critic(const LinearCaseOptions& options) {
  approx::QuadraticForm critic(2, options.critic_offset);
  Eigen::Matrix2d p;
  p << 1.0, 10.0, 10.0, 1.0;
  critic.set_P(p);
  return critic;
}

/// The actor-disturber-critic of 4.1.1: v^u = (-10, -1), v^w = (0, 0).
inline LinearLearner make_linear_adc(const problem::LinearBalance& task,
                                     const LinearCaseOptions& options, std::uint64_t seed) {
  approx::LinearMap actor(2, 1), disturber(2, 1);
  actor.weights() << -10.0, -1.0;
  return LinearLearner(task, linear_case_settings(learn::Scheme::kActorDisturberCritic, options),
                       linear_initial_critic(options), actor, disturber, std::nullopt, seed);
}

/// The value-gradient robust policy of 4.1.2 with the linear model ẋ - B2 w ≈ Â x + B̂1 u (4.5),
/// Â = 0, B̂1 = 0 at the start. The model's weights are [Â B̂1].
inline LinearLearner make_linear_value_gradient(const problem::LinearBalance& task,
                                                const LinearCaseOptions& options,
                                                std::uint64_t seed) {
  return LinearLearner(task, linear_case_settings(learn::Scheme::kValueGradientRobust, options),
                       linear_initial_critic(options), std::nullopt, std::nullopt,
                       approx::LinearMap(3, 2), seed);
}

/// The analytic game of the task: (B.1), Q, R, γ and τ.
inline hinf::GameProblem linear_game(const problem::LinearBalance& task, double tau) {
  hinf::GameProblem p;
  p.A = task.plant.A();
  p.B1 = task.plant.B1();
  p.B2 = task.plant.B2();
  p.Q = task.Q;
  p.R = Eigen::MatrixXd::Constant(1, 1, task.control_cost[0].weight);
  p.gamma = task.gamma();
  p.tau = tau;
  return p;
}

}  // namespace rrl::recipes
