#pragma once
/// \file
/// The min-gamma study for any recipe whose problem has a γ (robustness_search's subcommand for
/// the pendulum, a user's task program's: cli/task_program.h; the flags are
/// cli/min_gamma_search.h's): the smallest γ with which a robust
/// scheme still acquires the swing-up: at least R of K learners (default 8 of 10) swing up from
/// the task's test angle after N trials. NLopt searches [--gamma-lo, --gamma-hi]; the sweep
/// tests 1.0, 0.95, ... down to --gamma-lo.

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/io/format.h"
#include "rrl/io/memory.h"
#include "rrl/io/settings.h"
#include "rrl/io/text.h"
#include "rrl/recipes/concept.h"
#include "rrl/recipes/request.h"
#include "rrl/search/robustness.h"
#include "rrl/study/assignments.h"
#include "rrl/study/learning_run.h"
#include "rrl/study/progress.h"
#include "rrl/study/search_result.h"
#include "rrl/study/stop.h"
#include "rrl/study/unit_check.h"
#include "rrl/study/unit_study.h"

namespace rrl::study {

using nlohmann::json;

/// What min-gamma asks: the learning runs (LearningSearch), the robust scheme, nlopt, sweep or
/// both, the learners that must swing up, NLopt's γ range and the plant's values (--set).
struct MinGammaRequest : LearningSearch {
  std::string scheme = "vg-robust", method = "nlopt";
  int required = 8;
  double gamma_lo = 0.05, gamma_hi = 1.0;
  std::vector<recipes::ParameterValue> set;
};

// The acquisition test of every γ tried, with the learners' memory checked for the threads.
template <class Recipe>
search::AcquisitionTest acquisition_test(const MinGammaRequest& o,
                                         const typename Recipe::Problem& task) {
  search::AcquisitionTest a;
  a.scheme = learn::parse_scheme(o.scheme);
  a.architecture = Recipe::architecture();
  a.settings =
      recipes::apply_setting_values(o.setting, "--setting", Recipe::default_settings(a.scheme));
  learn::check_step_counts(task, a.settings, "--setting");
  a.threads = thread_count(o.learn.threads);
  // At most one learner per thread is alive, each with its learning curve.
  const auto one = learn::make_ngnet_learner(task, a.architecture, a.settings, o.learn.seed);
  io::check_memory(std::min(o.learn.controllers, a.threads) *
                       (learn::learner_memory_bytes(one) + 16.0 * o.learn.trials),
                   "--trials " + std::to_string(o.learn.trials),
                   io::thread_reserve_bytes(std::min(o.learn.controllers, a.threads)));
  a.stop = &stop_requested();
  a.trials = o.learn.trials;
  a.controllers = o.learn.controllers;
  a.required = o.required;
  a.seed = o.learn.seed;
  a.theta0 = task.test_angle;
  return a;
}

// Checks a unit of the acquisition tests before a resumed search adopts it: gamma-G-seed-S with
// G a positive γ and S one of the search's seeds, the verdict a boolean "success".
inline void check_min_gamma_unit(const std::string& id, const std::string& text,
                                 std::uint64_t first_seed, int controllers) {
  const auto at = id.find("-seed-");
  double gamma = 0;
  std::uint64_t seed = 0;
  std::string why;
  if (id.rfind("gamma-", 0) != 0 || at == std::string::npos ||
      !io::read_number(id.substr(6, at - 6), &gamma, &why) || !(gamma > 0) ||
      !io::read_whole(id.substr(at + 6), &seed, &why) || seed < first_seed ||
      seed - first_seed >= static_cast<std::uint64_t>(controllers))
    throw std::invalid_argument("not a unit of this search (gamma-G-seed-S, S one of its seeds)");
  unit_check::member(unit_check::object(text), "success", "boolean");
}

// The NLopt search (--method nlopt or both).
template <class Task>
json nlopt_json(const Task& task, const search::AcquisitionTest& a, const MinGammaRequest& o,
                int* runs) {
  *runs = 0;
  const auto r = search::min_gamma(task, a, o.gamma_lo, o.gamma_hi, o.boundary.xtol,
                                   o.boundary.global_evaluations, o.boundary.max_evaluations, runs);
  json j = result_json(r);
  j["learner_runs"] = *runs;
  j["bounds"] = {o.gamma_lo, o.gamma_hi};
  add_budget(j, o.boundary);
  return j;
}

// The sweep 1.0, 0.95, ... (--method sweep or both).
template <class Task>
json sweep_json(const Task& task, const search::AcquisitionTest& a, const MinGammaRequest& o,
                int* runs) {
  *runs = 0;
  const auto r = search::min_gamma_sweep(task, a, 1.0, 0.05, o.gamma_lo, runs);
  json j = result_json(r);
  j["learner_runs"] = *runs;
  j["start"] = 1.0;
  j["step"] = 0.05;
  j["floor"] = o.gamma_lo;
  const double stop = search::last_before_first_failure(r.tried);
  j["last_before_first_failure"] = std::isnan(stop) ? json(nullptr) : json(stop);
  return j;
}

template <class Recipe>
int min_gamma(const MinGammaRequest& o, const std::vector<std::string>& command_line) {
  if (o.required < 1 || o.required > o.learn.controllers)
    throw std::invalid_argument("--required must be between 1 and --controllers");
  check_seed_range(o.learn.seed, o.learn.controllers);
  typename Recipe::Problem task;
  recipes::apply_plant_values(o.set, "--set", task.plant);
  search::AcquisitionTest a = acquisition_test<Recipe>(o, task);
  // One progress line per acquisition test (its learners' trials), on stderr.
  std::unique_ptr<Progress> progress;
  int runs = 0;  // learner runs of the search running now
  a.on_test = [&](double gamma) {
    progress = std::make_unique<study::Progress>(
        io::formatted("min-gamma %s: γ = %.4g (learner runs so far %d)", o.scheme.c_str(), gamma,
                      runs),
        static_cast<long>(o.learn.trials) * o.learn.controllers, o.learn.quiet);
  };
  a.on_trial = [&] { progress->tick(); };
  json out = {{"format", "rrl-min-gamma"},
              {"version", kSearchResultVersion},
              {"search", "min-gamma"},
              {"scheme", o.scheme},
              {"method", o.method},
              {"trials", o.learn.trials},
              {"controllers", o.learn.controllers},
              {"required", o.required},
              {"seed", o.learn.seed},
              {"theta0", a.theta0},
              {"parameters", io::parameters_to_json(task.plant)},
              {"settings", io::to_json(a.settings)}};
  UnitStudy units("min-gamma", {o.learn.threads, "", o.learn.quiet},
                  search_units_folder(o.result, o.resume, "min-gamma", command_line, out,
                                      [o](const std::string& id, const std::string& text) {
                                        check_min_gamma_unit(id, text, o.learn.seed,
                                                             o.learn.controllers);
                                      }));
  a.journal = units.journal();
  install_stop_handlers();
  bool interrupted = false;  // a search stopped before its end
  if (o.method == "nlopt" || o.method == "both") {
    out["nlopt"] = nlopt_json(task, a, o, &runs);
    interrupted = out["nlopt"]["interrupted"].get<bool>();
  }
  if ((o.method == "sweep" || o.method == "both") && !interrupted) {
    out["sweep"] = sweep_json(task, a, o, &runs);
    interrupted = out["sweep"]["interrupted"].get<bool>();
  }
  out["interrupted"] = interrupted;
  units.finish(interrupted);
  return finish_search(o.result, out, 1, command_line);
}

}  // namespace rrl::study
