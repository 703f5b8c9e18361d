// The dynamics model (learn/model.h, D.7-D.9): its input gain learned and through Jets.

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

// The feature-gradient input gain and the Jet one sum the same products in another order.
constexpr double kGainAgreement = 1e-12;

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

}  // namespace
}  // namespace rrl
