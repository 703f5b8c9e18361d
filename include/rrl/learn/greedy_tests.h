#pragma once
/// \file
/// Greedy test trials from the task's random initial states (Fig. 8's protocol: θ(0) ~ U(-π, π)
/// with the rest zero, for the cart-pole), counted: what evaluate --tests, the evaluation grid
/// and Python's evaluate(tests=N) report.

#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

#include "rrl/learn/controllers.h"
#include "rrl/random.h"

namespace rrl::learn {

struct GreedyTests {
  int completed = 0;   ///< tests run (fewer than asked when a stop came)
  int successes = 0;   ///< t_up > the task's success time
  int failures = 0;    ///< ended by the task's failure condition
  int diverged = 0;    ///< whose state blew up (failed, not an error)
  std::vector<double> theta0, t_up;  ///< each test's start angle and t_up
};

/// Runs `tests` greedy trials of `learner` from the task's initial states drawn with `seed`
/// (the same starts for every controller given the same seed); with stop_at_success each ends
/// once t_up exceeds the success time (the same successes, about half the time). Stops early
/// when *stop becomes true.
template <class Learner>
GreedyTests run_greedy_tests(Learner& learner, int tests, std::uint64_t seed,
                             bool stop_at_success, const std::atomic<bool>* stop = nullptr) {
  using Task = std::decay_t<decltype(learner.task())>;
  const Task& task = learner.task();
  rrl::RandomEngine rng(seed);
  const double stop_after =
      stop_at_success ? task.success_time : std::numeric_limits<double>::infinity();
  GreedyTests g;
  for (; g.completed < tests && !(stop && stop->load()); ++g.completed) {
    const auto x0 = task.initial_state(rng);
    const GreedyTrial r = run_greedy_trial(learner, x0, {}, stop_after);
    g.successes += r.trial.t_up > task.success_time;
    g.failures += r.trial.failed;
    g.diverged += !r.divergence.empty();
    g.theta0.push_back(x0[Task::kAngle]);
    g.t_up.push_back(r.trial.t_up);
  }
  return g;
}

}  // namespace rrl::learn
