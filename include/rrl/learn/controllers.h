#pragma once
/// \file
/// Running NGnet learners: the learning trials of one controller and many independent
/// controllers over threads (results independent of the thread count); greedy test trials are
/// learn/greedy_trial.h's.

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrl/learn/greedy_trial.h"
#include "rrl/learn/ngnet_learner.h"
#include "rrl/learn/success.h"
#include "rrl/parallel.h"

namespace rrl::learn {

/// One learned controller and its learning curve.
template <class Task>
struct LearnedController {
  std::uint64_t seed = 0;
  std::vector<double> t_up;  ///< t_up of every learning trial [s]
  std::vector<bool> failed;  ///< whether each trial ended by failure
  bool complete = false;     ///< all trials ran (false when stopped early or diverged)
  /// The DivergenceError message when learning diverged (empty otherwise). The learning curve
  /// then holds the trials before the one that diverged, and the weights are unusable.
  std::string divergence;
  std::optional<NGnetLearner<Task>> learner;
};

/// Runs `trials` learning trials from the task's initial-state distribution.
/// `on_trial(trial)` is called after each one (from the learning thread).
/// Stops early, leaving out->complete false, when `*stop` becomes true. A trial that diverges
/// (DivergenceError) ends the run too: its message goes to out->divergence, and the other
/// controllers of learn_controllers go on (a learner that diverges is a result, not an error).
template <class Task>
void learn_trials(NGnetLearner<Task>& learner, int trials, LearnedController<Task>* out,
                  const std::function<void(int)>& on_trial = {},
                  const std::atomic<bool>* stop = nullptr) {
  out->complete = false;
  out->divergence.clear();
  for (int t = 0; t < trials; ++t) {
    if (stop && stop->load()) return;
    const auto x0 = learner.task().initial_state(learner.rng());
    TrialResult r;
    try {
      r = learner.run_trial(x0, {Mode::kLearn, t});
    } catch (const DivergenceError& e) {
      out->divergence = e.what();
      return;
    }
    out->t_up.push_back(r.t_up);
    out->failed.push_back(r.failed);
    if (on_trial) on_trial(t);
  }
  out->complete = true;
}

/// How learn_controllers runs.
struct LearnOptions {
  int trials = 1;          ///< learning trials per controller
  int controllers = 1;     ///< independent controllers, seeds seed, seed + 1, ...
  std::uint64_t seed = 1;  ///< the first controller's seed
  int threads = 1;         ///< threads to learn them over
  /// Called as on_trial(controller, trial) after each trial, possibly from several threads at
  /// once.
  std::function<void(int, int)> on_trial;
  /// When it becomes true the controllers still learning stop (complete = false) and no new one
  /// starts.
  const std::atomic<bool>* stop = nullptr;
};

/// Learns one controller from `seed`: `trials` learning trials (learn_trials), on_trial(trial)
/// after each. Nothing is allocated when `*stop` is already true.
template <class Task>
LearnedController<Task> learn_controller(const Task& task, const NGnetArchitecture& architecture,
                                         const LearnerSettings& settings, std::uint64_t seed,
                                         int trials, const std::function<void(int)>& on_trial = {},
                                         const std::atomic<bool>* stop = nullptr) {
  LearnedController<Task> c;
  c.seed = seed;
  if (stop && stop->load()) return c;  // stopped before it started: nothing allocated
  c.learner.emplace(make_ngnet_learner(task, architecture, settings, c.seed));
  c.t_up.reserve(trials);
  learn_trials(*c.learner, trials, &c, on_trial, stop);
  return c;
}

/// Learns options.controllers independent controllers over options.threads threads. Each
/// controller depends on its seed only, so the results are identical for any thread count.
template <class Task>
std::vector<LearnedController<Task>> learn_controllers(const Task& task,
                                                       const NGnetArchitecture& architecture,
                                                       const LearnerSettings& settings,
                                                       const LearnOptions& o) {
  if (o.trials < 1) throw std::invalid_argument("trials must be >= 1");
  if (o.controllers < 1) throw std::invalid_argument("controllers must be >= 1");
  std::vector<LearnedController<Task>> out(o.controllers);
  parallel_for(o.controllers, o.threads, [&](int k) {
    out[k] = learn_controller(
        task, architecture, settings, o.seed + static_cast<std::uint64_t>(k), o.trials,
        [&](int t) {
          if (o.on_trial) o.on_trial(k, t);
        },
        o.stop);
  });
  return out;
}

}  // namespace rrl::learn
