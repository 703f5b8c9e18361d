// The robustness searches: the DIRECT-L + bisection boundary search and the search from the
// nominal value on functions with known boundaries (failing at the nominal, islands, bounds,
// both directions, xtol), and the parameter searches on learned controllers against scans.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "rrl/learn/controllers.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/search/robustness.h"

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

// The user's example (issue 24): passes up to 0.75, fails to 1.05, passes again to 1.9, fails
// beyond; searched from the nominal 0.1.
TestOutcome islands(double x) { return {x <= 0.75 || (x > 1.05 && x <= 1.9), 0.0}; }

NominalSearchOptions from(double nominal, double bound, double xtol = 0.01) {
  NominalSearchOptions o;
  o.nominal = nominal;
  o.bound = bound;
  o.xtol = xtol;
  return o;
}

TEST(NominalSearch, AFailureAtTheNominalValueIsTheResult) {
  // Fails at 1 but passes on [2, 5]: no maximum is reported, after one test.
  int calls = 0;
  const auto r = search_from_nominal(
      [&](double x) {
        ++calls;
        return TestOutcome{x >= 2 && x <= 5, 0.3};
      },
      from(1.0, 10.0));
  EXPECT_EQ(r.status, NominalStatus::kFailsAtNominal);
  EXPECT_EQ(status_name(r.status), "fails_at_nominal");
  EXPECT_FALSE(r.found);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(r.evaluations, 1);
  ASSERT_EQ(r.tried.size(), 1u);
  EXPECT_EQ(r.tried[0], std::make_pair(1.0, false));
  EXPECT_TRUE(std::isnan(r.first_failure));
  EXPECT_TRUE(r.passing_beyond.empty());
}

TEST(NominalSearch, TheAnswerIsTheFirstFailureAndIslandsBeyondAreReported) {
  for (double bound : {2.0, 5.0}) {
    const auto r = search_from_nominal(islands, from(0.1, bound));
    EXPECT_EQ(r.status, NominalStatus::kBracketed) << bound;
    ASSERT_TRUE(r.found);
    EXPECT_LE(r.value, 0.75);  // not 1.9, the largest passing value
    EXPECT_GT(r.value, 0.75 - 0.01);
    EXPECT_GT(r.first_failure, 0.75);
    EXPECT_LE(r.first_failure - r.value, 0.01 + 1e-12);
    ASSERT_FALSE(r.passing_beyond.empty()) << bound;  // DIRECT-L sampled the island
    for (const auto& [low, high] : r.passing_beyond) {
      EXPECT_GT(low, 1.05) << bound;
      EXPECT_LE(high, 1.9) << bound;
      EXPECT_LE(low, high);
    }
  }
}

TEST(NominalSearch, TheAnswerDoesNotDependOnABoundBeyondTheFirstFailure) {
  // The points tried lie on the ladder 0.1 + k·xtol, so any bound beyond the first failure
  // gives the very same answer (to the last bit), islands or not.
  const auto two = search_from_nominal(islands, from(0.1, 2.0));
  for (double bound : {1.2, 3.0, 5.0, 20.0, 100.0}) {
    const auto r = search_from_nominal(islands, from(0.1, bound));
    EXPECT_EQ(r.status, NominalStatus::kBracketed) << bound;
    EXPECT_EQ(r.value, two.value) << bound;
    EXPECT_EQ(r.first_failure, two.first_failure) << bound;
  }
}

TEST(NominalSearch, ProbesBackFindAFailingGapJustBelowTheAnswer) {
  // Shaped like Table 1's γ = 0.5 seed 7 (docs/PENDULUM.md): passes up to 5.095 kg, fails to
  // 5.245, passes again to 5.275. On that controller, before the probes back from the answer,
  // the search up to 10 kg answered 5.27 (it had tried nothing in 5.10-5.24).
  const auto ragged = [](double m) {
    return TestOutcome{m <= 5.095 || (m > 5.245 && m <= 5.275), 0.0};
  };
  for (double bound : {6.0, 10.0}) {
    const auto r = search_from_nominal(ragged, from(1.0, bound));
    EXPECT_EQ(r.status, NominalStatus::kBracketed) << bound;
    EXPECT_NEAR(r.value, 5.09, 1e-9) << bound;
    EXPECT_NEAR(r.first_failure, 5.10, 1e-9) << bound;
  }
}

