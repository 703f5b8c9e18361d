#pragma once
/// \file
/// The evaluation grid (docs/CLUSTER.md, docs/FORMATS.md#evaluation-grid): saved controllers of
/// one task × plant conditions (--grid, study/grid_axes.h) × starts, each pair a work unit
/// (run/batch.h) over the study's threads and processes, kept in --out as it finishes:
///
///   evaluate_grid --controller FILE... --grid NAME=V1,V2|LO:HI:N... [--set NAME=VALUE]...
///       (--tests N [--seed S] | [--theta0 RAD]) [--duration S]
///       --out DIR [--replace | --resume] [--threads T] [--quiet]
///
/// Each unit runs greedy trials of one controller on its plant with the condition's parameters
/// (the controller is not told, as in evaluate --set): N from the task's random initial states
/// drawn with --seed (the same starts for every controller and condition; Fig. 8), or one from
/// rest at --theta0 (default: the task's test angle; the robustness maps). The folder gets
/// grid.json (the controllers, the axes, every cell: successes, tests, rate, mean t_up, the t_up
/// of every start) and grid.csv (one row per cell: controller, seed, the axes' values,
/// successes, tests, success_rate, mean_t_up). The flags are cli/grid_program.h's.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rrl/io/format.h"
#include "rrl/io/output.h"
#include "rrl/io/provenance.h"
#include "rrl/io/settings.h"
#include "rrl/learn/greedy_tests.h"
#include "rrl/recipes/request.h"
#include "rrl/run/batch.h"
#include "rrl/study/assignments.h"
#include "rrl/study/controller_file.h"
#include "rrl/study/ending.h"
#include "rrl/study/grid_axes.h"
#include "rrl/study/learning_run.h"
#include "rrl/study/progress.h"
#include "rrl/study/stop.h"
#include "rrl/study/unit_check.h"
#include "rrl/study/unit_study.h"

