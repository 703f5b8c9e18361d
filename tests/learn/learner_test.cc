// The learner (learn/learner.h): its networks from the scheme, its settings checked before use,
// divergence, and the greedy closed loop of its queries.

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

TEST(ClosedLoop, ZeroWeightsGiveTheFreePendulumsPoles) {
  // V ≡ 0 gives u* ≡ 0: the closed loop is the free pendulum. At rest at the bottom (θ = π)
  // ml² θ̈ = -μ θ̇ - mgl (θ - π): poles -μ/(2ml²) ± i √(g/l - (μ/2ml²)²).
  problem::PendulumSwingUp task;
  auto settings = ExactGainSettings(learn::Scheme::kValueGradientStandard);
  auto learner = PendulumLearner(task, settings, 1);
  const Eigen::Matrix2d j = learner.closed_loop_jacobian(Eigen::Vector2d(reward::kPi, 0.0));
  const Eigen::Vector2cd poles = j.eigenvalues();
  const double decay = task.plant.mu / (2 * task.plant.m * task.plant.l * task.plant.l);
  const double omega = std::sqrt(task.plant.g / task.plant.l - decay * decay);
  constexpr double kPoleTolerance = 1e-9;  // Jets: exact up to rounding
  EXPECT_NEAR(poles[0].real(), -decay, kPoleTolerance);
  EXPECT_NEAR(std::abs(poles[0].imag()), omega, kPoleTolerance);
  EXPECT_NEAR(poles[1].real(), -decay, kPoleTolerance);
  EXPECT_NEAR(poles[0].imag(), -poles[1].imag(), kPoleTolerance);
}

TEST(ClosedLoop, JacobianMatchesCentralDifferencesOfTheClosedLoopField) {
  // J = ∂f/∂x + ∂f/∂u ∂u*/∂x (Jets for f, differences for u*) against central differences of
  // the whole field x -> f(x, u*(x), 0) with another step, on a critic with random weights; the
  // pendulum has no Coulomb friction, so the field is smooth. Both carry O(h²) truncation and
  // O(ε/h) rounding: they agree to 1e-5 relative to the largest entry.
  problem::PendulumSwingUp task;
  auto settings = ExactGainSettings(learn::Scheme::kValueGradientStandard);
  auto learner = PendulumLearner(task, settings, 2);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 0.3);
  for (int k = 0; k < learner.critic().size(); ++k) learner.critic().weights()(0, k) = n(rng);
  const auto field = [&](const Eigen::Vector2d& x) {
    const auto u = learner.greedy_action(x).first;
    Eigen::Vector2d xdot;
    const Eigen::Matrix<double, 1, 1> w = Eigen::Matrix<double, 1, 1>::Zero();
    learner.environment()(x.data(), u.data(), w.data(), xdot.data());
    return xdot;
  };
  constexpr double kStep = 1e-4, kAgreement = 1e-5;
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(reward::kPi, 0.0), Eigen::Vector2d(0.3, -1.0),
                                   Eigen::Vector2d(-2.0, 4.0)}) {
    const Eigen::Matrix2d j = learner.closed_loop_jacobian(x);
    Eigen::Matrix2d fd;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d e = Eigen::Vector2d::Unit(i) * kStep;
      fd.col(i) = (field(x + e) - field(x - e)) / (2 * kStep);
    }
    EXPECT_LT((j - fd).cwiseAbs().maxCoeff(), kAgreement * std::max(1.0, fd.cwiseAbs().maxCoeff()))
        << "at " << x.transpose() << "\n"
        << j << "\n"
        << fd;
  }
  EXPECT_THROW(learner.closed_loop_jacobian(Eigen::Vector2d::Zero(), 0.0), std::invalid_argument);
}

TEST(Learner, CriticStartsAtTheInitialValueEverywhere) {
  // initial_value sets every critic weight; the normalized bases sum to 1 (D.2), so V is that
  // constant at every state, inside the grid's box and beyond it, up to the rounding of the
  // partition of unity over the window. A controller file keeps the setting; one written before
  // the setting existed reads as 0 (4.2.1).
  constexpr double kPartition = 1e-12;
  problem::CartPoleSwingUp task;
  auto settings =
      recipes::CartPoleSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard);
  settings.initial_value = -1.0;
  auto learner =
      learn::make_ngnet_learner(task, recipes::CartPoleSwingUpRecipe::architecture(), settings, 1);
  std::mt19937 rng(9);
  std::normal_distribution<double> normal(0.0, 3.0);
  for (int t = 0; t < 20; ++t) {
    const Eigen::Vector4d x(normal(rng), normal(rng), normal(rng), 3 * normal(rng));
    EXPECT_NEAR(learner.value(x), -1.0, kPartition);
    EXPECT_LT(learner.value_gradient(x).cwiseAbs().maxCoeff(), kPartition);
  }
  auto j = io::controller_to_json(learner, 1);
  EXPECT_EQ(j["settings"]["initial_value"], -1.0);
  j["settings"].erase("initial_value");
  EXPECT_EQ(io::settings_from_json(j["settings"], "old file").initial_value, 0.0);
  settings.initial_value = std::numeric_limits<double>::infinity();
  EXPECT_THROW(settings.validate(), std::invalid_argument);
}

