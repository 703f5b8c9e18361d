// The TD critic (learn/critic.h, 3.7-3.10): the TD error shrinks on a fixed policy; the rate rule.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "learn/pendulum_learners.h"
#include "rrl/io/controller.h"
#include "rrl/learn/controllers.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/linear_case.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace rrl {
namespace {

using testing::ExactGainSettings;
using testing::PendulumLearner;

double MeanAbsTd(recipes::LinearLearner& learner, const problem::LinearBalance& task, int trials) {
  double s = 0.0;
  for (int t = 0; t < trials; ++t)
    s += learner.run_trial(task.initial_state(learner.rng()), {learn::Mode::kLearn, t}).mean_abs_td;
  return s / trials;
}

TEST(TdCritic, ErrorShrinksOnAFixedPolicy) {
  // The analytic H∞ actor and disturber held fixed (η_u = η_w = 0) with the paper's exploration
  // noise: only the critic learns (3.9, 3.10). Its mean |δ| must fall (the noise keeps a floor
  // under it) and its P must reach the analytic P, the value of that policy, to 3%.
  problem::LinearBalance task;
  recipes::LinearCaseOptions options;
  recipes::LinearLearner learner = recipes::make_linear_adc(task, options, 7);
  const auto exact = hinf::solve_game_riccati(recipes::linear_game(task, 1.0));
  learn::LearnerSettings s = learner.settings();
  s.eta_u = s.eta_w = 0.0;
  approx::LinearMap actor(2, 1), disturber(2, 1);
  actor.weights() = exact.K_u;
  disturber.weights() = exact.K_w;
  recipes::LinearLearner fixed(task, s, learner.critic(), actor, disturber, std::nullopt, 7);
  const double first = MeanAbsTd(fixed, task, 20);
  MeanAbsTd(fixed, task, 5000);
  const double later = MeanAbsTd(fixed, task, 500);
  EXPECT_LT(later, 0.7 * first) << "first " << first << " later " << later;
  const Eigen::MatrixXd P = fixed.critic().P();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(P(i, j), exact.P(i, j), 0.03 * exact.P(i, j)) << i << j;
}

TEST(CriticRate, FeatureEnergyRuleScalesByTheCriticsEnergyAndNeedsBoundedFeatures) {
  // eta_rule = feature_energy: η = eta / E|φ|² of the learner's own critic (learn/critic.h);
  // fixed: η = eta. A quadratic-form critic (4.1) has unbounded features: the rule is refused.
  problem::PendulumSwingUp pendulum;
  const auto architecture = recipes::PendulumSwingUpRecipe::architecture();
  learn::LearnerSettings s =
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard);
  EXPECT_EQ(learn::make_ngnet_learner(pendulum, architecture, s, 1).critic_rate(), 10.0);
  s.eta_rule = learn::EtaRule::kFeatureEnergy;
  s.eta = 3.0;
  const double energy =
      approx::mean_feature_energy(architecture.value_grid, learn::kDefaultWindowRadius);
  EXPECT_EQ(learn::make_ngnet_learner(pendulum, architecture, s, 1).critic_rate(), 3.0 / energy);
  problem::LinearBalance task;
  recipes::LinearCaseOptions options;
  recipes::LinearLearner linear = recipes::make_linear_adc(task, options, 7);
  learn::LearnerSettings ls = linear.settings();
  ls.eta_rule = learn::EtaRule::kFeatureEnergy;
  EXPECT_THROW(recipes::LinearLearner(task, ls, linear.critic(), *linear.actor(),
                                      *linear.disturber(), std::nullopt, 7),
               std::invalid_argument);
}

}  // namespace
}  // namespace rrl