TEST(NominalSearch, HonoursXtolOnMonotoneBoundaries) {
  for (double xtol : {0.1, 0.01, 0.001})
    for (double boundary : {1.0371, 4.2049, 9.9301}) {
      int calls = 0;
      const auto r = search_from_nominal(
          [&](double x) {
            ++calls;
            return TestOutcome{x <= boundary, 0.5};
          },
          from(1.0, 10.0, xtol));
      EXPECT_EQ(r.status, NominalStatus::kBracketed) << xtol << " " << boundary;
      EXPECT_LE(r.value, boundary);
      EXPECT_GT(r.first_failure, boundary);
      EXPECT_LE(r.first_failure - r.value, xtol * (1 + 1e-9)) << xtol << " " << boundary;
      EXPECT_EQ(r.evaluations, calls);  // every test counted once
      // a 0.001 ladder over [1, 10] has 9001 points; about 14 probes out, 20 of DIRECT-L, the
      // bisection and 13 probes back take fewer than 56
      EXPECT_LE(r.evaluations, 55);
      EXPECT_TRUE(r.passing_beyond.empty());
    }
}

TEST(NominalSearch, TheSmallestValueMirrorsTheLargest) {
  // The islands example reflected about the nominal 3: passes down to 2.35, fails to 2.05,
  // passes again to 1.2. The search tries the mirror images of the same points.
  const auto up = search_from_nominal(islands, from(0.1, 5.0));
  const auto down = search_from_nominal([](double x) { return islands(3.1 - x); }, from(3.0, -1.9));
  EXPECT_EQ(down.status, NominalStatus::kBracketed);
  EXPECT_NEAR(down.value, 3.1 - up.value, 1e-9);
  EXPECT_NEAR(down.first_failure, 3.1 - up.first_failure, 1e-9);
  EXPECT_GE(down.value, 2.35);
  EXPECT_EQ(down.evaluations, up.evaluations);
  ASSERT_EQ(down.passing_beyond.size(), up.passing_beyond.size());
  for (size_t i = 0; i < up.passing_beyond.size(); ++i) {
    EXPECT_NEAR(down.passing_beyond[i].first, 3.1 - up.passing_beyond[i].second, 1e-9);
    EXPECT_NEAR(down.passing_beyond[i].second, 3.1 - up.passing_beyond[i].first, 1e-9);
  }
}

TEST(NominalSearch, PassingEverywhereReachesTheBound) {
  const auto r = search_from_nominal(
      [](double) {
        return TestOutcome{true, 1.0};
      },
      from(1.0, 7.3, 0.02));
  EXPECT_EQ(r.status, NominalStatus::kPassesToBound);
  EXPECT_EQ(r.value, 7.3);  // the bound itself was tested
  EXPECT_TRUE(std::isnan(r.first_failure));
  const auto down = search_from_nominal(
      [](double) {
        return TestOutcome{true, 1.0};
      },
      from(1.0, 0.25, 0.02));
  EXPECT_EQ(down.status, NominalStatus::kPassesToBound);
  EXPECT_EQ(down.value, 0.25);
}

TEST(NominalSearch, ABudgetOrAStopTooSmallLeavesItUnresolved) {
  NominalSearchOptions o = from(1.0, 10.0, 0.001);
  o.global_evaluations = 2;
  o.max_evaluations = 4;
  const auto r = search_from_nominal([](double x) { return TestOutcome{x <= 4.2, 0.0}; }, o);
  EXPECT_EQ(r.status, NominalStatus::kUnresolved);
  EXPECT_TRUE(r.found);  // the nominal passed: value is the best known so far
  EXPECT_LE(r.value, 4.2);
  EXPECT_EQ(r.evaluations, 4);
  std::atomic<bool> stop{true};
  o.stop = &stop;
  const auto s = search_from_nominal([](double) { return TestOutcome{true, 0.0}; }, o);
  EXPECT_TRUE(s.interrupted);
  EXPECT_FALSE(s.found);  // not even the nominal was tested
  EXPECT_EQ(s.status, NominalStatus::kUnresolved);
  const auto t = search_from_nominal(
      [](double x) -> TestOutcome {
        if (x > 1.0) throw Stopped();
        return {true, 0.0};
      },
      from(1.0, 10.0));
  EXPECT_TRUE(t.interrupted);
  EXPECT_TRUE(t.found);
  EXPECT_EQ(t.value, 1.0);
}

