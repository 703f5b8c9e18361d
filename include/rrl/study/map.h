#pragma once
/// \file
/// The robustness map (robustness_search map; docs/FORMATS.md#robustness-map): where the
/// controllers of each group (a learning run's folder: robust, standard) succeed over two plant
/// parameters at once, and the boundary of each controller traced by NLopt:
///
///   robustness_search map --group NAME=DIR... --x NAME=LO:HI:N --y NAME=LO:HI:N
///       [--set NAME=VALUE]... (--tests N [--seed S] | [--theta0 RAD]) [--duration S]
///       [--no-boundary] BUDGET --out DIR [--replace | --resume] [--shard K/N] [--threads T]
///
/// Work units (run/batch.h): each controller on each (x, y) point, its greedy trials from the
/// starts (each run to its end, as Fig. 8's), as an evaluation grid cell (study/grid.h); and
/// for each controller and each y, the largest x from its nominal value up to HI with which it
/// still swings up from --theta0 (default the task's test angle) without a gap, by max-param's
/// search (search/robustness.h). The folder gets map.json, map.csv (per group and point: the
/// success rate over controllers × starts, mean and spread of t_up) and boundary.csv (per group
/// and y: the boundary's mean and range over the controllers). The flags are
/// cli/map_program.h's.

#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rrl/io/format.h"
#include "rrl/search/robustness.h"
#include "rrl/study/assignments.h"
#include "rrl/study/map_report.h"
#include "rrl/study/unit_check.h"
#include "rrl/study/unit_study.h"

