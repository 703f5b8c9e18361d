#pragma once
/// \file
/// Greedy test trials from the task's random initial states (Fig. 8's protocol: θ(0) ~ U(-π, π)
/// with the rest zero, for the cart-pole), counted: what evaluate --tests, the evaluation grid
/// and Python's evaluate(tests=N) report.

#include <atomic>
#include <cstdint>
#include <vector>

#include "rrl/learn/greedy_trial.h"
#include "rrl/learn/success.h"
#include "rrl/random.h"

namespace rrl::learn {

struct GreedyTests {
  int completed = 0;                 ///< tests run (fewer than asked when a stop came)
  int successes = 0;                 ///< test_succeeded (learn/success.h)
  int failures = 0;                  ///< ended by the task's failure condition
  int diverged = 0;                  ///< whose state blew up (failed, not an error)
  std::vector<double> theta0, t_up;  ///< each test's start angle and t_up
};

/// Runs `tests` greedy trials of `learner` on `environment` from the task's initial states drawn
/// with `seed` (the same starts for every controller given the same seed); each runs its full
/// duration (options.duration, else the task's), since a failure after t_up passes the success
/// time still makes it fail (learn/success.h). Stops early when *stop becomes true.
template <class Learner>
GreedyTests run_greedy_tests(const Learner& learner, const typename Learner::Plant& environment,
                             int tests, std::uint64_t seed, const std::atomic<bool>* stop = nullptr,
                             const GreedyOptions& options = {}) {
  using Task = std::decay_t<decltype(learner.task())>;
  const Task& task = learner.task();
  rrl::RandomEngine rng(seed);
  GreedyTests g;
  for (; g.completed < tests && !(stop && stop->load()); ++g.completed) {
    const auto x0 = task.initial_state(rng);
    const GreedyTrial r = run_greedy_trial(learner, environment, x0, {}, options);
    g.successes += learn::test_succeeded(task, r.trial);
    g.failures += r.trial.failed;
    g.diverged += !r.divergence.empty();
    g.theta0.push_back(x0[Task::kAngle]);
    g.t_up.push_back(r.trial.t_up);
  }
  return g;
}

/// The same on the learner's own environment().
template <class Learner>
GreedyTests run_greedy_tests(const Learner& learner, int tests, std::uint64_t seed,
                             const std::atomic<bool>* stop = nullptr) {
  return run_greedy_tests(learner, learner.environment(), tests, seed, stop);
}

}  // namespace rrl::learn
