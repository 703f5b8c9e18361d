// The step-level interface (Learner::begin_trial, act, observe, end_trial) driven from outside,
// with the test's own RK4 loop over its own copy of the plant, as an outside simulator would:
// it must learn exactly what the built-in run_trial learns, to the last bit of every weight.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rrl/io/controller.h"
#include "rrl/learn/ngnet_learner.h"
#include "rrl/plant/rk4.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace rrl {
namespace {

// The learner's queries, through a const reference (they must compile so) at x and beside it:
// V, ∂V/∂x, the greedy action, now and then the closed-loop Jacobian.
template <class L>
void Query(const L& learner, const typename L::State& x, int step) {
  const typename L::State beside = x + L::State::Constant(0.1);
  EXPECT_TRUE(std::isfinite(learner.value(beside)));
  EXPECT_TRUE(learner.value_gradient(x).allFinite());
  EXPECT_TRUE(learner.greedy_action(beside).first.allFinite());
  if (step % 97 == 0) EXPECT_TRUE(learner.closed_loop_jacobian(beside).allFinite());
}

// One trial through the step-level interface; the simulation is the caller's. `query`: the
// queries run before every step (they must change nothing).
template <class L>
learn::TrialResult OutsideTrial(L& learner, const typename L::Plant& plant,
                                const typename L::State& x0, const learn::TrialOptions& options,
                                bool query = false) {
  learner.begin_trial(x0, options);
  typename L::State x = x0;
  for (int step = 0; !learner.trial_over(); ++step) {
    if (query) Query(learner, x, step);
    const auto a = learner.act();
    x = plant::rk4_step(plant, x, a.u, a.w, learner.settings().dt);
    learner.observe(x);
  }
  return learner.end_trial();
}

void ExpectSameResult(const learn::TrialResult& a, const learn::TrialResult& b, int trial) {
  EXPECT_EQ(a.t_up, b.t_up) << "trial " << trial;
  EXPECT_EQ(a.duration, b.duration) << "trial " << trial;
  EXPECT_EQ(a.failed, b.failed) << "trial " << trial;
  EXPECT_EQ(a.mean_abs_td, b.mean_abs_td) << "trial " << trial;
}

// `trials` learning trials each way from the same initial states and seed, then a greedy trial
// that stops once t_up > 1 s; the controller files must be the same bytes. Returns the number of
// trials that ended in failure (the terminal phase), for the caller to check it was exercised.
template <class Recipe>
int ExpectOutsideLoopLearnsTheSame(const typename Recipe::Problem& task, learn::Scheme scheme,
                                   int trials, bool query = false) {
  const learn::LearnerSettings s = Recipe::default_settings(scheme);
  auto inside = learn::make_ngnet_learner(task, Recipe::architecture(), s, 5);
  auto outside = learn::make_ngnet_learner(task, Recipe::architecture(), s, 5);
  const auto plant = task.plant;  // the outside simulator's own plant
  int failures = 0;
  for (int t = 0; t < trials; ++t) {
    const auto x0 = inside.task().initial_state(inside.rng());
    EXPECT_EQ(x0, outside.task().initial_state(outside.rng()));
    const learn::TrialResult a = inside.run_trial(x0, {learn::Mode::kLearn, t});
    const learn::TrialResult b = OutsideTrial(outside, plant, x0, {learn::Mode::kLearn, t}, query);
    ExpectSameResult(a, b, t);
    failures += a.failed;
  }
  learn::TrialOptions greedy;
  greedy.mode = learn::Mode::kGreedy;
  greedy.stop_after_t_up = 1.0;
  const auto start = task.start_at(task.test_angle);
  ExpectSameResult(inside.run_trial(start, greedy),
                   OutsideTrial(outside, plant, start, greedy, query), trials);
  EXPECT_EQ(io::controller_to_json(inside, 5).dump(), io::controller_to_json(outside, 5).dump())
      << learn::scheme_name(scheme);
  return failures;
}

constexpr learn::Scheme kPendulumSchemes[] = {
    learn::Scheme::kActorDisturberCritic, learn::Scheme::kActorCritic,
    learn::Scheme::kValueGradientRobust, learn::Scheme::kValueGradientStandard};

// The pendulum task with the scheme's printed γ and over-rotation at 1.5π instead of 5π, which
// ends some early trials, so that the terminal phase runs.
problem::PendulumSwingUp PendulumTaskFor(learn::Scheme scheme) {
  problem::PendulumSwingUp task;
  task.set_gamma(recipes::PendulumSwingUpRecipe::printed_gamma(scheme));
  task.over_rotation = 1.5 * reward::kPi;
  return task;
}

TEST(StepInterface, OutsideLoopLearnsTheSameAsRunTrialForEveryPendulumScheme) {
  for (learn::Scheme scheme : kPendulumSchemes) {
    const int failures = ExpectOutsideLoopLearnsTheSame<recipes::PendulumSwingUpRecipe>(
        PendulumTaskFor(scheme), scheme, 12);
    EXPECT_GT(failures, 0) << learn::scheme_name(scheme) << ": no trial reached the terminal phase";
  }
}

// The learner's queries are const and keep to their own scratch (Learner::QueryWorkspace):
// asked before every step of learning and greedy trials, they change no bit of what is learned.
TEST(StepInterface, QueriesDuringATrialChangeNothingForEveryPendulumScheme) {
  for (learn::Scheme scheme : kPendulumSchemes)
    ExpectOutsideLoopLearnsTheSame<recipes::PendulumSwingUpRecipe>(PendulumTaskFor(scheme), scheme,
                                                                   6, true);
}

TEST(StepInterface, QueriesDuringATrialChangeNothingOnTheCartPole) {
  problem::CartPoleSwingUp task;
  task.trial_duration = 2.0;
  ExpectOutsideLoopLearnsTheSame<recipes::CartPoleSwingUpRecipe>(
      task, learn::Scheme::kValueGradientRobust, 2, true);
}

TEST(StepInterface, OutsideLoopLearnsTheSameAsRunTrialOnTheCartPole) {
  problem::CartPoleSwingUp task;
  task.trial_duration = 4.0;  // short trials: the cart-pole's networks are large
  ExpectOutsideLoopLearnsTheSame<recipes::CartPoleSwingUpRecipe>(
      task, learn::Scheme::kValueGradientRobust, 3);
}

TEST(StepInterface, ObserveRefusesAStateBeyondTheBound) {
  problem::PendulumSwingUp task;
  learn::LearnerSettings s =
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust);
  auto learner =
      learn::make_ngnet_learner(task, recipes::PendulumSwingUpRecipe::architecture(), s, 1);
  learner.begin_trial(Eigen::Vector2d(1.0, 0.0), {learn::Mode::kGreedy});
  learner.act();
  EXPECT_THROW(learner.observe(Eigen::Vector2d(2e6, 0.0)), rrl::DivergenceError);
}

}  // namespace
}  // namespace rrl
