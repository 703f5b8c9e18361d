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
#include "rrl/learn/swing_up.h"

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
  std::string input_gain = "model";
  std::string out;
  bool quiet = false;
  std::vector<std::string> set;
  std::vector<std::string> setting;
  std::vector<double> w_max;  // empty: the task's w_j^max
};

inline void add_swing_up_options(CLI::App& app, SwingUpOptions& o) {
  app.add_option("--scheme", o.scheme, "adc, ac, vg-robust or vg-standard")
      ->check(CLI::IsMember({"adc", "ac", "vg-robust", "vg-standard"}));
  app.add_option("--gamma", o.gamma, "robustness parameter γ (default: the paper's for the scheme)")
      ->check(positive_number());
  app.add_option("--trials", o.trials, "learning trials per controller")
      ->check(CLI::PositiveNumber);
  app.add_option("--controllers", o.controllers, "independent controllers (seeds S, S+1, ...)")
      ->check(CLI::Range(1, kMaxControllers));
  app.add_option("--seed", o.seed, "seed of the first controller")->check(CLI::NonNegativeNumber);
  app.add_option("--threads", o.threads, "threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--input-gain", o.input_gain, "value-gradient input gain: model (D.9) or exact")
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
      ->check(positive_number() & CLI::Range(0.0, 1e6));
  app.add_option("--out", o.out, "results folder")->required()->check(non_empty());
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
/// The assignment's value; std::invalid_argument unless it is one whole finite number.
inline double assignment_value(const Assignment& a, const std::string& flag) {
  double value = 0.0;
  size_t used = 0;
  try {
    value = std::stod(a.text, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != a.text.size() || !std::isfinite(value))
    throw std::invalid_argument(flag + " " + a.name + ": '" + a.text + "' is not a finite number");
  return value;
}

/// Applies NAME=VALUE assignments to a plant (std::invalid_argument on a bad one).
template <class Plant>
void apply_sets(Plant& plant, const std::vector<std::string>& sets) {
  for (const std::string& s : sets) {
    const Assignment a = split_assignment(s, "--set");
    set_parameter(plant, a.name, assignment_value(a, "--set"));
  }
}

/// Applies NAME=VALUE assignments to the learner settings of io::to_json except the scheme: numbers
/// (eta, tau, sigma_u, ...), true/false (charge_noise, ...) and words (noise=inside_output, ...);
/// the result is validated. std::invalid_argument on a bad one.
inline LearnerSettings apply_settings(const LearnerSettings& settings,
                                      const std::vector<std::string>& assignments) {
  nlohmann::json j = io::to_json(settings);
  for (const std::string& s : assignments) {
    const Assignment a = split_assignment(s, "--setting");
    // The scheme is --scheme's: a learner's networks are built for it.
    if (!j.contains(a.name) || a.name == "scheme") {
      std::string known;
      for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "scheme") known += (known.empty() ? "" : ", ") + it.key();
      throw std::invalid_argument("--setting: unknown setting '" + a.name + "' (known: " + known +
                                  ")");
    }
    if (j[a.name].is_string()) {
      j[a.name] = a.text;  // settings_from_json names the values it accepts
    } else if (j[a.name].is_boolean()) {
      if (a.text != "true" && a.text != "false")
        throw std::invalid_argument("--setting " + a.name + "=" + a.text +
                                    ": the value must be true or false");
      j[a.name] = a.text == "true";
    } else {
      j[a.name] = assignment_value(a, "--setting");
    }
  }
  return io::settings_from_json(j, "--setting");  // validates
}

/// Learns and writes everything; `extra(controllers, out)` may add task-specific files.
template <class Task, class Extra>
int run_swing_up(const std::string& program, const SwingUpOptions& o, const Extra& extra) {
  const Scheme scheme = parse_scheme(o.scheme);
  Task task;
  apply_sets(task.plant, o.set);
  double gamma = std::numeric_limits<double>::infinity();
  if constexpr (Task::kHasGamma) {
    gamma = o.gamma > 0 ? o.gamma : Task::paper_gamma(scheme);
    task.set_gamma(is_robust(scheme) ? gamma : std::numeric_limits<double>::infinity());
  } else if (o.gamma > 0) {
    throw std::invalid_argument(std::string(Task::kName) +
                                " has no gamma: its disturbance costs set the robustness");
  }
  if (!o.w_max.empty()) {
    if constexpr (Task::kHasGamma) {
      throw std::invalid_argument(std::string(Task::kName) +
                                  " has no --w-max: its robustness is set by --gamma");
    } else {
      if (o.w_max.size() != task.disturbance_cost.size())
        throw std::invalid_argument("--w-max: give " +
                                    std::to_string(task.disturbance_cost.size()) + " values, not " +
                                    std::to_string(o.w_max.size()));
      for (size_t j = 0; j < o.w_max.size(); ++j) task.disturbance_cost[j].maximum = o.w_max[j];
    }
  }
  task.validate();
  LearnerSettings settings = Task::default_settings(scheme);
  settings.input_gain = o.input_gain == "exact" ? InputGain::kExact : InputGain::kLearnedModel;
  settings = apply_settings(settings, o.setting);
  const int threads = o.threads > 0
                          ? o.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  Progress progress(program + " " + o.scheme, static_cast<long>(o.trials) * o.controllers, o.quiet);
  make_directories(o.out);
  install_stop_handlers();
  auto controllers = learn_controllers(
      task, settings, o.trials, o.controllers, o.seed, threads, [&](int, int) { progress.tick(); },
      kDefaultWindowRadius, &stop_requested());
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
  summary["gamma"] =
      Task::kHasGamma
          ? io::inf_or_number(is_robust(scheme) ? gamma : std::numeric_limits<double>::infinity())
          : nlohmann::json(nullptr);
  summary["input_gain"] = is_value_gradient(scheme) ? o.input_gain : "none";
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
  // Everything is computed before anything is written; each file is written atomically.
  for (int k : finished)
    write_file_atomically(
        o.out + "/controller-" + std::to_string(k) + ".json",
        io::controller_to_json(*controllers[k].learner, controllers[k].seed).dump() + "\n");
  if (!finished.empty()) {
    write_file_atomically(o.out + "/learning_curves.csv", csv);
    if (!interrupted) {
      std::vector<LearnedController<Task>> kept;  // the task's own files use these
      for (int k : finished) kept.push_back(std::move(controllers[k]));
      extra(kept, o.out);
    }
  }
  if (!finished.empty() || !interrupted)
    write_file_atomically(o.out + "/summary.json", summary.dump(1) + "\n");
  for (int k : diverged)
    std::fprintf(stderr, "%s: controller %d (seed %llu) diverged and is left out: %s\n",
                 program.c_str(), k, static_cast<unsigned long long>(controllers[k].seed),
                 controllers[k].divergence.c_str());
  if (interrupted) {
    std::fprintf(stderr, "%s: interrupted: kept the %zu of %d controllers that finished, in %s\n",
                 program.c_str(), finished.size(), o.controllers, o.out.c_str());
    return kInterrupted;
  }
  std::printf(
      "%s %s: mean t_up over the last 100 trials %.2f s (%zu of %d controllers, %d "
      "trials%s)\n",
      program.c_str(), o.scheme.c_str(), mean_last, finished.size(), o.controllers, o.trials,
      diverged.empty() ? "" : "; the others diverged");
  return 0;
}

}  // namespace rrl::cli