TEST(Learner, RejectsMismatchedApproximatorsAndSettings) {
  problem::PendulumSwingUp task;
  learn::LearnerSettings s =
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kActorCritic);
  EXPECT_THROW(
      learn::NGnetLearner<problem::PendulumSwingUp>(
          task, s, approx::NGnet(recipes::PendulumSwingUpRecipe::architecture().value_grid),
          std::nullopt, std::nullopt, std::nullopt, 1),
      std::invalid_argument);  // actor-critic without an actor
  s.kappa = 0.0;
  EXPECT_THROW(PendulumLearner(task, s, 1), std::invalid_argument);
  s = recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust);
  EXPECT_THROW(
      learn::NGnetLearner<problem::PendulumSwingUp>(
          task, s, approx::NGnet(recipes::PendulumSwingUpRecipe::architecture().value_grid),
          std::nullopt, std::nullopt,
          approx::NGnet(recipes::PendulumSwingUpRecipe::architecture().value_grid, 2), 1),
      std::invalid_argument);  // a model over (x) instead of (x, u)
  // The scheme's family owns its networks (Learner::Policy): a value-gradient scheme takes no
  // actor, an actor-disturber scheme no model.
  const auto grid = recipes::PendulumSwingUpRecipe::architecture();
  EXPECT_THROW(learn::NGnetLearner<problem::PendulumSwingUp>(
                   task, s, approx::NGnet(grid.value_grid), approx::NGnet(grid.value_grid, 1),
                   std::nullopt, approx::NGnet(grid.model_grid, 2), 1),
               std::invalid_argument);
  s = recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kActorDisturberCritic);
  EXPECT_THROW(learn::NGnetLearner<problem::PendulumSwingUp>(
                   task, s, approx::NGnet(grid.value_grid), approx::NGnet(grid.value_grid, 1),
                   approx::NGnet(grid.value_grid, 1), approx::NGnet(grid.model_grid, 2), 1),
               std::invalid_argument);
  EXPECT_NO_THROW(learn::NGnetLearner<problem::PendulumSwingUp>(
      task, s, approx::NGnet(grid.value_grid), approx::NGnet(grid.value_grid, 1),
      approx::NGnet(grid.value_grid, 1), std::nullopt, 1));
}

TEST(Learner, RejectsSettingsBeforeUsingThem) {
  // Settings are validated before the trace and the noise are built from them: κ = 0 would
  // make the trace's decay -∞ (its epoch length a float-to-int overflow), τ_n = 0 the noise's.
  problem::PendulumSwingUp task;
  learn::LearnerSettings s =
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard);
  s.kappa = 1e-300;
  EXPECT_THROW(PendulumLearner(task, s, 1), std::invalid_argument);
  s = recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard);
  s.tau_n = 0.0;
  EXPECT_THROW(PendulumLearner(task, s, 1), std::invalid_argument);
  s = recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard);
  s.state_bound = 0.0;
  EXPECT_THROW(PendulumLearner(task, s, 1), std::invalid_argument);
  EXPECT_THROW(learn::LazyTdTrace(10, 1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(learn::LazyTdTrace(10, 0.5, 0.0), std::invalid_argument);
}

TEST(Learner, RejectsTrialsTooLongToCount) {
  // trial_duration / Δt beyond an int's range is an error, not a wrapped step count.
  problem::PendulumSwingUp task;
  learn::LearnerSettings s = ExactGainSettings(learn::Scheme::kValueGradientStandard);
  auto learner = PendulumLearner(task, s, 1);
  learner.task().trial_duration = 1e12;
  EXPECT_THROW(learner.run_trial(Eigen::Vector2d(3.0, 0.0), {learn::Mode::kGreedy}),
               std::invalid_argument);
  learner.task().trial_duration = std::nan("");
  EXPECT_THROW(learner.run_trial(Eigen::Vector2d(3.0, 0.0), {learn::Mode::kGreedy}),
               std::invalid_argument);
}

TEST(Learner, StateBeyondTheBoundIsDivergence) {
  // A state that leaves ±state_bound stops the run as NaN would: with the bound at 1, the
  // untrained pendulum falls from θ = 0.9 rad past θ = 1 within a few steps. A start outside
  // the bound is bad input.
  problem::PendulumSwingUp task;
  learn::LearnerSettings s = ExactGainSettings(learn::Scheme::kValueGradientStandard);
  s.state_bound = 1.0;
  auto learner = PendulumLearner(task, s, 1);
  EXPECT_THROW(learner.run_trial(Eigen::Vector2d(0.9, 0.0), {learn::Mode::kLearn}),
               rrl::DivergenceError);
  EXPECT_THROW(learner.run_trial(Eigen::Vector2d(0.0, 1.5), {learn::Mode::kGreedy}),
               std::invalid_argument);
  EXPECT_THROW(learner.run_trial(Eigen::Vector2d(std::nan(""), 0.0), {learn::Mode::kGreedy}),
               std::invalid_argument);
}

TEST(Learner, DivergenceStopsWithTrialAndStep) {
  // An absurd critic learning rate makes V explode: the learner must stop with an error naming
  // the trial and the step, not carry NaN on.
  problem::PendulumSwingUp task;
  task.set_gamma(std::numeric_limits<double>::infinity());
  learn::LearnerSettings s = ExactGainSettings(learn::Scheme::kValueGradientStandard);
  s.eta = 1e9;
  auto learner = PendulumLearner(task, s, 1);
  try {
    for (int t = 0; t < 20; ++t)
      learner.run_trial(task.initial_state(learner.rng()), {learn::Mode::kLearn, t});
    FAIL() << "no divergence detected";
  } catch (const rrl::DivergenceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("trial "), std::string::npos) << what;
    EXPECT_NE(what.find("step "), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rrl
