#pragma once
/// \file
/// The max-param and min-param studies (robustness_search's subcommands, and a user's task
/// program's: cli/task_program.h; the flags are cli/parameter_search.h's) for the controller
/// files of any recipe: how far a plant
/// parameter can move from the saved controller's value (the nominal, --set applied) before the
/// controller first fails (t_up <= the task's success time in a greedy trial from θ(0)): the
/// largest value up to --upper (default 10 times the nominal), or the smallest down to --lower
/// (default a tenth of it). The nominal is tested first; a controller that fails there is
/// reported as such ("status": "fails_at_nominal", no value). With --grid-step also a scan of
/// the same ladder for comparison (include/rrl/search/from_nominal.h).
///
/// --controller takes several files (of one task): each controller's search is a work unit
/// (run/batch.h) over the study's threads and processes, and the output is one result line per
/// controller, in the order given, on stdout and in --result; with --result the finished ones
/// are kept in RESULT.units, which --resume goes on from (docs/CLUSTER.md).

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rrl/io/format.h"
#include "rrl/io/settings.h"
#include "rrl/recipes/request.h"
#include "rrl/run/batch.h"
#include "rrl/search/robustness.h"
#include "rrl/study/assignments.h"
#include "rrl/study/controller_file.h"
#include "rrl/study/search_result.h"
#include "rrl/study/unit_check.h"
#include "rrl/study/unit_study.h"

namespace rrl::study {

using nlohmann::json;

struct ParamRequest {
  search::Direction direction = search::Direction::kLargest;
  std::vector<std::string> controllers;
  std::string param;
  double theta0 = std::nan("");
  std::vector<recipes::ParameterValue> set;
  double bound = std::nan(""), grid_step = 0.0;  // bound: --upper (max) or --lower (min)
  SearchBudget boundary;
  bool quiet = false;    // accepted: the search prints no progress
  LearningSearch files;  // --result, --resume, --threads (files.learn.threads)
};

inline bool largest(const ParamRequest& o) { return o.direction == search::Direction::kLargest; }

// The search's options: the range from the nominal to the bound (checked as values of the
// parameter), the budget. A bound the plant refuses, or a range --xtol cannot resolve, is refused
// naming the flags (the default bound is 10 times the nominal, or a tenth of it).
template <class Learner>
search::BoundarySearchOptions search_range(Learner& controller, const ParamRequest& o) {
  search::BoundarySearchOptions s = boundary_options(o.boundary);
  const std::string flag = largest(o) ? "--upper" : "--lower";
  std::string bound = flag + " " + io::format_double(o.bound),
              range = "from the nominal to " + bound;
  if (std::isnan(o.bound)) {
    bound = "the default " + flag + " (" + (largest(o) ? "10 times" : "a tenth of") +
            " the nominal " + o.param + " = " +
            io::format_double(plant::get_parameter(controller.environment(), o.param));
    for (const recipes::ParameterValue& p : o.set)
      if (p.name == o.param) bound += ", --set " + p.name + "=" + io::exact_number(p.value);
    bound += ")";
    range = "from the nominal to " + bound;
  }
  try {
    search::set_range_from_nominal(controller.environment(), o.param, o.direction, o.bound, flag,
                                   &s);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind(flag, 0) == 0) throw;  // it names the flag already
    throw std::invalid_argument(bound + ": " + what);
  }
  check_resolution(s.lower, s.upper, o.boundary, o.param, range);
  if (o.grid_step > 0) {  // a grid too fine is bad input: say so before the search runs
    try {
      search::grid_points(s.lower, s.upper, o.grid_step);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--grid-step: ") + e.what());
    }
  }
  return s;
}

