// Learners: short runs that check real properties of the TD critic, the policies and the model.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "rrl/io/controller.h"
#include "rrl/learn/controllers.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/linear_case.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace rrl {
namespace {

// The feature-gradient input gain and the Jet one sum the same products in another order.
constexpr double kGainAgreement = 1e-12;

// The pendulum recipe's settings for `scheme` with the plant's exact input gain ∂f/∂u.
learn::LearnerSettings ExactGainSettings(learn::Scheme scheme) {
  learn::LearnerSettings s = recipes::PendulumSwingUpRecipe::default_settings(scheme);
  s.input_gain = learn::InputGain::kExact;
  return s;
}

// A pendulum learner on the recipe's networks.
learn::NGnetLearner<problem::PendulumSwingUp> PendulumLearner(const problem::PendulumSwingUp& task,
                                                              const learn::LearnerSettings& s,
                                                              std::uint64_t seed) {
  return learn::make_ngnet_learner(task, recipes::PendulumSwingUpRecipe::architecture(), s, seed);
}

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

TEST(ValueGradientPolicy, ActionHasTheSignOfTheValueGradient) {
  // u = (1/2R) ∂f/∂u' ∂V/∂x' (4.8) with ∂f/∂u = (0, 1/ml²): u has the sign of ∂V/∂θ̇, and w
  // (4.9) the opposite sign, on a critic with random weights.
  problem::PendulumSwingUp task;
  task.set_gamma(0.25);
  auto settings = ExactGainSettings(learn::Scheme::kValueGradientRobust);
  auto learner = PendulumLearner(task, settings, 3);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < learner.critic().size(); ++k) learner.critic().weights()(0, k) = n(rng);
  auto f = learner.critic().make_features();
  int checked = 0;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d x(3 * n(rng), 2 * n(rng));
    learner.critic().features(x.data(), &f);
    double grad[2];
    learner.critic().gradient(f, grad);
    const auto [u, w] = learner.greedy_action(x);
    if (std::abs(grad[1]) < 1e-6) continue;
    EXPECT_GT(u[0] * grad[1], 0.0);
    EXPECT_LT(w[0] * grad[1], 0.0);
    EXPECT_NEAR(u[0], grad[1] / (2 * 0.05), 1e-9);          // (4.8) with m = l = 1
    EXPECT_NEAR(w[0], -grad[1] / (2 * 0.25 * 0.25), 1e-9);  // (4.9)
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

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

TEST(DynamicsModel, InputGainApproachesOneOverMassLengthSquared) {
  // A 4×4×2 model learned online (D.8) during 400 trials of the standard value-gradient learner
  // on a pendulum with m = 1.5, l = 1: ∂f̂/∂u at u = 0 (D.9, through Jets) must approach
  // (0, 1/(m l²)) = (0, 0.667) over the visited states. (With two centres on u the model is a
  // sigmoid in u: fitted to a linear gain over the torques used, its slope at u = 0 comes out
  // steeper than the true gain where large torques are used.)
  problem::PendulumSwingUp task;
  task.plant.m = 1.5;
  task.set_gamma(std::numeric_limits<double>::infinity());
  auto learner = PendulumLearner(
      task, recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard),
      5);
  learn::LearnedController<problem::PendulumSwingUp> record;
  learn::learn_trials(learner, 400, &record);
  // Over a grid of states a swing-up visits, the mean gain is within 10% and every one within
  // 25% (measured: 0.52 to 0.77; the worst near upright at speed, where the V-modulated noise
  // σ_u → 0 leaves the model little excitation of u to learn from); the θ-row stays near 0.
  double sum = 0.0;
  int count = 0;
  for (double theta = -reward::kPi; theta < reward::kPi; theta += reward::kPi / 4)
    for (double rate : {-3.0, -1.0, 0.0, 1.0, 3.0}) {
      const auto gain = learner.model_input_gain(Eigen::Vector2d(theta, rate));
      const auto fast = learner.model_input_gain_from_features(Eigen::Vector2d(theta, rate));
      EXPECT_NEAR(fast(0, 0), gain(0, 0), kGainAgreement);
      EXPECT_NEAR(fast(1, 0), gain(1, 0), kGainAgreement);
      EXPECT_NEAR(gain(1, 0), 1 / 1.5, 0.25 / 1.5) << "at " << theta << ", " << rate;
      EXPECT_NEAR(gain(0, 0), 0.0, 0.05) << "at " << theta << ", " << rate;
      sum += gain(1, 0);
      ++count;
    }
  EXPECT_NEAR(sum / count, 1 / 1.5, 0.10 / 1.5);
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

TEST(Learner, ModelInputGainFromFeaturesMatchesJets) {
  // The loop's input gain (the model's double feature gradient) against the Jet derivative of
  // the model (D.9) on the cart-pole's 5-D model with random weights, at random states.
  problem::CartPoleSwingUp task;
  auto learner = learn::make_ngnet_learner(
      task, recipes::CartPoleSwingUpRecipe::architecture(),
      recipes::CartPoleSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust), 3);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto& w = learner.model()->weights();
  for (int o = 0; o < w.rows(); ++o)
    for (int k = 0; k < w.cols(); ++k) w(o, k) = normal(rng);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector4d x(2 * normal(rng), 2 * normal(rng), 3 * normal(rng), 5 * normal(rng));
    const auto jet = learner.model_input_gain(x);
    const auto fast = learner.model_input_gain_from_features(x);
    for (int o = 0; o < 4; ++o) EXPECT_NEAR(fast(o, 0), jet(o, 0), kGainAgreement) << o;
  }
}

