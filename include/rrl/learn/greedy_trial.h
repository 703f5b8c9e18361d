#pragma once
/// \file
/// A greedy test trial of a learned controller, through its const queries (learner.h): at every
/// step the greedy control u*(x) of greedy_action(), no noise, no disturbance, no learning,
/// simulated by RK4 on the plant given (the controller's environment(), or one a study changed:
/// a grid's condition, a search's probe). The controller is neither copied nor changed, so one
/// controller serves every thread of a study at once; each trial has its own workspace. It is
/// learner.run_trial(x0, {Mode::kGreedy}) bit for bit (tests/learn/greedy_trial_test.cc).
/// A trial whose state blows up (DivergenceError) is a failed trial with t_up = 0 and the
/// message, not an error: a controller tested on a plant it cannot handle has found its limit.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rrl/divergence.h"
#include "rrl/learn/settings.h"
#include "rrl/learn/trial.h"
#include "rrl/plant/rk4.h"

namespace rrl::learn {

/// What a greedy trial did.
struct GreedyTrial {
  TrialResult trial;
  std::string divergence;  ///< empty unless the trial diverged
};

/// How a greedy trial runs beyond its start.
struct GreedyOptions {
  /// The trial's length [s]; NaN: the task's trial_duration.
  double duration = std::numeric_limits<double>::quiet_NaN();
  /// The trial ends once t_up passes this (TrialOptions::stop_after_t_up).
  double stop_after_t_up = std::numeric_limits<double>::infinity();
};

/// The greedy trial of `learner` from x0 on `environment`; observer(t, x, u, w) after every
/// step. Throws std::invalid_argument unless x0 is within ±state_bound, as begin_trial does.
template <class Learner>
GreedyTrial run_greedy_trial(const Learner& learner, const typename Learner::Plant& environment,
                             const typename Learner::State& x0,
                             const typename Learner::Observer& observer = {},
                             const GreedyOptions& options = {}) {
  using Disturbance = typename Learner::Disturbance;
  const auto& task = learner.task();
  const LearnerSettings& s = learner.settings();
  const double duration = std::isnan(options.duration) ? task.trial_duration : options.duration;
  TrialOptions trial;
  trial.mode = Mode::kGreedy;
  trial.stop_after_t_up = options.stop_after_t_up;
  TrialClock clock(trial, step_count(duration, s.dt, "trial_duration"), s.dt);
  if (!(x0.cwiseAbs().maxCoeff() <= s.state_bound))
    throw std::invalid_argument("initial state must be finite and within ±state_bound");
  auto workspace = learner.query_workspace();
  const Disturbance w = Disturbance::Zero();
  GreedyTrial g;
  try {
    typename Learner::State x = x0;
    clock.start();
    while (!clock.over()) {
      const auto u = learner.greedy_action(x, &workspace).first;
      const double q = learner.control_reward(x, u);
      const typename Learner::State next = plant::rk4_step(environment, x, u, w, s.dt);
      const int k = clock.step();
      if (!(next.cwiseAbs().maxCoeff() <= s.state_bound) || !std::isfinite(q))
        clock.diverged("the state left ±state_bound or the reward became non-finite", k, false);
      x = next;
      clock.record(task.up(x), task.failed(x));
      if (observer) observer((k + 1) * s.dt, next, u, w);
    }
    g.trial = clock.result();
    g.trial.mean_abs_td = 0.0;
  } catch (const DivergenceError& e) {
    g.trial = TrialResult{};
    g.trial.failed = true;
    g.divergence = e.what();
  }
  return g;
}

/// The same on the learner's own environment().
template <class Learner>
GreedyTrial run_greedy_trial(const Learner& learner, const typename Learner::State& x0,
                             const typename Learner::Observer& observer = {},
                             const GreedyOptions& options = {}) {
  return run_greedy_trial(learner, learner.environment(), x0, observer, options);
}

}  // namespace rrl::learn
