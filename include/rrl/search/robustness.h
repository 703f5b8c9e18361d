#pragma once
/// \file
/// The robustness searches around the learners (sections 4.2.1 and 4.2.3), for any task:
///   - max_parameter / min_parameter: the largest (smallest) value of a plant parameter up to
///     which a learned controller succeeds without a gap, from the plant it was made for
///     (Table 1: the heaviest pendulum swung up from 5π/6), by search_from_nominal
///     (from_nominal.h); a controller that fails on that plant is reported as such;
///   - min_gamma: the smallest γ with which a scheme still acquires the task (4.2.1: the paper
///     lowered γ from 1.0 in steps of 0.05 by hand, min_gamma_sweep), by largest_passing
///     (boundary.h);
/// plus the grid scans they are checked against. A task used here provides `start_at(angle)`,
/// `success_time` and `test_angle`.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrl/constants.h"
#include "rrl/learn/controllers.h"
#include "rrl/plant/parameters.h"
#include "rrl/run/batch.h"
#include "rrl/search/boundary.h"
#include "rrl/search/from_nominal.h"

namespace rrl::search {

/// A greedy test trial of `controller` from rest at theta0 on its environment with parameter
/// `name` = value (the controller is not told: an exact input gain stays the nominal plant's):
/// passes when learn::test_succeeded (t_up > the success time, no failure); closeness is t_up /
/// trial length. A trial that diverges fails (run_greedy_trial).
template <class Task>
TestOutcome test_controller(const learn::NGnetLearner<Task>& controller, const std::string& name,
                            double value, double theta0) {
  typename Task::Plant environment = controller.environment();
  plant::set_parameter(environment, name, value);
  const Task& task = controller.task();
  const learn::TrialResult r =
      learn::run_greedy_trial(controller, environment, task.start_at(theta0)).trial;
  return {learn::test_succeeded(task, r), r.t_up / task.trial_duration};
}

/// Which way a parameter search goes from the nominal value.
enum class Direction { kLargest, kSmallest };

/// The search of max_parameter / min_parameter. The nominal value is the controller's
/// environment's (what it runs on unchanged: with --set applied, in the programs); `options`
/// must hold it in [lower, upper]. The largest value is searched from it up to `upper`, the
/// smallest down to `lower`; the other end is not used. Throws std::invalid_argument for an
/// unknown parameter or a range without the nominal value.
template <class Task>
NominalSearchResult parameter_search(const learn::NGnetLearner<Task>& controller,
                                     const std::string& name, double theta0, Direction direction,
                                     const BoundarySearchOptions& options) {
  const double nominal = plant::get_parameter(controller.environment(), name);  // name checked
  if (!(options.lower <= nominal && nominal <= options.upper)) {
    char text[200];
    std::snprintf(text, sizeof text, "search: the range [%g, %g] must hold the nominal %s = %g",
                  options.lower, options.upper, name.c_str(), nominal);
    throw std::invalid_argument(text);
  }
  NominalSearchOptions n;
  n.nominal = nominal;
  n.bound = direction == Direction::kLargest ? options.upper : options.lower;
  n.xtol = options.xtol;
  n.global_evaluations = options.global_evaluations;
  n.max_evaluations = options.max_evaluations;
  n.stop = options.stop;
  return search_from_nominal([&](double v) { return test_controller(controller, name, v, theta0); },
                             n);
}

/// The largest value of parameter `name` up to which the controller succeeds from theta0
/// without a gap, from its nominal value up to options.upper (from_nominal.h says exactly
/// what is returned; status kFailsAtNominal when the nominal plant already fails).
template <class Task>
NominalSearchResult max_parameter(const learn::NGnetLearner<Task>& controller,
                                  const std::string& name, double theta0,
                                  const BoundarySearchOptions& options) {
  return parameter_search(controller, name, theta0, Direction::kLargest, options);
}

/// The smallest value likewise, from the nominal value down to options.lower.
template <class Task>
NominalSearchResult min_parameter(const learn::NGnetLearner<Task>& controller,
                                  const std::string& name, double theta0,
                                  const BoundarySearchOptions& options) {
  return parameter_search(controller, name, theta0, Direction::kSmallest, options);
}

/// The range of a search of parameter `name` from its nominal value on `environment` to
/// `bound` (NaN: 10 times the nominal for the largest value, a tenth for the smallest) into
/// options->lower and ->upper, checked as the programs and Python check it: the bound must lie
/// on the search's side of the nominal (std::invalid_argument("<what> must be > the nominal
/// NAME = V")) and be an admissible value of the parameter (set_parameter's error).
template <class Plant>
void set_range_from_nominal(Plant environment, const std::string& name, Direction direction,
                            double bound, const std::string& what, BoundarySearchOptions* options) {
  const bool largest = direction == Direction::kLargest;
  const double nominal = plant::get_parameter(environment, name);
  if (std::isnan(bound)) bound = largest ? 10 * nominal : nominal / 10;
  if (largest ? !(bound > nominal) : !(bound < nominal)) {
    char text[64];
    std::snprintf(text, sizeof text, " = %g", nominal);
    throw std::invalid_argument(what + (largest ? " must be > " : " must be < ") + "the nominal " +
                                name + text);
  }
  plant::set_parameter(environment, name, bound);  // the bound must be admissible
  options->lower = std::min(nominal, bound);
  options->upper = std::max(nominal, bound);
}

/// The most points a grid scan may have (each is a greedy trial).
inline constexpr int kMaxGridPoints = 100'000;

/// The number of grid points lower, lower + step, ... <= upper; throws std::invalid_argument
/// unless lower <= upper, step > 0 and the number is at most kMaxGridPoints (checked in double,
/// before any conversion to int).
inline int grid_points(double lower, double upper, double step) {
  if (!(std::isfinite(lower) && std::isfinite(upper) && lower <= upper))
    throw std::invalid_argument("grid needs finite lower <= upper");
  if (!(std::isfinite(step) && step > 0)) throw std::invalid_argument("grid step must be > 0");
  const double intervals = std::floor((upper - lower) / step + 1e-9);
  if (!(intervals < kMaxGridPoints)) {
    char text[160];
    std::snprintf(text, sizeof text, "a grid from %g to %g in steps of %g has more than %d points",
                  lower, upper, step, kMaxGridPoints);
    throw std::invalid_argument(text);
  }
  return static_cast<int>(intervals) + 1;
}

/// The same judged on every `step` from the nominal value to `bound` (the bound included;
/// above the nominal: the largest value, below it: the smallest), for checking the search;
/// stopped early (interrupted = true) when *stop becomes true.
template <class Task>
NominalSearchResult parameter_grid(const learn::NGnetLearner<Task>& controller,
                                   const std::string& name, double theta0, double bound,
                                   double step, const std::atomic<bool>* stop = nullptr) {
  const double nominal = plant::get_parameter(controller.environment(), name);
  grid_points(std::min(nominal, bound), std::max(nominal, bound), step);  // not too many
  return scan_from_nominal([&](double v) { return test_controller(controller, name, v, theta0); },
                           nominal, bound, step, stop);
}

/// What "the scheme acquires the task with γ" means (docs/DEVIATIONS.md#acquisition): of
/// `controllers` learners (seeds seed, seed + 1, ...) trained for `trials` trials, at least
/// `required` swing up greedily from theta0 on the nominal plant (learn::test_succeeded).
struct AcquisitionTest {
  learn::Scheme scheme = learn::Scheme::kValueGradientRobust;
  learn::NGnetArchitecture architecture;  ///< the learners' networks (a recipe's architecture())
  learn::LearnerSettings settings;
  int trials = 1000;
  int controllers = 10;
  int required = 8;
  std::uint64_t seed = 1;
  int threads = 1;
  double theta0 = 5 * kPi / 6;
  /// Progress hooks (may be empty): on_test(γ) before each test's learners start, on_trial()
  /// after every learning trial, from the learning threads.
  std::function<void(double)> on_test;
  std::function<void()> on_trial;
  /// When it becomes true the learners stop, and a test not yet decided throws Stopped (the
  /// searches then return what they tried); may be null. After each test every process of the
  /// study holds the agreed value (run/batch.h).
  std::atomic<bool>* stop = nullptr;
  /// Where each learner's verdict is kept as it finishes, unit "gamma-G-seed-S" (may be null).
  const run::Journal* journal = nullptr;
};

namespace internal {

// Of the verdicts so far (in seed order, nullopt where pending), the decided prefix: how many
// learners were judged, how many succeeded, and whether that decides the test.
struct Judged {
  int judged = 0, successes = 0;
  bool decided = false;
};
inline Judged judge(const std::vector<run::Result>& verdicts, int required) {
  Judged j;
  const int controllers = static_cast<int>(verdicts.size());
  for (int failures = 0; j.judged < controllers && verdicts[j.judged] && !j.decided;) {
    (nlohmann::json::parse(*verdicts[j.judged++])["success"].get<bool>() ? j.successes
                                                                         : failures) += 1;
    j.decided = j.successes >= required || failures > controllers - required;
  }
  return j;
}

}  // namespace internal

/// Runs the acquisition test at γ; closeness = successes / controllers. A learner that diverges
/// (DivergenceError) has not acquired the task.
///
/// The learners are work units (run/batch.h) spread over the study's threads and processes,
/// judged in seed order, and the test stops as soon as that order decides it: after `required`
/// successes, or after `controllers - required + 1` failures. So the answer, the closeness
/// (successes among the learners judged, over `controllers`) and the count added to
/// `*learner_runs` (the learners judged) depend on the seeds only, not on the thread or process
/// count. Learners after the deciding one may already have started: they are cancelled (on
/// the root; elsewhere they finish) and neither judged nor counted.
template <class Task>
TestOutcome acquires(const Task& nominal, const AcquisitionTest& a, double gamma,
                     int* learner_runs) {
  Task task = nominal;
  task.set_gamma(gamma);
  if (a.stop && a.stop->load()) throw Stopped();
  if (a.on_test) a.on_test(gamma);
  run::Batch batch;
  for (int k = 0; k < a.controllers; ++k)
    batch.ids.push_back(run::unit_id({"gamma", run::number_part(gamma), "seed",
                                      std::to_string(a.seed + static_cast<std::uint64_t>(k))}));
  batch.compute = [&](int k, const std::atomic<bool>& cancel) -> run::Result {
    std::atomic<bool> halt{false};  // the test is decided, or a stop was asked for
    const std::function<void(int)> tick = [&](int) {
      if (a.on_trial) a.on_trial();
      if (cancel.load() || (a.stop && a.stop->load())) halt = true;
    };
    auto learner = learn::make_ngnet_learner(task, a.architecture, a.settings,
                                             a.seed + static_cast<std::uint64_t>(k));
    learn::LearnedController<Task> record;
    learn::learn_trials(learner, a.trials, &record, tick, &halt);
    if (halt.load()) return std::nullopt;  // stopped, or cancelled after the decision
    bool success = false;
    if (record.divergence.empty())  // diverged (learning or the greedy trial): not acquired
      success = learn::test_succeeded(
          task, learn::run_greedy_trial(learner, task.start_at(a.theta0)).trial);
    return nlohmann::json{{"success", success}}.dump();
  };
  batch.decided = [&](const std::vector<run::Result>& verdicts) {
    return internal::judge(verdicts, a.required).decided;
  };
  run::BatchOptions options;
  options.threads = a.threads;
  options.journal = a.journal;
  options.stop = a.stop;
  const run::BatchResult r = run::run_batch(batch, options);
  const internal::Judged j = internal::judge(r.results, a.required);
  if (!j.decided) throw Stopped();  // only a stop leaves a test undecided
  *learner_runs += j.judged;
  return {j.successes >= a.required, static_cast<double>(j.successes) / a.controllers};
}

/// The smallest γ in [gamma_lo, gamma_hi] with which the scheme acquires the task, by DIRECT-L
/// over x = -γ (so "largest passing x" is "smallest passing γ"), to resolution xtol.
template <class Task>
BoundarySearchResult min_gamma(const Task& task, const AcquisitionTest& a, double gamma_lo,
                               double gamma_hi, double xtol, int global_evaluations,
                               int max_evaluations, int* learner_runs) {
  BoundarySearchOptions o;
  o.lower = -gamma_hi;
  o.upper = -gamma_lo;
  o.xtol = xtol;
  o.global_evaluations = global_evaluations;
  o.max_evaluations = max_evaluations;
  o.stop = a.stop;
  BoundarySearchResult r =
      largest_passing([&](double x) { return acquires(task, a, -x, learner_runs); }, o);
  r.value = -r.value;
  for (auto& t : r.tried) t.first = -t.first;
  return r;
}

/// The paper's procedure (4.2.1: "starting from 1.0 and gradually reducing by 0.05, and found
/// the smallest value with which the learning method acquired"): every γ = start, start - step,
/// ... down to floor_gamma is tested, and the answer is the smallest that acquires the task
/// (found = false if none does). Acquisition need not be monotone in γ; the γ just above the
/// first failure, where a sweep that stopped there would end, is in `tried` (see
/// last_before_first_failure).
template <class Task>
BoundarySearchResult min_gamma_sweep(const Task& task, const AcquisitionTest& a, double start,
                                     double step, double floor_gamma, int* learner_runs) {
  BoundarySearchResult r;
  for (int i = 0;; ++i) {
    const double g = std::round((start - i * step) * 1e9) / 1e9;  // 1.0, 0.95, ... exactly
    if (g < floor_gamma - 1e-12) break;
    bool passed = false;
    try {
      passed = acquires(task, a, g, learner_runs).passed;
    } catch (const Stopped&) {
      r.interrupted = true;
      break;
    }
    ++r.evaluations;
    r.tried.emplace_back(g, passed);
    if (passed) {
      r.found = true;
      r.value = g;
    }
  }
  return r;
}

/// Of a sweep's `tried` (in sweep order): the last γ that acquired before the first that did
/// not, i.e. the answer of a sweep that stops at its first failure; NaN if the first γ failed.
inline double last_before_first_failure(const std::vector<std::pair<double, bool>>& tried) {
  double last = std::nan("");
  for (const auto& [g, passed] : tried) {
    if (!passed) break;
    last = g;
  }
  return last;
}

}  // namespace rrl::search
