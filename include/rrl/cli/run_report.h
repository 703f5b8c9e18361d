#pragma once
/// \file
/// The report of a run that learned K controllers (learn_controllers): which finished, which
/// diverged (a result, not an error: reported and left out) and whether a stop cut the rest
/// short; their learning curves as CSV, the summary's part about them, and the lines that end
/// the run on stderr and stdout.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/learn/controllers.h"

namespace rrl::cli {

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
  };

  template <class Task>
  explicit RunReport(const std::vector<learn::LearnedController<Task>>& controllers) {
    for (const auto& c : controllers) {
      Learned l{c.seed, c.t_up, 0, c.divergence, c.complete};
      for (bool f : c.failed) l.failures += f;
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
  void classify();
  std::vector<Learned> learned_;
  std::vector<int> finished_, diverged_;
  bool interrupted_ = false;
};

}  // namespace rrl::cli
