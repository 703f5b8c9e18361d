#pragma once
/// \file
/// The robustness map's request and files (study/map.h has the study and its units):
/// what the units' results add up to per group: map.json, map.csv, boundary.csv.

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/io/format.h"
#include "rrl/study/grid.h"
#include "rrl/study/search_result.h"

namespace rrl::study {

struct MapRequest {
  std::vector<std::string> groups;  ///< NAME=DIR
  std::string x, y;                 ///< the two axes, as --grid takes them
  GridRequest cells;                ///< --set, --tests, --seed, --theta0, --duration, --out, ...
  SearchBudget boundary;
  bool no_boundary = false;
};

/// map.json's format (docs/FORMATS.md#robustness-map).
inline constexpr const char* kMapFormat = "rrl-robustness-map";
inline constexpr int kMapVersion = 1;

struct MapGroup {
  std::string name, folder;
  std::vector<int> controllers;  // indices into the controllers of all groups
};

// The start of the boundary searches: --theta0, else the task's test angle.
template <class Task>
double boundary_theta0(const Task& task, const GridRequest& o) {
  return std::isnan(o.theta0) ? task.test_angle : o.theta0;
}

// Per group and (x, y): the success rate over controllers × starts, mean and spread of t_up.
inline nlohmann::json map_points(const std::vector<MapGroup>& groups,
                                 const std::vector<nlohmann::json>& cells, long conditions,
                                 const std::vector<std::vector<double>>& values) {
  nlohmann::json points = nlohmann::json::array();
  for (size_t g = 0; g < groups.size(); ++g)
    for (long c = 0; c < conditions; ++c) {
      long successes = 0, tests = 0;
      std::vector<double> t_up;
      for (int k : groups[g].controllers) {
        const nlohmann::json& cell = cells[k * conditions + c];
        successes += cell["successes"].get<long>();
        tests += cell["tests"].get<long>();
        for (double t : cell["t_up"]) t_up.push_back(t);
      }
      double mean = 0, var = 0;
      for (double t : t_up) mean += t / t_up.size();
      for (double t : t_up) var += (t - mean) * (t - mean) / t_up.size();
      points.push_back({{"group", g},
                        {"x", values[c][0]},
                        {"y", values[c][1]},
                        {"successes", successes},
                        {"tests", tests},
                        {"success_rate", static_cast<double>(successes) / tests},
                        {"mean_t_up", mean},
                        {"sd_t_up", std::sqrt(var)}});
    }
  return points;
}

// Per group and y: the boundary's mean and range over the controllers that pass at their
// nominal x (those that fail there are counted, not averaged).
inline nlohmann::json map_curves(const std::vector<MapGroup>& groups,
                                 const std::vector<nlohmann::json>& boundaries,
                                 const std::vector<double>& ys) {
  nlohmann::json curves = nlohmann::json::array();
  const size_t ny = ys.size();
  for (size_t g = 0; g < groups.size(); ++g)
    for (size_t j = 0; j < ny; ++j) {
      nlohmann::json per = nlohmann::json::array();
      double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
      int passing = 0, failing = 0;
      for (int k : groups[g].controllers) {
        const nlohmann::json& b = boundaries[k * ny + j];
        per.push_back(b["value"]);
        if (!b["found"].get<bool>()) {
          ++failing;
          continue;
        }
        const double v = b["value"].get<double>();
        sum += v, lo = std::min(lo, v), hi = std::max(hi, v), ++passing;
      }
      const auto number = [&](double v) {
        return passing ? nlohmann::json(v) : nlohmann::json(nullptr);
      };
      curves.push_back({{"group", g},
                        {"y", ys[j]},
                        {"mean", number(sum / std::max(1, passing))},
                        {"min", number(lo)},
                        {"max", number(hi)},
                        {"failing_at_nominal", failing},
                        {"values", per}});
    }
  return curves;
}

inline std::string map_csv(const nlohmann::json& points) {
  std::string csv = "group,x,y,successes,tests,success_rate,mean_t_up,sd_t_up\n";
  for (const nlohmann::json& p : points)
    csv += std::to_string(p["group"].get<int>()) + "," + io::format_double(p["x"].get<double>()) +
           "," + io::format_double(p["y"].get<double>()) + "," +
           std::to_string(p["successes"].get<long>()) + "," +
           std::to_string(p["tests"].get<long>()) + "," +
           io::format_double(p["success_rate"].get<double>()) + "," +
           io::format_double(p["mean_t_up"].get<double>()) + "," +
           io::format_double(p["sd_t_up"].get<double>()) + "\n";
  return csv;
}

inline std::string boundary_csv(const nlohmann::json& curves) {
  std::string csv = "group,y,mean,min,max,failing_at_nominal\n";
  const auto cell = [](const nlohmann::json& v) {
    return v.is_null() ? std::string("nan") : io::format_double(v.get<double>());
  };
  for (const nlohmann::json& c : curves)
    csv += std::to_string(c["group"].get<int>()) + "," + io::format_double(c["y"].get<double>()) +
           "," + cell(c["mean"]) + "," + cell(c["min"]) + "," + cell(c["max"]) + "," +
           std::to_string(c["failing_at_nominal"].get<int>()) + "\n";
  return csv;
}

// map.json without its results: what was asked (the study, with the provenance added later).
template <class Task>
nlohmann::json map_header(const std::vector<MapGroup>& groups,
                          const std::vector<GridController<Task>>& controllers,
                          const std::vector<GridAxis>& axes, const MapRequest& o) {
  nlohmann::json grid = grid_header(controllers, axes, o.cells);  // controllers, starts, ...
  nlohmann::json gs = nlohmann::json::array();
  for (const MapGroup& g : groups)
    gs.push_back({{"name", g.name}, {"folder", g.folder}, {"controllers", g.controllers}});
  const auto& nominal = controllers.front().learner.environment();
  nlohmann::json j = {{"format", kMapFormat},
                      {"version", kMapVersion},
                      {"task", grid["task"]},
                      {"groups", gs},
                      {"controllers", grid["controllers"]},
                      {"starts", grid["starts"]},
                      {"duration", grid["duration"]},
                      {"success_time", grid["success_time"]}};
  for (int i : {0, 1}) {
    nlohmann::json& axis = j[i == 0 ? "x" : "y"];
    axis = axis_json<typename Task::Plant>(axes[i].name, axes[i].values);
    axis["nominal"] = plant::get_parameter(nominal, axes[i].name);
  }
  j["boundary"] = nullptr;
  if (!o.no_boundary) {
    j["boundary"] = {{"theta0", boundary_theta0(controllers.front().learner.task(), o.cells)},
                     {"method", "nlopt-direct-l"}};
    add_budget(j["boundary"], o.boundary);
  }
  return j;
}

}  // namespace rrl::study
