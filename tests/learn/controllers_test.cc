// Learning many controllers (learn/controllers.h): a diverging learner among them.

#include "rrl/learn/controllers.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "learn/pendulum_learners.h"
#include "rrl/io/controller.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/linear_case.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace rrl {
namespace {

using testing::ExactGainSettings;
using testing::PendulumLearner;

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

}  // namespace
}  // namespace rrl
