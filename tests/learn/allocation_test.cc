// A learning step allocates nothing (issue 9): global operator new is counted in this binary,
// and every scheme's trials, after a first trial that may size what it needs, must add none.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "rrl/learn/ngnet_learner.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/linear_case.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace rrl {
namespace {

// Allocations made by `trials` learning trials and one greedy trial after a warm-up trial.
template <class Learner, class Task>
long AllocationsInTrials(Learner& learner, const Task& task, int trials) {
  learner.run_trial(task.initial_state(learner.rng()), {learn::Mode::kLearn, 0});
  const long before = allocations.load();
  for (int t = 1; t <= trials; ++t)
    learner.run_trial(task.initial_state(learner.rng()), {learn::Mode::kLearn, t});
  learner.run_trial(task.initial_state(learner.rng()), {learn::Mode::kGreedy, 0});
  return allocations.load() - before;
}

TEST(Allocation, CounterSeesAllocations) {
  // A direct call (a new-expression could be elided), and the library's own containers.
  long before = allocations.load();
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(allocations.load() - before, 1);
  before = allocations.load();
  problem::PendulumSwingUp task;
  auto learner = learn::make_ngnet_learner(
      task, recipes::PendulumSwingUpRecipe::architecture(),
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kActorCritic), 1);
  EXPECT_GT(allocations.load() - before, 10);  // weights, traces, feature buffers
}

TEST(Allocation, NoneInPendulumLearningSteps) {
  for (learn::Scheme scheme :
       {learn::Scheme::kActorDisturberCritic, learn::Scheme::kActorCritic,
        learn::Scheme::kValueGradientRobust, learn::Scheme::kValueGradientStandard}) {
    for (learn::InputGain gain : {learn::InputGain::kLearnedModel, learn::InputGain::kExact}) {
      problem::PendulumSwingUp task;
      task.set_gamma(learn::is_robust(scheme)
                         ? recipes::PendulumSwingUpRecipe::printed_gamma(scheme)
                         : std::numeric_limits<double>::infinity());
      learn::LearnerSettings s = recipes::PendulumSwingUpRecipe::default_settings(scheme);
      s.input_gain = gain;
      auto learner =
          learn::make_ngnet_learner(task, recipes::PendulumSwingUpRecipe::architecture(), s, 1);
      EXPECT_EQ(AllocationsInTrials(learner, task, 3), 0) << learn::scheme_name(scheme);
    }
  }
}

TEST(Allocation, NoneInCartPoleLearningSteps) {
  for (learn::Scheme scheme :
       {learn::Scheme::kValueGradientRobust, learn::Scheme::kValueGradientStandard}) {
    problem::CartPoleSwingUp task;
    auto learner =
        learn::make_ngnet_learner(task, recipes::CartPoleSwingUpRecipe::architecture(),
                                  recipes::CartPoleSwingUpRecipe::default_settings(scheme), 1);
    EXPECT_EQ(AllocationsInTrials(learner, task, 2), 0) << learn::scheme_name(scheme);
  }
}

TEST(Allocation, NoneInLinearLearningSteps) {
  problem::LinearBalance task;
  recipes::LinearCaseOptions options;
  auto adc = recipes::make_linear_adc(task, options, 1);
  EXPECT_EQ(AllocationsInTrials(adc, task, 5), 0);
  auto vg = recipes::make_linear_value_gradient(task, options, 1);
  EXPECT_EQ(AllocationsInTrials(vg, task, 5), 0);
}

}  // namespace
}  // namespace rrl