TEST(NominalSearch, RejectsBadRanges) {
  const auto pass = [](double) { return TestOutcome{true, 0.0}; };
  EXPECT_THROW(search_from_nominal(pass, from(1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(search_from_nominal(pass, from(1.0, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(search_from_nominal(pass, from(1.0, 2.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(search_from_nominal(pass, from(0.0, 1e9, 1e-9)), std::invalid_argument);
  EXPECT_THROW(scan_from_nominal(pass, 0.0, 1.0, 1e-6), std::invalid_argument);  // 1e6 points
}

TEST(NominalSearch, AgreesWithAScanOfEveryLadderPoint) {
  // With the scan's step equal to xtol both judge the same points: the same answer exactly.
  const auto scan = scan_from_nominal(islands, 0.1, 2.0, 0.01);
  const auto r = search_from_nominal(islands, from(0.1, 2.0));
  EXPECT_EQ(scan.status, NominalStatus::kBracketed);
  EXPECT_EQ(scan.value, r.value);
  EXPECT_EQ(scan.first_failure, r.first_failure);
  ASSERT_EQ(scan.passing_beyond.size(), 1u);  // the island, as the scan's points show it
  EXPECT_GT(scan.passing_beyond[0].first, 1.05);
  EXPECT_LT(scan.passing_beyond[0].first, 1.07);
  EXPECT_NEAR(scan.passing_beyond[0].second, 1.9, 0.01);
  EXPECT_EQ(scan.evaluations, 191);  // 0.1, 0.11, ..., 2.0
  EXPECT_LT(r.evaluations, 40);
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
  // heaviest pendulum it swings up from 5π/6 without a gap: the search against every 0.01 kg.
  problem::PendulumSwingUp task;
  task.set_gamma(std::numeric_limits<double>::infinity());
  auto learner = learn::make_ngnet_learner(
      task, recipes::PendulumSwingUpRecipe::architecture(),
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard), 2);
  learn::LearnedController<problem::PendulumSwingUp> record;
  learn::learn_trials(learner, 150, &record);
  BoundarySearchOptions o;
  o.lower = 0.1;
  o.upper = 8.0;
  o.xtol = 0.01;
  const auto nlopt = max_parameter(learner, "m", task.test_angle, o);
  const auto grid = parameter_grid(learner, "m", task.test_angle, 8.0, 0.01);
  ASSERT_TRUE(nlopt.found && grid.found);
  EXPECT_EQ(nlopt.status, NominalStatus::kBracketed);
  EXPECT_EQ(nlopt.nominal, 1.0);
  EXPECT_NEAR(nlopt.value, grid.value, 0.05);
  EXPECT_LT(nlopt.evaluations, grid.evaluations / 10);
  // the search changed the environment of copies only: the controller still knows m = 1
  EXPECT_EQ(learner.task().plant.m, 1.0);
  EXPECT_EQ(learner.environment().m, 1.0);
  // the first failure fails
  EXPECT_FALSE(test_controller(learner, "m", grid.first_failure, task.test_angle).passed);
  // the smallest mass, down to 0.1 kg, by the search and the scan
  const auto light = min_parameter(learner, "m", task.test_angle, o);
  const auto light_grid = parameter_grid(learner, "m", task.test_angle, 0.1, 0.01);
  ASSERT_TRUE(light.found);
  EXPECT_EQ(light.status, light_grid.status);
  EXPECT_NEAR(light.value, light_grid.value, 0.05);
  EXPECT_LE(light.value, 1.0);
  EXPECT_THROW(max_parameter(learner, "mass", task.test_angle, o), std::invalid_argument);
  o.lower = 1.5;  // the range must hold the nominal 1 kg
  EXPECT_THROW(max_parameter(learner, "m", task.test_angle, o), std::invalid_argument);
}

TEST(MaxParameter, AControllerThatFailsOnTheNominalPlantHasNoMaximum) {
  // An untrained controller does not swing up even the nominal pendulum.
  problem::PendulumSwingUp task;
  const auto learner = learn::make_ngnet_learner(
      task, recipes::PendulumSwingUpRecipe::architecture(),
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust), 1);
  const BoundarySearchOptions o{0.1, 10.0, 0.01, 20, 60};
  for (const auto& r : {max_parameter(learner, "m", task.test_angle, o),
                        min_parameter(learner, "m", task.test_angle, o)}) {
    EXPECT_EQ(r.status, NominalStatus::kFailsAtNominal);
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.evaluations, 1);
    EXPECT_EQ(r.tried[0].first, 1.0);
  }
}

}  // namespace
}  // namespace rrl::search
