#pragma once
// The program shared by pendulum_swingup and cartpole_swingup: learn K controllers of one scheme
// on a swing-up task, write the learning curves, a summary and every controller.

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "cli.h"
#include "rrl/io/controller.h"
#include "rrl/io/files.h"
#include "rrl/io/memory.h"
#include "rrl/io/output.h"
#include "rrl/io/settings.h"
#include "rrl/learn/ngnet_learner.h"
#include "rrl/recipes/recipe.h"

namespace rrl::cli {

/// Prints "name: done/total trials, elapsed, ~left" to stderr at most every two seconds.
class Progress {
 public:
  Progress(std::string name, long total, bool quiet)
      : name_(std::move(name)), total_(total), quiet_(quiet), start_(Clock::now()), last_(start_) {}
  void tick() {
    const long done = ++done_;
    if (quiet_) return;
    const auto now = Clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    if (done != total_ && now - last_ < std::chrono::seconds(2)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double left = done > 0 ? elapsed * (total_ - done) / done : 0.0;
    std::fprintf(stderr, "%s: %ld/%ld trials, %.0f s elapsed, ~%.0f s left\n", name_.c_str(), done,
                 total_, elapsed, left);
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string name_;
  long total_;
  bool quiet_;
  std::atomic<long> done_{0};
  Clock::time_point start_, last_;
  std::mutex mutex_;
};

inline double mean_of_last(const std::vector<double>& v, int count) {
  const int n = std::min<int>(count, static_cast<int>(v.size()));
  double s = 0.0;
  for (int i = static_cast<int>(v.size()) - n; i < static_cast<int>(v.size()); ++i) s += v[i];
  return n ? s / n : 0.0;
}

inline std::string format_double(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

/// Options of a swing-up learning program.
struct SwingUpOptions {
  std::string scheme = "vg-robust";
  double gamma = 0.0;  // 0: the paper's γ for the scheme
  int trials = 1000;
  int controllers = 10;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores
  std::string input_gain;  // empty: not given (model)
  std::string out;
  bool replace = false;
  bool quiet = false;
  std::vector<std::string> set;
  std::vector<std::string> setting;
  std::vector<double> w_max;  // empty: the task's w_j^max
  std::vector<std::string> arguments;  // the command line, recorded in the run folder
};

inline void add_swing_up_options(CLI::App& app, SwingUpOptions& o) {
  app.add_option("--scheme", o.scheme, "adc, ac, vg-robust or vg-standard")
      ->check(CLI::IsMember({"adc", "ac", "vg-robust", "vg-standard"}));
  app.add_option("--gamma", o.gamma,
                 "robustness parameter γ of the robust schemes (default: the paper's)")
      ->check(positive_number());
  app.add_option("--trials", o.trials, "learning trials per controller")->check(positive_int());
  app.add_option("--controllers", o.controllers, "independent controllers (seeds S, S+1, ...)")
      ->check(whole_in(1, kMaxControllers));
  app.add_option("--seed", o.seed, "seed of the first controller (0 to 2^64 - 1)")->check(seed());
  app.add_option("--threads", o.threads, "threads (default: all cores; at most 1024)")
      ->check(whole_in(0, kMaxThreads));
  app.add_option("--input-gain", o.input_gain,
                 "value-gradient input gain: model (D.9, the default) or exact")
      ->check(CLI::IsMember({"model", "exact"}));
  app.add_option("--set", o.set, "plant parameter NAME=VALUE to learn with (repeatable)");
  app.add_option("--setting", o.setting,
                 "learner setting NAME=VALUE instead of the task's default (repeatable; the "
                 "numeric and true/false settings of summary.json \"settings\", e.g. eta=100, "
                 "charge_noise=true)");
  app.add_option("--w-max", o.w_max,
                 "the disturbances' w_j^max, comma-separated, one per disturbance (cart-pole: "
                 "default 1,10; C.9: with the d_j they set the robustness, as γ does for the "
                 "pendulum)")
      ->delimiter(',')
      ->check(number_in(0.0, 1e6, true));
  app.add_option("--out", o.out, "results folder (created; must not hold an earlier run)")
      ->required()
      ->check(non_empty());
  app.add_flag("--replace", o.replace,
               "replace the earlier run in --out (its files only; other files stay)");
  app.add_flag("--quiet", o.quiet, "no progress lines");
}

/// One NAME=VALUE assignment of option `flag` (e.g. "--set").
struct Assignment {
  std::string name, text;
};
inline Assignment split_assignment(const std::string& s, const std::string& flag) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(flag + " expects NAME=VALUE, got '" + s + "'");
  return {s.substr(0, eq), s.substr(eq + 1)};
}
/// The assignment's value, a number of the rule in io/text.h.
inline double assignment_value(const Assignment& a, const std::string& flag) {
  return io::parse_number(a.text, flag + " " + a.name);
}

/// Applies NAME=VALUE assignments to a plant (std::invalid_argument on a bad one).
template <class Plant>
void apply_sets(Plant& plant, const std::vector<std::string>& sets) {
  for (const std::string& s : sets) {
    const Assignment a = split_assignment(s, "--set");
    set_parameter(plant, a.name, assignment_value(a, "--set"));
  }
}

/// Applies NAME=VALUE assignments to the learner settings (io::assign_setting: every settable
/// field of learn/settings.h) and validates the result. std::invalid_argument on a bad one.
inline LearnerSettings apply_settings(const LearnerSettings& settings,
                                      const std::vector<std::string>& assignments) {
  LearnerSettings s = settings;
  for (const std::string& text : assignments) {
    const Assignment a = split_assignment(text, "--setting");
    io::assign_setting(&s, a.name, a.text, "--setting");
  }
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--setting: ") + e.what());
  }
  return s;
}

/// The γ a swing-up run learns with: --gamma or the paper's for a robust scheme, ∞ for a
/// standard one (only for a task with a γ).
template <class Recipe>
double swing_up_gamma(const SwingUpOptions& o, Scheme scheme) {
  if (!is_robust(scheme)) return std::numeric_limits<double>::infinity();
  return o.gamma > 0 ? o.gamma : Recipe::printed_gamma(scheme);
}

/// The task of a swing-up run: --set, --gamma and --w-max applied and checked.
template <class Recipe>
typename Recipe::Problem swing_up_task(const SwingUpOptions& o, Scheme scheme) {
  using Task = typename Recipe::Problem;
  Task task;
  apply_sets(task.plant, o.set);
  if constexpr (Task::kHasGamma) {
    if (o.gamma > 0 && !is_robust(scheme))
      throw std::invalid_argument("--gamma is for the robust schemes (adc, vg-robust): " +
                                  o.scheme + " learns without a disturber");
    task.set_gamma(swing_up_gamma<Recipe>(o, scheme));
  } else if (o.gamma > 0) {
    throw std::invalid_argument(std::string(Task::kName) +
                                " has no gamma: its disturbance costs set the robustness");
  }
  if (!o.w_max.empty()) {
    if constexpr (Task::kHasGamma) {
      throw std::invalid_argument(std::string(Task::kName) +
                                  " has no --w-max: its robustness is set by --gamma");
    } else {
      if (!is_robust(scheme))
        throw std::invalid_argument("--w-max is for the robust scheme: " + o.scheme +
                                    " learns without a disturber");
      if (o.w_max.size() != task.disturbance_cost.size())
        throw std::invalid_argument("--w-max: give " +
                                    std::to_string(task.disturbance_cost.size()) + " values, not " +
                                    std::to_string(o.w_max.size()));
      for (size_t j = 0; j < o.w_max.size(); ++j) task.disturbance_cost[j].maximum = o.w_max[j];
    }
  }
  task.validate();
  return task;
}

/// The learner settings of a swing-up run, checked with the rules of the controller reader.
template <class Recipe, class Task>
LearnerSettings swing_up_settings(const SwingUpOptions& o, Scheme scheme, const Task& task) {
  if (!o.input_gain.empty() && !is_value_gradient(scheme))
    throw std::invalid_argument("--input-gain is for the value-gradient schemes: " + o.scheme +
                                " has an actor");
  LearnerSettings settings = Recipe::default_settings(scheme);
  settings.input_gain = o.input_gain == "exact" ? InputGain::kExact : InputGain::kLearnedModel;
  settings = apply_settings(settings, o.setting);
  check_step_counts(task, settings, "--setting");
  return settings;
}

/// Refuses a run whose controllers would not fit in memory (io/memory.h): each holds its
/// learner and its learning curve until the end, and one controller at a time is serialised.
template <class Recipe, class Task>
void check_swing_up_memory(const SwingUpOptions& o, const Task& task,
                           const LearnerSettings& settings) {
  const auto one = make_ngnet_learner(task, Recipe::architecture(), settings, o.seed);
  const double learner = learner_memory_bytes(one);
  // Per trial: t_up and its JSON (summary), CSV text; per weight serialised: JSON value + text.
  constexpr double kPerTrial = 64, kPerSerialisedWeight = 48;
  const double weights = learner / sizeof(double);
  io::check_memory(o.controllers * (learner + kPerTrial * o.trials) + kPerSerialisedWeight * weights,
                   "--controllers " + std::to_string(o.controllers) + " --trials " +
                       std::to_string(o.trials));
}

/// The names a swing-up run writes into its folder.
inline std::vector<std::string> swing_up_outputs() {
  return {"controller-*.json", "learning_curves.csv", "summary.json", "surface.csv"};
}

/// Learns and writes everything; `extra(controllers, folder)` may add task-specific files.
template <class Recipe, class Extra>
int run_swing_up(const std::string& program, const SwingUpOptions& o, const Extra& extra) {
  using Task = typename Recipe::Problem;
  const Scheme scheme = parse_scheme(o.scheme);
  check_seed_range(o.seed, o.controllers);
  const Task task = swing_up_task<Recipe>(o, scheme);
  const LearnerSettings settings = swing_up_settings<Recipe>(o, scheme, task);
  check_swing_up_memory<Recipe>(o, task, settings);
  const int threads = o.threads > 0
                          ? o.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  io::RunFolder folder(o.out, {"--out", program, o.arguments, swing_up_outputs(), o.replace});
  Progress progress(program + " " + o.scheme, static_cast<long>(o.trials) * o.controllers, o.quiet);
  install_stop_handlers();
  LearnOptions learn;
  learn.trials = o.trials;
  learn.controllers = o.controllers;
  learn.seed = o.seed;
  learn.threads = threads;
  learn.on_trial = [&](int, int) { progress.tick(); };
  learn.stop = &stop_requested();
  auto controllers = learn_controllers(task, Recipe::architecture(), settings, learn);
  // Interrupted: keep the controllers that finished all their trials, and say so. A controller
  // whose learning diverged is reported (summary "diverged", a line on stderr) and left out of
  // the learning curves, the means and the controller files.
  std::vector<int> finished, diverged;
  bool interrupted = false;
  for (int k = 0; k < o.controllers; ++k) {
    if (controllers[k].complete)
      finished.push_back(k);
    else if (!controllers[k].divergence.empty())
      diverged.push_back(k);
    else
      interrupted = true;
  }

  nlohmann::json summary;
  summary["program"] = program;
  summary["task"] = Task::kName;
  summary["scheme"] = o.scheme;
  if constexpr (Task::kHasGamma)
    summary["gamma"] = io::inf_or_number(swing_up_gamma<Recipe>(o, scheme));
  else
    summary["gamma"] = nullptr;
  summary["input_gain"] =
      is_value_gradient(scheme) ? (o.input_gain.empty() ? "model" : o.input_gain) : "none";
  summary["trials"] = o.trials;
  summary["controllers"] = o.controllers;
  summary["seed"] = o.seed;
  summary["parameters"] = io::parameters_to_json(task.plant);
  if constexpr (!Task::kHasGamma) {
    nlohmann::json w_max = nlohmann::json::array();
    for (const auto& d : task.disturbance_cost) w_max.push_back(d.maximum);
    summary["w_max"] = w_max;
  }
  summary["settings"] = io::to_json(settings);
  const PrintedSettings printed = Recipe::printed_settings(scheme);
  summary["printed_settings"] = io::printed_to_json(printed.values, printed.not_printed);
  nlohmann::json per = nlohmann::json::array();
  double sum_last = 0.0;
  std::string csv = "trial";
  for (int k : finished) csv += ",c" + std::to_string(k);
  csv += ",mean\n";
  for (int t = 0; t < o.trials && !finished.empty(); ++t) {
    csv += std::to_string(t + 1);
    double s = 0.0;
    for (int k : finished) {
      csv += "," + format_double(controllers[k].t_up[t]);
      s += controllers[k].t_up[t];
    }
    csv += "," + format_double(s / finished.size()) + "\n";
  }
  for (int k : finished) {
    const auto& c = controllers[k];
    const double last = mean_of_last(c.t_up, 100);
    sum_last += last;
    int failures = 0;
    for (bool f : c.failed) failures += f;
    per.push_back({{"index", k},
                   {"seed", c.seed},
                   {"mean_t_up_last_100", last},
                   {"failures", failures},
                   {"t_up", c.t_up}});
  }
  const double mean_last = finished.empty() ? 0.0 : sum_last / finished.size();
  summary["mean_t_up_last_100"] = mean_last;
  summary["per_controller"] = per;
  nlohmann::json gone = nlohmann::json::array();
  for (int k : diverged)
    gone.push_back({{"index", k},
                    {"seed", controllers[k].seed},
                    {"trials_learned", controllers[k].t_up.size()},
                    {"message", controllers[k].divergence}});
  summary["diverged"] = gone;
  summary["interrupted"] = interrupted;
  // Each file is written atomically; if one fails, the folder drops this run's files.
  for (int k : finished) {
    folder.write("controller-" + std::to_string(k) + ".json",
                 io::controller_to_json(*controllers[k].learner, controllers[k].seed).dump() + "\n");
  }
  if (!finished.empty()) {
    folder.write("learning_curves.csv", csv);
    if (!interrupted) {
      std::vector<LearnedController<Task>> kept;  // the task's own files use these
      for (int k : finished) kept.push_back(std::move(controllers[k]));
      extra(kept, folder);
    }
  }
  if (!finished.empty() || !interrupted) {
    folder.write("summary.json", summary.dump(1) + "\n");
    folder.finish(interrupted ? "interrupted" : "complete");
  }
  for (int k : diverged)
    std::fprintf(stderr, "%s: controller %d (seed %llu) diverged and is left out: %s\n",
                 program.c_str(), k, static_cast<unsigned long long>(controllers[k].seed),
                 controllers[k].divergence.c_str());
  if (interrupted) {
    std::fprintf(stderr, "%s: interrupted: kept the %zu of %d controllers that finished, in %s\n",
                 program.c_str(), finished.size(), o.controllers,
                 finished.empty() ? "nothing (no folder left)" : o.out.c_str());
    return kInterrupted;
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "%s %s: mean t_up over the last 100 trials %.2f s (%zu of %d controllers, %d "
                "trials%s)\n",
                program.c_str(), o.scheme.c_str(), mean_last, finished.size(), o.controllers,
                o.trials, diverged.empty() ? "" : "; the others diverged");
  print_result(line);
  return 0;
}

}  // namespace rrl::cli
