#pragma once
/// \file
/// The report of a run that learned K controllers (learn_controllers): which finished, which
/// diverged (a result, not an error: reported and left out) and whether a stop cut the rest
/// short; each finished controller's greedy test from the task's test start (learning t_up of a
/// robust scheme is played against the disturber, so it understates what the controller does
/// alone); their learning curves as CSV, the summary's part about them, and the lines that end
/// the run on stderr and stdout.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/learn/controllers.h"

namespace rrl::study {

/// The mean of the last `count` values of `v` (all of them when fewer; 0 when none).
double mean_of_last(const std::vector<double>& v, int count);

class RunReport {
 public:
  /// What one controller's learning left, copied (the controllers may be moved on).
  struct Learned {
    std::uint64_t seed = 0;
    std::vector<double> t_up;  ///< every trial learned
    int failures = 0;          ///< trials that ended by the task's failure
    std::string divergence;    ///< the DivergenceError message, or empty
    bool complete = false;     ///< all trials ran
    /// The greedy trial from rest at the task's test_angle on the nominal plant, with no
    /// disturber (complete controllers only).
    learn::TrialResult greedy;
    bool greedy_success = false;  ///< learn::test_succeeded of it
  };

  template <class Task>
  explicit RunReport(const std::vector<learn::LearnedController<Task>>& controllers) {
    for (const auto& c : controllers) {
      Learned l{c.seed, c.t_up, 0, c.divergence, c.complete, {}, false};
      for (bool f : c.failed) l.failures += f;
      if (c.complete && c.learner) {
        test_angle_ = c.learner->task().test_angle;
        l.greedy = greedy_test(*c.learner);
        l.greedy_success = learn::test_succeeded(c.learner->task(), l.greedy);
      }
      learned_.push_back(std::move(l));
    }
    classify();
  }

  /// The indices of the controllers that learned every trial, in order.
  const std::vector<int>& finished() const { return finished_; }
  /// The indices of those whose learning diverged.
  const std::vector<int>& diverged() const { return diverged_; }
  /// Whether a stop left some controller unfinished (not diverged).
  bool interrupted() const { return interrupted_; }
  /// The mean over the finished controllers of their last 100 trials' t_up (0 when none).
  double mean_t_up_last_100() const;
  /// How many finished controllers succeed in their greedy test.
  int greedy_successes() const;

  /// "trial,c<k>...,mean" and one row per trial, over the finished controllers.
  std::string learning_curves_csv(int trials) const;
  /// summary.json's keys about the controllers: per_controller (the finished ones),
  /// mean_t_up_last_100, diverged and interrupted.
  nlohmann::json summary() const;

  /// One stderr line per diverged controller: "PROGRAM: controller k (seed S) diverged ...".
  void print_diverged(const std::string& program) const;
  /// Ends the run: the diverged lines; then, interrupted, a stderr line saying what was kept
  /// in `folder` (kInterrupted), else the result line "PROGRAM LABEL: mean t_up ..." on
  /// stdout (0).
  int finish(const std::string& program, const std::string& label, int trials,
             const std::string& folder) const;

 private:
  template <class Task>
  static learn::TrialResult greedy_test(const learn::NGnetLearner<Task>& controller) {
    return learn::run_greedy_trial(controller,
                                   controller.task().start_at(controller.task().test_angle))
        .trial;
  }
  void classify();
  double test_angle_ = 0.0;  ///< the task's test start: the greedy tests' θ(0)
  std::vector<Learned> learned_;
  std::vector<int> finished_, diverged_;
  bool interrupted_ = false;
};

}  // namespace rrl::study