TEST(ControllerFile, ReloadsToTheSameActions) {
  problem::PendulumSwingUp task;
  task.set_gamma(0.45);
  auto learner = PendulumLearner(
      task, recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kActorDisturberCritic),
      11);
  learn::LearnedController<problem::PendulumSwingUp> record;
  learn::learn_trials(learner, 5, &record);
  const auto text = io::controller_to_json(learner, 11).dump();
  auto loaded = io::controller_from_json<problem::PendulumSwingUp>(
      io::parse_controller_text(text, "mem"), "mem");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-6, 6);
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d x(u(rng), u(rng));
    const auto a = learner.greedy_action(x);
    const auto b = loaded.greedy_action(x);
    EXPECT_EQ(a.first[0], b.first[0]);
    EXPECT_EQ(a.second[0], b.second[0]);
    EXPECT_EQ(learner.value(x), loaded.value(x));
  }
  EXPECT_EQ(io::controller_to_json(loaded, 11).dump(), text);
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

TEST(LearnControllers, ReportsADivergingLearnerAndKeepsTheOthers) {
  // learn_controllers does not throw for a learner that diverges: it records the message and
  // stops that learner (complete = false); a learner that does not diverge finishes.
  problem::PendulumSwingUp task;
  task.set_gamma(std::numeric_limits<double>::infinity());
  learn::LearnerSettings s = ExactGainSettings(learn::Scheme::kValueGradientStandard);
  s.eta = 1e9;
  learn::LearnOptions options;
  options.trials = 20;
  options.controllers = 2;
  options.threads = 2;
  std::vector<learn::LearnedController<problem::PendulumSwingUp>> out;
  ASSERT_NO_THROW(out = learn::learn_controllers(
                      task, recipes::PendulumSwingUpRecipe::architecture(), s, options));
  for (const auto& c : out) {
    EXPECT_FALSE(c.complete);
    EXPECT_NE(c.divergence.find("trial "), std::string::npos) << c.divergence;
    EXPECT_LT(c.t_up.size(), 20u);
  }
  s.eta = 10.0;
  options.trials = 3;
  out = learn::learn_controllers(task, recipes::PendulumSwingUpRecipe::architecture(), s, options);
  for (const auto& c : out) {
    EXPECT_TRUE(c.complete);
    EXPECT_TRUE(c.divergence.empty());
    EXPECT_EQ(c.t_up.size(), 3u);
  }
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