// The search of one controller file: its result (without provenance), or nothing when a stop
// cut it short.
template <class Recipe>
std::optional<json> param_search(const json& file, const std::string& path, const ParamRequest& o) {
  auto controller = io::controller_from_json<typename Recipe::Problem>(file, path);
  recipes::apply_plant_values(o.set, "--set", controller.environment());
  const double theta0 = std::isnan(o.theta0) ? controller.task().test_angle : o.theta0;
  const search::BoundarySearchOptions s = search_range(controller, o);
  const auto r = search::parameter_search(controller, o.param, theta0, o.direction, s);
  json out = {{"format", largest(o) ? "rrl-max-param" : "rrl-min-param"},
              {"version", largest(o) ? kMaxParamVersion : kMinParamVersion},
              {"controller", path},
              {"task", Recipe::Problem::kName},
              {"settings", io::to_json(controller.settings())},
              {"param", o.param},
              {"direction", largest(o) ? "max" : "min"},
              {"method", "nlopt-direct-l"},
              {"lower", s.lower},
              {"upper", s.upper},
              {"theta0", theta0},
              {"parameters", io::parameters_to_json(controller.environment())}};
  out.update(nominal_json(r));
  out["nominal"] = r.nominal;
  out["bound"] = r.bound;
  out["tried"] = tried_json(r.tried);
  out["interrupted"] = r.interrupted;
  add_budget(out, o.boundary);
  if (o.grid_step > 0 && !r.interrupted) {
    const auto g =
        search::parameter_grid(controller, o.param, theta0, r.bound, o.grid_step, s.stop);
    out["grid"] = nominal_json(g);
    out["grid"]["step"] = o.grid_step;
    out["interrupted"] = g.interrupted;
  }
  return out;
}

// What identifies a max-param or min-param study: its controllers, parameter, direction, plant
// changes, start, bound, grid step and budget.
inline nlohmann::json param_study(const ParamRequest& o) {
  nlohmann::json study = {{"controllers", o.controllers},
                          {"param", o.param},
                          {"direction", largest(o) ? "max" : "min"},
                          {"set", recipes::plant_value_texts(o.set)},
                          {"theta0", o.theta0},
                          {"bound", o.bound},
                          {"grid_step", o.grid_step}};
  add_budget(study, o.boundary);
  return study;
}

// Every controller's search as a unit; the result lines, all there, or those before the first
// a stop cut short, marked interrupted.
template <class Recipe>
int param_searches(const ParamRequest& o, const std::vector<std::string>& command_line) {
  std::vector<json> files;
  // In memory: every file, a learner per thread, every result (its tried points). Each file is
  // read with its memory checked beside the rest (study/controller_file.h).
  const MemoryBeside results{
      o.controllers.size() * (4096.0 + 200.0 * o.boundary.max_evaluations),
      " with the searches of " + std::to_string(o.controllers.size()) + " controllers"};
  const int threads = thread_count(o.files.learn.threads);
  const double reserved = io::thread_reserve_bytes(threads);
  double held = 0, learner = 0;
  for (const std::string& path : o.controllers) {
    double parsed = 0;
    files.push_back(read_controller_json(
        path, {results.bytes + held + threads * learner, results.what, reserved}, &parsed));
    held += parsed;
    if (const std::string task = io::controller_task(files.back(), path);
        task != Recipe::Problem::kName)
      throw std::invalid_argument("--controller " + path + ": a controller of task " + task +
                                  ", not " + Recipe::Problem::kName + " as the first");
    // Bad input (a bound, an unknown parameter) is refused before any search.
    auto c = io::controller_from_json<typename Recipe::Problem>(files.back(), path);
    recipes::apply_plant_values(o.set, "--set", c.environment());
    search_range(c, o);
    learner = std::max(learner, learn::learner_memory_bytes(c));
  }
  const nlohmann::json study = param_study(o);
  run::Batch batch;
  for (size_t k = 0; k < o.controllers.size(); ++k)
    batch.ids.push_back(run::unit_id({"controller", std::to_string(k)}));
  const std::set<std::string> ids(batch.ids.begin(), batch.ids.end());
  const std::string name = largest(o) ? "max-param" : "min-param";
  UnitStudy units(name, {o.files.learn.threads, o.files.shard, o.quiet},
                  search_units_folder(o.files.result, o.files.resume, name, command_line, study,
                                      [ids](const std::string& id, const std::string& text) {
                                        unit_check::known(id, ids);
                                        unit_check::member(unit_check::object(text), "status",
                                                           "string");
                                      }));
  batch.compute = [&](int k, const std::atomic<bool>&) -> run::Result {
    const auto out = param_search<Recipe>(files[k], o.controllers[k], o);
    if (!out || out->value("interrupted", false)) return std::nullopt;
    return out->dump();
  };
  const run::BatchResult r = units.run(batch, nullptr, 0, true);
  if (const std::optional<int> code = units.ended_here(r)) return *code;
  units.finish(r.stopped);
  std::vector<json> lines;
  for (const run::Result& x : r.results) {
    if (!x) break;
    lines.push_back(json::parse(*x));
  }
  return finish_search_lines(o.files.result, lines, r.stopped, command_line);
}

}  // namespace rrl::study
