#pragma once
/// \file
/// The trial protocol of a learner: how a trial runs (Mode, TrialOptions), what it did
/// (TrialResult), how it ends (the problem's trial length and failure test, an early end once t_up
/// passes a threshold) and how divergence is reported (DivergenceError).

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rrl/divergence.h"

namespace rrl::learn {

using rrl::DivergenceError;  // rrl/divergence.h; the name learn::DivergenceError stays

/// How a trial runs.
enum class Mode {
  kLearn,   ///< exploration noise, disturber active (robust schemes), every update on
  kGreedy,  ///< greedy policy, no noise, no disturber, no learning (evaluation)
};

struct TrialOptions {
  Mode mode = Mode::kLearn;
  int trial = 0;  ///< numbers the trial in errors
  /// The trial also ends (not failed) once t_up exceeds this (a step-API option; greedy tests
  /// run to the end, since a later failure undoes a success: learn/success.h).
  double stop_after_t_up = std::numeric_limits<double>::infinity();
};

/// What one trial did.
struct TrialResult {
  double t_up = 0.0;         ///< time with task.up(x) [s]
  double duration = 0.0;     ///< simulated time before the end or the failure [s]
  bool failed = false;       ///< ended by task.failed
  double mean_abs_td = 0.0;  ///< mean |δ| over the learning steps (0 when not learning)
};

/// The most steps one trial may take (the learner counts them in an int): 10 million, 1e5 s at
/// the paper's dt = 0.01 s. The one limit: the learner's settings check (settings.h) and
/// step_count below both apply it.
inline constexpr long kMaxTrialSteps = 10'000'000;

/// round(duration / dt) steps; throws std::invalid_argument when the duration is negative, not
/// finite, or more than kMaxTrialSteps steps.
inline int step_count(double duration, double dt, const char* name) {
  const double steps = std::round(duration / dt);
  if (!(std::isfinite(duration) && duration >= 0.0 && steps <= kMaxTrialSteps))
    throw std::invalid_argument(std::string("task ") + name + " must be finite, >= 0 and at most " +
                                std::to_string(kMaxTrialSteps) + " steps of dt");
  return static_cast<int>(steps);
}

/// The bookkeeping of one trial: steps, t_up, the end.
class TrialClock {
 public:
  TrialClock() = default;
  TrialClock(const TrialOptions& options, int steps, double dt)
      : options_(options), steps_(steps), dt_(dt) {}

  const TrialOptions& options() const { return options_; }
  bool learning() const { return options_.mode == Mode::kLearn; }
  /// The index k of the step under way (transition x_k → x_{k+1}).
  int step() const { return k_; }
  bool over() const { return over_; }
  const TrialResult& result() const { return result_; }
  TrialResult& result() { return result_; }

  /// Records the step to a state that `up` or not and `failed` or not; ends the trial at its
  /// length, once t_up passes the threshold, or at a failure (the failure is checked last).
  /// Returns whether the step ended in failure.
  bool record(bool up, bool failed) {
    ++k_;
    result_.duration = k_ * dt_;
    if (up) ++up_steps_;
    result_.t_up = up_steps_ * dt_;
    if (result_.t_up > options_.stop_after_t_up) {
      over_ = true;
      return false;
    }
    if (failed) result_.failed = over_ = true;
    if (k_ >= steps_) over_ = true;
    return failed;
  }
  /// A trial of no steps is over before it starts.
  void start() { over_ = steps_ <= 0; }

  /// Throws DivergenceError("learning diverged: <what> in trial T at step K (t = ... s)") or,
  /// for a greedy trial, "the greedy trial diverged: <what> at step K (...)".
  [[noreturn]] void diverged(const char* what, int step, bool learning) const {
    std::ostringstream msg;
    if (learning)
      msg << "learning diverged: " << what << " in trial " << options_.trial << " at step " << step;
    else
      msg << "the greedy trial diverged: " << what << " at step " << step;
    msg << " (t = " << step * dt_ << " s)";
    throw DivergenceError(msg.str());
  }
  int steps() const { return steps_; }

 private:
  TrialOptions options_;
  int steps_ = 0;
  double dt_ = 0.0;
  int k_ = 0, up_steps_ = 0;
  bool over_ = true;
  TrialResult result_;
};

}  // namespace rrl::learn