namespace rrl::study {

// The controller files of a learning run's folder, controller-<k>.json by k.
inline std::vector<std::string> folder_controllers(const std::string& folder,
                                                   const std::string& group) {
  std::vector<std::pair<long, std::string>> found;
  if (DIR* d = ::opendir(folder.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      const std::string digits = name.size() > 16 ? name.substr(11, name.size() - 16) : "";
      if (name.rfind("controller-", 0) == 0 && name.size() > 16 &&
          name.compare(name.size() - 5, 5, ".json") == 0 && !digits.empty() &&
          digits.find_first_not_of("0123456789") == std::string::npos)
        found.emplace_back(std::stol(digits), folder + "/" + name);
    }
    ::closedir(d);
  } else {
    throw std::invalid_argument("--group " + group + ": cannot read the folder " + folder);
  }
  if (found.empty())
    throw std::invalid_argument("--group " + group + ": no controller-<k>.json in " + folder);
  std::sort(found.begin(), found.end());
  std::vector<std::string> files;
  for (auto& f : found) files.push_back(std::move(f.second));
  return files;
}

// --group NAME=DIR, each a distinct name; the files of all, in order, into *files.
inline std::vector<MapGroup> map_groups(const std::vector<std::string>& texts,
                                        std::vector<std::string>* files) {
  std::vector<MapGroup> groups;
  for (const std::string& t : texts) {
    const Assignment a = split_assignment(t, "--group");
    for (const MapGroup& g : groups)
      if (g.name == a.name) throw std::invalid_argument("--group " + a.name + " is given twice");
    if (a.text.empty()) throw std::invalid_argument("--group " + a.name + ": no folder");
    MapGroup g{a.name, a.text, {}};
    for (std::string& f : folder_controllers(a.text, a.name)) {
      g.controllers.push_back(static_cast<int>(files->size()));
      files->push_back(std::move(f));
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

// The boundary unit of controller `c` at y = `y`: the largest x from its nominal up to `x_hi`.
template <class Task>
run::Result boundary_unit(const GridController<Task>& c, const GridAxis& x, const GridAxis& y,
                          double y_value, double x_hi, const MapRequest& o) {
  learn::NGnetLearner<Task> learner = c.learner;
  plant::set_parameter(learner.environment(), y.name, y_value);
  search::BoundarySearchOptions s = boundary_options(o.boundary);
  search::set_range_from_nominal(learner.environment(), x.name, search::Direction::kLargest, x_hi,
                                 "--x", &s);
  const auto r = search::parameter_search(learner, x.name, boundary_theta0(learner.task(), o.cells),
                                          search::Direction::kLargest, s);
  if (r.interrupted) return std::nullopt;
  return nominal_json(r).dump();
}

// A row unit: controller `c` at y = `y` on every x, each point an evaluation grid cell; the
// cells in x order, or nothing when a stop cut one short.
template <class Task>
run::Result row_unit(const GridController<Task>& c, const std::vector<GridAxis>& axes, double y,
                     const GridRequest& o) {
  nlohmann::json cells = nlohmann::json::array();
  for (double x : axes[0].values) {
    const run::Result cell = grid_cell(c, axes, {x, y}, o);
    if (!cell) return std::nullopt;
    cells.push_back(nlohmann::json::parse(*cell));
  }
  return nlohmann::json{{"cells", cells}}.dump();
}

// Checks a map unit before a resumed run adopts it: a row holds a grid cell for every x
// (check_cell), a boundary a search's verdict.
inline void check_map_unit(const std::string& id, const std::string& text,
                           const std::set<std::string>& ids, size_t nx, long tests,
                           double duration) {
  unit_check::known(id, ids);
  const nlohmann::json unit = unit_check::object(text);
  if (id.rfind("row-", 0) != 0) {
    unit_check::member(unit, "status", "string");
    return;
  }
  const nlohmann::json& cells = unit_check::member(unit, "cells", "array");
  if (cells.size() != nx)
    throw std::invalid_argument("its row has " + std::to_string(cells.size()) + " cells, not " +
                                std::to_string(nx));
  for (const nlohmann::json& cell : cells) {
    if (!cell.is_object()) throw std::invalid_argument("its row has a cell that is no object");
    check_cell(cell, tests, duration);
  }
}

// The units: every controller's row at every y (a row is all the x points: units of a useful
// size to keep), then every controller's boundary at every y.
template <class Task>
run::Batch map_batch(const std::vector<GridController<Task>>& controllers,
                     const std::vector<GridAxis>& axes, const MapRequest& o, Progress& progress) {
  const size_t nk = controllers.size(), ny = axes[1].values.size();
  const double x_hi = *std::max_element(axes[0].values.begin(), axes[0].values.end());
  run::Batch batch;
  for (const char* kind : {"row", "boundary"}) {
    if (std::string(kind) == "boundary" && o.no_boundary) break;
    for (size_t k = 0; k < nk; ++k)
      for (double y : axes[1].values)
        batch.ids.push_back(run::unit_id(
            {kind, "controller", std::to_string(k), axes[1].name + "=" + run::number_part(y)}));
  }
  const size_t rows = nk * ny;
  batch.compute = [&controllers, &axes, &o, &progress, ny, x_hi, rows](int i,
                                                                       const std::atomic<bool>&) {
    const size_t u = static_cast<size_t>(i) % rows;
    const double y = axes[1].values[u % ny];
    const run::Result r = static_cast<size_t>(i) < rows
                              ? row_unit(controllers[u / ny], axes, y, o.cells)
                              : boundary_unit(controllers[u / ny], axes[0], axes[1], y, x_hi, o);
    if (r) progress.tick();
    return r;
  };
  return batch;
}

// Every controller's boundary range is checked before the work: HI above its nominal x.
// And --xtol must resolve it (study/search_result.h: check_resolution).
template <class Task>
void check_boundary_range(const std::vector<GridController<Task>>& controllers, const GridAxis& x,
                          const SearchBudget& budget) {
  const double x_hi = *std::max_element(x.values.begin(), x.values.end());
  for (const auto& c : controllers) {
    search::BoundarySearchOptions s;
    search::set_range_from_nominal(c.learner.environment(), x.name, search::Direction::kLargest,
                                   x_hi, "--x: its largest value for the boundary of " + c.file,
                                   &s);
    check_resolution(s.lower, s.upper, budget, x.name,
                     "the boundary of " + c.file + ", from its nominal to --x's largest value");
  }
}

// What a map keeps beside its controllers: every point's cell of every controller (as an
// evaluation grid's: kGridBytesPerCell, kGridBytesPerStart) and every boundary's search.
inline MemoryBeside map_results_memory(const MapRequest& o, const std::vector<GridAxis>& axes) {
  const double points = static_cast<double>(axes[0].values.size()) * axes[1].values.size();
  const double controllers = static_cast<double>(o.cells.controllers.size());
  MemoryBeside m = grid_results_memory(controllers * points, o.cells.tests);
  m.what = " with " + io::format_double(points) + " points of " + io::format_double(controllers) +
           " controllers" +
           (o.cells.tests > 0 ? " of --tests " + std::to_string(o.cells.tests) : "");
  if (!o.no_boundary)
    m.bytes += controllers * axes[1].values.size() * (4096.0 + 200.0 * o.boundary.max_evaluations);
  return m;
}

// map.json, map.csv and boundary.csv from the units' results.
template <class Task>
void write_map(io::RunFolder& folder, nlohmann::json map, const std::vector<MapGroup>& groups,
               const std::vector<GridAxis>& axes, const run::BatchResult& r, size_t controllers,
               const MapRequest& o) {
  const long conditions = condition_count(axes);
  std::vector<std::vector<double>> values;
  for (long c = 0; c < conditions; ++c) values.push_back(condition(axes, c));
  // The rows (controller k, y j) hold the cells of every x: into condition order, x slowest.
  const size_t nx = axes[0].values.size(), ny = axes[1].values.size();
  std::vector<nlohmann::json> cells(controllers * conditions), boundaries;
  for (size_t i = 0; i < r.results.size(); ++i) {
    nlohmann::json unit = nlohmann::json::parse(*r.results[i]);
    if (i >= controllers * ny) {
      boundaries.push_back(std::move(unit));
      continue;
    }
    const size_t k = i / ny, j = i % ny;
    for (size_t ix = 0; ix < nx; ++ix)
      cells[k * conditions + ix * ny + j] = std::move(unit["cells"][ix]);
  }
  map["provenance"] = io::provenance(o.cells.arguments);
  map["points"] = map_points(groups, cells, conditions, values);
  map["curves"] =
      o.no_boundary ? nlohmann::json::array() : map_curves(groups, boundaries, axes[1].values);
  map["cells"] = nlohmann::json::array();
  for (size_t i = 0; i < cells.size(); ++i) {
    cells[i]["controller"] = static_cast<long>(i) / conditions;
    cells[i]["values"] = values[i % conditions];
    map["cells"].push_back(std::move(cells[i]));
  }
  folder.write("map.csv", map_csv(map["points"]));
  folder.write("boundary.csv", boundary_csv(map["curves"]));
  folder.write("map.json", map.dump(1) + "\n");
}

// The run folder of a map: the study `map`, the controllers its inputs, each kept unit checked
// against the study's units (check_map_unit).
template <class Task>
io::RunFolder::Options map_folder_options(const MapRequest& o, const nlohmann::json& map,
                                          const std::vector<std::string>& unit_ids, size_t x_points,
                                          const Task& task) {
  const std::set<std::string> ids(unit_ids.begin(), unit_ids.end());
  const double duration = task.trial_duration;
  const long tests = cell_tests(o.cells);
  return {"--out",
          "robustness_search map",
          o.cells.arguments,
          {"map.json", "map.csv", "boundary.csv", kUnitFiles},
          o.cells.replace,
          nullptr,
          o.cells.resume,
          map,
          o.cells.controllers,
          [=](const std::string& id, const std::string& text) {
            check_map_unit(id, text, ids, x_points, tests, duration);
          }};
}

template <class Recipe>
int run_map(const MapRequest& given) {
  using Task = typename Recipe::Problem;
  MapRequest o = given;
  const std::vector<MapGroup> groups = map_groups(o.groups, &o.cells.controllers);
  const std::vector<GridAxis> axes = parse_grid_axes({o.x, o.y}, {"--x", "--y"});
  refuse_sets_of_axes(axes, o.cells.set);
  // One task: other plants refused; the memory of every file and result checked as they are read.
  const auto controllers = grid_controllers<Task>(o.cells, map_results_memory(o, axes));
  check_axes(controllers.front().learner.environment(), axes);
  if (!o.no_boundary) check_boundary_range(controllers, axes[0], o.boundary);
  const nlohmann::json map = map_header(groups, controllers, axes, o);
  const long units =
      static_cast<long>(controllers.size() * axes[1].values.size()) * (o.no_boundary ? 1 : 2);
  Progress shown("map", units, o.cells.quiet, "units");
  const run::Batch batch = map_batch(controllers, axes, o, shown);
  UnitStudy study(
      "robustness_search map", {o.cells.threads, o.cells.shard, o.cells.quiet},
      UnitFolder{o.cells.out, map_folder_options(o, map, batch.ids, axes[0].values.size(),
                                                 controllers.front().learner.task())});
  const run::BatchResult r = study.run(batch, &shown, 1, false);
  if (const std::optional<int> code = study.ended_here(r)) return *code;
  if (r.stopped) return study.interrupted(r, "units");
  write_map<Task>(*study.folder(), map, groups, axes, r, controllers.size(), o);
  study.finish(false);
  print_result(io::formatted("map: %zu groups, %zu controllers, %zu x %zu points in %s\n",
                             groups.size(), controllers.size(), axes[0].values.size(),
                             axes[1].values.size(), o.cells.out.c_str()));
  return 0;
}

}  // namespace rrl::study