namespace rrl::study {

struct GridRequest {
  std::vector<std::string> controllers, grid;
  std::vector<recipes::ParameterValue> set;  ///< --set: held in every condition
  int tests = 0;                             // 0: one trial from --theta0
  std::uint64_t seed = 1;
  double theta0 = std::nan("");
  double duration = 0.0;
  std::string out;
  bool replace = false, resume = false, quiet = false;
  std::string shard;  // --shard K/N (empty: the whole grid)
  int threads = 0;
  std::vector<std::string> arguments;
};

/// grid.json's format (docs/FORMATS.md#evaluation-grid).
inline constexpr const char* kGridFormat = "rrl-evaluation-grid";
inline constexpr int kGridVersion = 1;

using nlohmann::json;

template <class Task>
struct GridController {
  std::string file;
  learn::NGnetLearner<Task> learner;  // its environment with --set applied
  std::uint64_t seed;
};

// Every controller file, of the task of the first; --set and --duration applied. Each is read
// with its memory checked beside `work` (the study's results), the learners read before it and
// the threads' reserved address space; then all of them. The units share the learners (their
// greedy trials use its const queries, learn/greedy_trial.h), copying only the plant.
template <class Task>
std::vector<GridController<Task>> grid_controllers(const GridRequest& o,
                                                   const MemoryBeside& work = {}) {
  std::vector<GridController<Task>> out;
  const int threads = thread_count(o.threads);
  const double reserved = io::thread_reserve_bytes(threads);
  double held = 0;
  for (const std::string& path : o.controllers) {
    const json file = read_controller_json(path, {work.bytes + held, work.what, reserved});
    if (const std::string task = io::controller_task(file, path); task != Task::kName)
      throw std::invalid_argument("--controller " + path + ": a controller of task " + task +
                                  ", not " + Task::kName +
                                  " as the first: a grid compares "
                                  "controllers of one plant");
    GridController<Task> c{path, io::controller_from_json<Task>(file, path),
                           file.at("seed").get<std::uint64_t>()};
    recipes::apply_plant_values(o.set, "--set", c.learner.environment());
    if (o.duration > 0) {
      learn::check_trial_steps(o.duration, c.learner.settings().dt, "--duration");
      c.learner.task().trial_duration = o.duration;
    }
    held += learn::learner_memory_bytes(c.learner);
    out.push_back(std::move(c));
  }
  io::check_memory(work.bytes + held, std::to_string(out.size()) + " controllers" + work.what,
                   reserved);
  return out;
}

// What the results of `cells` cells of `tests` starts each (0: one from --theta0) take: the
// root holds every cell's text, then grid.json as JSON and as text. Measured 130 to 160 bytes
// per start and cell, and 2.9 kB per cell (the smallest ulimit -v under which evaluate_grid
// runs: 2 to 8 cells of 50000 to 200000 starts, 2000 to 4000 cells of one);
// docs/RELIABILITY.md#memory.
inline constexpr double kGridBytesPerStart = 200, kGridBytesPerCell = 4096;
inline MemoryBeside grid_results_memory(double cells, int tests) {
  return {cells * (kGridBytesPerCell + kGridBytesPerStart * std::max(1, tests)),
          " with " + io::format_double(cells) + " cells" +
              (tests > 0 ? " of --tests " + std::to_string(tests) : std::string())};
}

// Each axis a parameter of the plant, each value admissible (set_parameter's checks).
template <class Plant>
void check_axes(Plant plant, const std::vector<GridAxis>& axes) {
  for (const GridAxis& a : axes)
    for (double v : a.values) try {
        plant::set_parameter(plant, a.name, v);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(a.flag + " " + a.name + "=" + io::format_double(v) + ": " +
                                    e.what());
      }
}

inline std::string cell_id(int controller, const std::vector<GridAxis>& axes,
                           const std::vector<double>& values) {
  std::vector<std::string> parts = {"controller", std::to_string(controller)};
  for (size_t i = 0; i < axes.size(); ++i)
    parts.push_back(axes[i].name + "=" + run::number_part(values[i]));
  return run::unit_id(parts);
}

// One cell: the controller's tests on the condition's plant; nothing when a stop cut it short.
template <class Task>
run::Result grid_cell(const GridController<Task>& c, const std::vector<GridAxis>& axes,
                      const std::vector<double>& values, const GridRequest& o) {
  typename Task::Plant environment = c.learner.environment();  // the condition's plant
  for (size_t i = 0; i < axes.size(); ++i)
    plant::set_parameter(environment, axes[i].name, values[i]);
  const Task& task = c.learner.task();
  learn::GreedyTests g;
  if (o.tests > 0) {
    g = learn::run_greedy_tests(c.learner, environment, o.tests, o.seed, &stop_requested());
    if (g.completed < o.tests) return std::nullopt;
  } else {
    const double theta0 = std::isnan(o.theta0) ? task.test_angle : o.theta0;
    const learn::GreedyTrial r =
        learn::run_greedy_trial(c.learner, environment, task.start_at(theta0));
    g = {1,
         learn::test_succeeded(task, r.trial),
         r.trial.failed,
         !r.divergence.empty(),
         {theta0},
         {r.trial.t_up}};
  }
  double mean = 0;
  for (double t : g.t_up) mean += t / g.t_up.size();
  return json{{"successes", g.successes},
              {"tests", g.completed},
              {"success_rate", static_cast<double>(g.successes) / g.completed},
              {"failures", g.failures},
              {"diverged", g.diverged},
              {"mean_t_up", mean},
              {"theta0", g.theta0},
              {"t_up", g.t_up}}
      .dump();
}

// The starts a cell tries: --tests, or the one start of --theta0.
inline long cell_tests(const GridRequest& o) { return o.tests > 0 ? o.tests : 1; }

// Checks a cell's result before a resumed run adopts it (study/unit_check.h): every count
// within its `tests` starts, one start and one t_up in [0, duration] for each.
inline void check_cell(const json& cell, long tests, double duration) {
  using namespace unit_check;
  if (number(cell, "tests", 0, 1e18) != static_cast<double>(tests))
    throw std::invalid_argument("its result has other tests than this run's " +
                                std::to_string(tests));
  const double successes = number(cell, "successes", 0, tests);
  number(cell, "failures", 0, tests);
  number(cell, "diverged", 0, tests);
  if (number(cell, "success_rate", 0, 1) != successes / tests)
    throw std::invalid_argument("its result's success_rate is not successes / tests");
  number(cell, "mean_t_up", 0, duration);
  const json& t_up = member(cell, "t_up", "array");
  if (t_up.size() != static_cast<size_t>(tests) ||
      member(cell, "theta0", "array").size() != static_cast<size_t>(tests))
    throw std::invalid_argument("its result has not one start and one t_up per test");
  for (const json& t : t_up) number(json{{"t_up", t}}, "t_up", 0, duration);
}

// The run folder of a grid: the study `grid`, the controllers its inputs, each kept cell checked
// (among `ids`, check_cell) before a resumed run adopts it.
inline io::RunFolder::Options grid_folder_options(const GridRequest& o, const json& grid,
                                                  const std::vector<std::string>& ids,
                                                  double duration) {
  const std::set<std::string> known(ids.begin(), ids.end());
  const long tests = cell_tests(o);
  return {"--out",
          "evaluate_grid",
          o.arguments,
          {"grid.json", "grid.csv", kUnitFiles},
          o.replace,
          nullptr,
          o.resume,
          grid,
          o.controllers,
          [known, tests, duration](const std::string& id, const std::string& text) {
            unit_check::known(id, known);
            check_cell(unit_check::object(text), tests, duration);
          }};
}

// An axis as grid.json and map.json record it: the parameter's name, its unit and description
// (the plant's parameters(): what a reader labels it with) and the values.
template <class Plant>
json axis_json(const std::string& name, const std::vector<double>& values) {
  for (const auto& p : Plant::parameters())
    if (name == p.name)
      return {{"name", name}, {"unit", p.unit}, {"description", p.description}, {"values", values}};
  throw std::invalid_argument(std::string(Plant::kName) + ": unknown parameter '" + name + "'");
}

// grid.json without its cells: what was asked (the study, with the provenance).
template <class Task>
json grid_header(const std::vector<GridController<Task>>& controllers,
                 const std::vector<GridAxis>& axes, const GridRequest& o) {
  json cs = json::array(), as = json::array();
  for (size_t k = 0; k < controllers.size(); ++k) {
    const auto& c = controllers[k];
    cs.push_back({{"index", k},
                  {"file", c.file},
                  {"seed", c.seed},
                  {"scheme", learn::scheme_name(c.learner.settings().scheme)},
                  {"settings", io::to_json(c.learner.settings())},
                  {"parameters", io::parameters_to_json(c.learner.environment())}});
  }
  for (const GridAxis& a : axes) as.push_back(axis_json<typename Task::Plant>(a.name, a.values));
  const Task& task = controllers.front().learner.task();
  json starts = o.tests > 0 ? json{{"tests", o.tests}, {"seed", o.seed}}
                            : json{{"theta0", std::isnan(o.theta0) ? task.test_angle : o.theta0}};
  return {{"format", kGridFormat},
          {"version", kGridVersion},
          {"task", Task::kName},
          {"controllers", cs},
          {"axes", as},
          {"starts", starts},
          {"duration", task.trial_duration},
          {"success_time", task.success_time}};
}

// grid.csv: one row per cell, numbers only (docs/FORMATS.md#csv-files: the controllers' files and
// schemes are in grid.json).
inline std::string grid_csv(const json& grid) {
  std::string csv = "controller,seed";
  for (const json& a : grid["axes"]) csv += "," + a["name"].get<std::string>();
  csv += ",successes,tests,success_rate,mean_t_up\n";
  for (const json& cell : grid["cells"]) {
    const json& c = grid["controllers"][cell["controller"].get<size_t>()];
    csv += std::to_string(cell["controller"].get<int>()) + "," +
           std::to_string(c["seed"].get<std::uint64_t>());
    for (const json& v : cell["values"]) csv += "," + io::format_double(v.get<double>());
    csv += "," + std::to_string(cell["successes"].get<int>()) + "," +
           std::to_string(cell["tests"].get<int>()) + "," +
           io::format_double(cell["success_rate"].get<double>()) + "," +
           io::format_double(cell["mean_t_up"].get<double>()) + "\n";
  }
  return csv;
}

// The grid's controllers, everything checked before the work: no --set of an axis, the memory
// of the files and the results, every axis value admissible.
template <class Task>
std::vector<GridController<Task>> checked_grid_controllers(const GridRequest& o,
                                                           const std::vector<GridAxis>& axes) {
  refuse_sets_of_axes(axes, o.set);
  const double cells = static_cast<double>(condition_count(axes)) * o.controllers.size();
  auto controllers = grid_controllers<Task>(o, grid_results_memory(cells, o.tests));
  check_axes(controllers.front().learner.environment(), axes);
  return controllers;
}

/// The grid of Recipe's controllers (their files all of its task).
template <class Recipe>
int grid_study(const GridRequest& o) {
  using Task = typename Recipe::Problem;
  const std::vector<GridAxis> axes = parse_grid_axes(o.grid);
  const long conditions = condition_count(axes);
  const auto controllers = checked_grid_controllers<Task>(o, axes);
  json grid = grid_header(controllers, axes, o);
  run::Batch batch;
  for (size_t k = 0; k < controllers.size(); ++k)
    for (long c = 0; c < conditions; ++c)
      batch.ids.push_back(cell_id(static_cast<int>(k), axes, condition(axes, c)));
  UnitStudy study(
      "evaluate_grid", {o.threads, o.shard, o.quiet},
      UnitFolder{o.out, grid_folder_options(o, grid, batch.ids,
                                            controllers.front().learner.task().trial_duration)});
  Progress progress("evaluate_grid", static_cast<long>(batch.ids.size()), o.quiet, "cells");
  batch.compute = [&](int i, const std::atomic<bool>&) {
    run::Result r =
        grid_cell(controllers[i / conditions], axes, condition(axes, i % conditions), o);
    if (r) progress.tick();
    return r;
  };
  const run::BatchResult r = study.run(batch, &progress, 1, false);
  if (const std::optional<int> code = study.ended_here(r)) return *code;
  if (r.stopped) return study.interrupted(r, "cells");
  grid["provenance"] = io::provenance(o.arguments);
  grid["cells"] = json::array();
  for (size_t i = 0; i < r.results.size(); ++i) {
    json cell = json::parse(*r.results[i]);
    cell["controller"] = static_cast<long>(i) / conditions;
    cell["values"] = condition(axes, static_cast<long>(i) % conditions);
    grid["cells"].push_back(std::move(cell));
  }
  study.folder()->write("grid.csv", grid_csv(grid));
  study.folder()->write("grid.json", grid.dump(1) + "\n");
  study.finish(false);
  print_result(io::formatted("evaluate_grid: %zu controllers x %ld conditions in %s\n",
                             controllers.size(), conditions, o.out.c_str()));
  return 0;
}

/// The grid: the recipe of the first controller file among `Recipes` (a recipes::RecipeList).
template <class Recipes>
int run_grid(const GridRequest& o) {
  return with_controller_task<Recipes>(o.controllers.front(), [&](auto recipe) {
    return grid_study<typename decltype(recipe)::type>(o);
  });
}

}  // namespace rrl::study
