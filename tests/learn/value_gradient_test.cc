// The value-gradient policy (learn/value_gradient.h, 3.18-3.21).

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

}  // namespace
}  // namespace rrl
