// The robustness searches: the DIRECT-L + bisection boundary search on known functions, and the
// maximum-parameter search on a learned controller against a fine grid scan of it.

#include <gtest/gtest.h>

#include <cmath>

#include "rrl/learn/controllers.h"
#include "rrl/search/robustness.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace rrl::search {
namespace {

TEST(BoundarySearch, FindsAMonotoneBoundaryWithinTolerance) {
  for (double boundary : {1.37, 4.2, 9.93}) {
    int calls = 0;
    const auto r = largest_passing(
        [&](double x) {
          ++calls;
          return TestOutcome{x <= boundary, 0.5};
        },
        {1.0, 10.0, 0.01, 20, 60});
    ASSERT_TRUE(r.found);
    EXPECT_LE(r.value, boundary);
    EXPECT_GT(r.value, boundary - 0.01) << boundary;
    EXPECT_EQ(r.evaluations, calls);  // every test counted once
    EXPECT_LT(r.evaluations, 40);     // a 0.01 grid over [1, 10] would take 901
  }
}

TEST(BoundarySearch, PrefersTheLargestPassingRegionOverTheFirstBoundary) {
  // Passes on [1, 3] and again on [6, 7.5]: the largest passing value is 7.5, not 3.
  const auto r = largest_passing(
      [](double x) {
        return TestOutcome{x <= 3.0 || (x >= 6.0 && x <= 7.5), 0.0};
      },
      {1.0, 10.0, 0.01, 20, 60});
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.value, 7.5, 0.01);
}

TEST(BoundarySearch, ReportsNothingWhenNothingPassesAndRejectsBadRanges) {
  const auto r = largest_passing(
      [](double) {
        return TestOutcome{false, 0.2};
      },
      {0.0, 1.0, 0.01, 10, 20});
  EXPECT_FALSE(r.found);
  EXPECT_THROW(largest_passing([](double) { return TestOutcome{}; }, {1.0, 1.0, 0.01, 10, 20}),
               std::invalid_argument);
  EXPECT_THROW(
      largest_passing([](double x) -> TestOutcome { throw std::runtime_error(std::to_string(x)); },
                      {0.0, 1.0, 0.01, 10, 20}),
      std::runtime_error);  // an exception from the test reaches the caller
}

TEST(AcquisitionTest, StopsAtTheLearnerThatDecidesItForAnyThreadCount) {
  // Six 3-trial learners; the success time decides the verdicts: above the trial length every
  // learner fails, below zero every one succeeds. The test is judged in seed order and ends as
  // soon as the verdict is certain: the 3rd failure when 4 of 6 are required, the 4th success.
  problem::PendulumSwingUp task;
  AcquisitionTest a;
  a.settings =
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust);
  a.architecture = recipes::PendulumSwingUpRecipe::architecture();
  a.trials = 3;
  a.controllers = 6;
  a.required = 4;
  a.theta0 = task.test_angle;
  struct Case {
    double success_time;
    int required;
    bool passed;
    int runs;
    double closeness;
  };
  for (const Case& c : {Case{1e9, 4, false, 3, 0.0}, Case{-1.0, 4, true, 4, 4.0 / 6},
                        Case{-1.0, 6, true, 6, 1.0}, Case{1e9, 1, false, 6, 0.0}}) {
    task.success_time = c.success_time;
    a.required = c.required;
    for (int threads : {1, 2, 4}) {
      a.threads = threads;
      int runs = 0;
      const TestOutcome t = acquires(task, a, 0.5, &runs);
      EXPECT_EQ(t.passed, c.passed) << c.success_time << " " << c.required << " " << threads;
      EXPECT_EQ(runs, c.runs) << c.success_time << " " << c.required << " " << threads;
      EXPECT_DOUBLE_EQ(t.closeness, c.closeness);
    }
  }
}

TEST(MaxParameter, AgreesWithAFineGridScanOfTheSameController) {
  // A standard value-gradient controller learned for 150 trials (about a second), then the
  // heaviest pendulum it swings up from 5π/6: DIRECT-L + bisection against every 0.01 kg.
  problem::PendulumSwingUp task;
  task.set_gamma(std::numeric_limits<double>::infinity());
  auto learner = learn::make_ngnet_learner(
      task, recipes::PendulumSwingUpRecipe::architecture(),
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard), 2);
  learn::LearnedController<problem::PendulumSwingUp> record;
  learn::learn_trials(learner, 150, &record);
  BoundarySearchOptions o;
  o.lower = 1.0;
  o.upper = 8.0;
  o.xtol = 0.01;
  const auto nlopt = max_parameter(learner, "m", task.test_angle, o);
  const auto grid = max_parameter_grid(learner, "m", task.test_angle, 1.0, 8.0, 0.01);
  ASSERT_TRUE(nlopt.found && grid.found);
  EXPECT_NEAR(nlopt.value, grid.value, 0.05);
  EXPECT_LT(nlopt.evaluations, grid.evaluations / 10);
  // the search changed the environment of copies only: the controller still knows m = 1
  EXPECT_EQ(learner.task().plant.m, 1.0);
  EXPECT_EQ(learner.environment().m, 1.0);
  // and a plant twice as heavy as the answer fails
  EXPECT_FALSE(test_controller(learner, "m", 2 * grid.value + 1, task.test_angle).passed);
  EXPECT_THROW(max_parameter(learner, "mass", task.test_angle, o), std::invalid_argument);
}

}  // namespace
}  // namespace rrl::search
