// The greedy trial through a learner's const queries (learn/greedy_trial.h) is the learner's own
// greedy trial (run_trial in Mode::kGreedy) bit for bit: every step's state and control, t_up,
// the end; on another plant and with another length it is that of a copy changed so; and the
// learner is not changed by it.

#include "rrl/learn/greedy_trial.h"

#include <gtest/gtest.h>

#include <vector>

#include "learn/pendulum_learners.h"
#include "rrl/io/controller.h"
#include "rrl/learn/controllers.h"
#include "rrl/plant/parameters.h"

namespace rrl::learn {
namespace {

using Task = problem::PendulumSwingUp;
using Learner = NGnetLearner<Task>;

// Every step's t, state and control, as an observer sees them.
struct Steps {
  std::vector<double> values;
  Learner::Observer observer() {
    return [this](double t, const auto& x, const auto& u, const auto& w) {
      values.push_back(t);
      values.insert(values.end(), x.data(), x.data() + x.size());
      values.insert(values.end(), u.data(), u.data() + u.size());
      values.insert(values.end(), w.data(), w.data() + w.size());
    };
  }
};

// A learner of `scheme` on the recipe's settings (the value gradient's input gain from its
// learned model) after a few learning trials: weights away from their start.
Learner Learned(Scheme scheme) {
  Learner learner =
      testing::PendulumLearner(Task{}, recipes::PendulumSwingUpRecipe::default_settings(scheme), 3);
  LearnedController<Task> record;
  learn_trials(learner, 5, &record);
  EXPECT_TRUE(record.complete);
  return learner;
}

void ExpectSameTrial(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.t_up, b.t_up);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.failed, b.failed);
  EXPECT_EQ(a.mean_abs_td, b.mean_abs_td);
}

class GreedyTrialTest : public ::testing::TestWithParam<Scheme> {};

TEST_P(GreedyTrialTest, IsTheLearnersOwnGreedyTrialBitForBit) {
  const Learner learned = Learned(GetParam());
  const std::string before = io::controller_to_json(learned, 3).dump();
  for (double theta0 : {learned.task().test_angle, 0.3, -2.0}) {
    const auto x0 = learned.task().start_at(theta0);
    Learner copy = learned;
    Steps own, queried;
    const TrialResult expected = copy.run_trial(x0, {Mode::kGreedy}, own.observer());
    const GreedyTrial got = run_greedy_trial(learned, x0, queried.observer());
    EXPECT_TRUE(got.divergence.empty());
    ExpectSameTrial(got.trial, expected);
    EXPECT_EQ(queried.values, own.values) << "theta0 " << theta0;
  }
  EXPECT_EQ(io::controller_to_json(learned, 3).dump(), before);  // nothing learned or changed
}

TEST_P(GreedyTrialTest, OnAnotherPlantAndLengthIsThatOfACopyChangedSo) {
  const Learner learned = Learned(GetParam());
  Task::Plant heavier = learned.environment();
  plant::set_parameter(heavier, "m", 1.7);
  Learner copy = learned;
  copy.environment() = heavier;
  copy.task().trial_duration = 7.5;
  const auto x0 = learned.task().start_at(learned.task().test_angle);
  Steps own, queried;
  const TrialResult expected = copy.run_trial(x0, {Mode::kGreedy}, own.observer());
  GreedyOptions options;
  options.duration = 7.5;
  const GreedyTrial got = run_greedy_trial(learned, heavier, x0, queried.observer(), options);
  ExpectSameTrial(got.trial, expected);
  EXPECT_EQ(got.trial.duration, 7.5);
  EXPECT_EQ(queried.values, own.values);
}

TEST_P(GreedyTrialTest, ADivergedTrialIsAFailureWithTheLearnersMessage) {
  const Learner learned = Learned(GetParam());
  Task::Plant wild = learned.environment();
  plant::set_parameter(wild, "m", 1e-9);  // the controls fling the pendulum out of ±state_bound
  plant::set_parameter(wild, "l", 1e-2);
  Learner copy = learned;
  copy.environment() = wild;
  const auto x0 = learned.task().start_at(learned.task().test_angle);
  std::string expected;
  try {
    copy.run_trial(x0, {Mode::kGreedy});
  } catch (const DivergenceError& e) {
    expected = e.what();
  }
  ASSERT_FALSE(expected.empty()) << "the learner's own greedy trial did not diverge";
  const GreedyTrial got = run_greedy_trial(learned, wild, x0);
  EXPECT_EQ(got.divergence, expected);
  EXPECT_TRUE(got.trial.failed);
  EXPECT_EQ(got.trial.t_up, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Schemes, GreedyTrialTest,
                         ::testing::Values(Scheme::kActorDisturberCritic, Scheme::kActorCritic,
                                           Scheme::kValueGradientRobust,
                                           Scheme::kValueGradientStandard),
                         [](const auto& info) {
                           std::string name = scheme_name(info.param);
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace rrl::learn
