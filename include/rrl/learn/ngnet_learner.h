#pragma once
/// \file
/// Learners on normalized Gaussian networks for any problem (the nonlinear experiments of
/// sections 4.2 and 4.3, and a user's own plant), built from an NGnetArchitecture, and a runner
/// that learns many independent controllers over threads with results that do not depend on the
/// thread count.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "rrl/approx/ngnet.h"
#include "rrl/learn/learner.h"

namespace rrl {

template <class Task>
using NGnetLearner = Learner<Task, NGnet, NGnet, NGnet>;

/// Truncation window of the state networks: 4 grid cells on each side (per-axis neglected mass
/// below exp(-4.5²) = 1.6e-9 of the nearest basis; tests/ngnet_test.cc).
inline constexpr int kDefaultWindowRadius = 4;

/// The networks of an NGnet learner: critic, actor and disturber share the state grid; the
/// dynamics model (D.7) has its own grid over (x, u) and is dense.
struct NGnetArchitecture {
  std::vector<Axis> value_grid;  ///< over the state
  std::vector<Axis> model_grid;  ///< over (x, u)
  int window_radius = kDefaultWindowRadius;
};

/// A fresh learner: the critic's weights settings.initial_value (4.2.1: v = 0), the others zero
/// (v^u = 0, v^w = 0, v^M = 0).
template <class Task>
NGnetLearner<Task> make_ngnet_learner(const Task& task, const NGnetArchitecture& architecture,
                                      const LearnerSettings& settings, std::uint64_t seed) {
  using Plant = typename Task::Plant;
  task.validate();
  if (architecture.value_grid.empty())
    throw std::invalid_argument("the NGnet architecture has no value grid");
  if (is_value_gradient(settings.scheme) && settings.input_gain == InputGain::kLearnedModel &&
      architecture.model_grid.empty())
    throw std::invalid_argument("the NGnet architecture has no model grid");
  const int radius = architecture.window_radius;
  NGnet critic(architecture.value_grid, 1, radius);
  critic.weights().setConstant(settings.initial_value);
  std::optional<NGnet> actor, disturber, model;
  if (!is_value_gradient(settings.scheme)) {
    actor = NGnet(architecture.value_grid, Plant::kControls, radius);
    if (settings.scheme == Scheme::kActorDisturberCritic)
      disturber = NGnet(architecture.value_grid, Plant::kDisturbances, radius);
  } else if (settings.input_gain == InputGain::kLearnedModel) {
    model = NGnet(architecture.model_grid, Plant::kStates, NGnet::kDense);
  }
  return NGnetLearner<Task>(task, settings, std::move(critic), std::move(actor),
                            std::move(disturber), std::move(model), seed);
}

/// The heap memory of a feature buffer [bytes].
inline double features_bytes(const Features& f) {
  return sizeof(int) * (f.index.capacity() + f.first.capacity() + f.length.capacity() +
                        f.offset.capacity()) +
         sizeof(double) * (f.b.capacity() + f.db.capacity() + f.head_b.capacity() +
                           f.beta.capacity() + f.dbeta.capacity());
}

/// About the heap memory a learner holds [bytes]: every network's weights and feature buffers
/// and the critic's eligibility trace (two values per weight). What a run of many learners
/// budgets for before it starts (io/memory.h); tests/learner_test.cc compares it with the
/// allocator's count.
template <class Task>
double learner_memory_bytes(const NGnetLearner<Task>& learner) {
  auto net = [](const NGnet& g, int buffers) {
    double bytes = sizeof(double) * static_cast<double>(g.weights().size());
    if (buffers > 0) bytes += buffers * features_bytes(g.make_features());
    return bytes;
  };
  const NGnet& critic = learner.critic();
  double bytes = net(critic, 2) + 2.0 * sizeof(double) * critic.size();  // φ(x), φ(x'); trace
  if (learner.actor()) bytes += net(*learner.actor(), 1);
  if (learner.disturber()) bytes += net(*learner.disturber(), 1);
  if (learner.model()) bytes += net(*learner.model(), 1);
  return bytes;
}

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

/// What a greedy trial did. A greedy trial whose state blows up (DivergenceError) is a failed
/// trial with t_up = 0 and the message, not an error: a controller tested on a plant it cannot
/// handle (evaluate, the searches' probes) has found its limit.
struct GreedyTrial {
  TrialResult trial;
  std::string divergence;  ///< empty unless the trial diverged
};
template <class Learner>
GreedyTrial run_greedy_trial(Learner& learner, const typename Learner::State& x0,
                             const typename Learner::Observer& observer = {},
                             double stop_after_t_up = std::numeric_limits<double>::infinity()) {
  GreedyTrial g;
  try {
    TrialOptions options;
    options.mode = Mode::kGreedy;
    options.stop_after_t_up = stop_after_t_up;
    g.trial = learner.run_trial(x0, options, observer);
  } catch (const DivergenceError& e) {
    g.trial = TrialResult{};
    g.trial.failed = true;
    g.divergence = e.what();
  }
  return g;
}

/// Runs `count` jobs over `threads` threads (fewer if the system cannot start that many); job i
/// gets index i. Exceptions are rethrown (the first one by index) after all threads finish.
inline void parallel_for(int count, int threads, const std::function<void(int)>& job) {
  threads = std::max(1, std::min(threads, count));
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(count);
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // the system has no more threads to give: the jobs run on those there are
    }
  }
  worker();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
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
    auto& c = out[k];
    c.seed = o.seed + static_cast<std::uint64_t>(k);
    if (o.stop && o.stop->load()) return;  // stopped before it started: nothing allocated
    c.learner.emplace(make_ngnet_learner(task, architecture, settings, c.seed));
    c.t_up.reserve(o.trials);
    learn_trials(
        *c.learner, o.trials, &c,
        [&](int t) {
          if (o.on_trial) o.on_trial(k, t);
        },
        o.stop);
  });
  return out;
}

}  // namespace rrl
