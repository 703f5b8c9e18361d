#pragma once
/// \file
/// The max-param and min-param subcommands (robustness_search's, and a user's task program's:
/// cli/task_program.h) for the controller files of any list of recipes: how far a plant
/// parameter can move from the saved controller's value (the nominal, --set applied) before the
/// controller first fails (t_up <= the task's success time in a greedy trial from θ(0)): the
/// largest value up to --upper (default 10 times the nominal), or the smallest down to --lower
/// (default a tenth of it). The nominal is tested first; a controller that fails there is
/// reported as such ("status": "fails_at_nominal", no value). With --grid-step also a scan of
/// the same ladder for comparison (include/rrl/search/from_nominal.h).

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/cli/assignments.h"
#include "rrl/cli/controller_file.h"
#include "rrl/cli/format.h"
#include "rrl/cli/search_flags.h"
#include "rrl/cli/stop.h"
#include "rrl/cli/validators.h"
#include "rrl/io/settings.h"
#include "rrl/search/robustness.h"

namespace rrl::cli {
namespace internal {

using nlohmann::json;

struct ParamOptions {
  search::Direction direction = search::Direction::kLargest;
  std::string controller, param;
  double theta0 = std::nan("");
  std::vector<std::string> set;
  double bound = std::nan(""), grid_step = 0.0;  // bound: --upper (max) or --lower (min)
  BoundaryFlags boundary;
  bool quiet = false;  // accepted: the search prints no progress
};

inline bool largest(const ParamOptions& o) { return o.direction == search::Direction::kLargest; }

// The search's options: the range from the nominal to the bound (checked as values of the
// parameter), the budget.
template <class Learner>
search::BoundarySearchOptions search_range(Learner& controller, const ParamOptions& o) {
  search::BoundarySearchOptions s = boundary_options(o.boundary);
  search::set_range_from_nominal(controller.environment(), o.param, o.direction, o.bound,
                                 largest(o) ? "--upper" : "--lower", &s);
  if (o.grid_step > 0) {  // a grid too fine is bad input: say so before the search runs
    try {
      search::grid_points(s.lower, s.upper, o.grid_step);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--grid-step: ") + e.what());
    }
  }
  return s;
}

template <class Recipe>
int param_search(const json& file, const ParamOptions& o,
                 const std::vector<std::string>& command_line) {
  auto controller = io::controller_from_json<typename Recipe::Problem>(file, o.controller);
  apply_sets(controller.environment(), o.set);
  const double theta0 = std::isnan(o.theta0) ? controller.task().test_angle : o.theta0;
  const search::BoundarySearchOptions s = search_range(controller, o);
  install_stop_handlers();
  const auto r = search::parameter_search(controller, o.param, theta0, o.direction, s);
  json out = {{"format", largest(o) ? "rrl-max-param" : "rrl-min-param"},
              {"version", largest(o) ? kMaxParamVersion : kMinParamVersion},
              {"controller", o.controller},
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
    const auto g = search::parameter_grid(controller, o.param, theta0, r.bound, o.grid_step,
                                          s.stop);
    out["grid"] = nominal_json(g);
    out["grid"]["step"] = o.grid_step;
    out["interrupted"] = g.interrupted;
  }
  return finish_search("", out, -1, command_line);
}

template <class Recipes>
void add_param_flags(CLI::App& c, ParamOptions& o) {
  c.add_option("--controller", o.controller,
               "controller file of a task this program knows: " + Recipes::names())
      ->required()
      ->check(cli::non_empty());
  c.add_option("--param", o.param, "plant parameter to search")->required();
  c.add_option("--theta0", o.theta0, "initial angle [rad] (default: the task's test angle)")
      ->check(cli::number_in(-100.0, 100.0));
  cli::add_set_flag(c, o.set,
                    "plant parameter NAME=VALUE held during the search (repeatable); setting "
                    "--param moves the nominal value the search starts from");
  if (largest(o))
    c.add_option("--upper", o.bound, "largest value searched (default: 10 times the nominal)")
        ->check(cli::finite_number());
  else
    c.add_option("--lower", o.bound, "smallest value searched (default: the nominal / 10)")
        ->check(cli::finite_number());
  add_boundary_flags(c, o.boundary);
  c.add_option("--grid-step", o.grid_step, "also scan the values from the nominal in this step")
      ->check(cli::positive_number());
  c.add_flag("--quiet", o.quiet, "no progress lines (this search prints none)");
}

template <class Recipes>
Search add_param_search(CLI::App& app, search::Direction direction) {
  const bool max = direction == search::Direction::kLargest;
  return make_search<ParamOptions>(
      app, max ? "max-param" : "min-param",
      max ? "the largest value of a plant parameter up to which a saved controller copes, from "
            "its nominal value"
          : "the smallest value of a plant parameter down to which a saved controller copes, "
            "from its nominal value",
      [direction](CLI::App& c, ParamOptions& o) {
        o.direction = direction;
        add_param_flags<Recipes>(c, o);
      },
      [](const CLI::App&, const ParamOptions& o, const std::vector<std::string>& command_line) {
        return with_controller_file<Recipes>(o.controller, [&](auto recipe, const json& file) {
          return param_search<typename decltype(recipe)::type>(file, o, command_line);
        });
      });
}

}  // namespace internal

/// max-param for the controller files of `Recipes` (a cli::RecipeList).
template <class Recipes>
Search add_max_param(CLI::App& app) {
  return internal::add_param_search<Recipes>(app, search::Direction::kLargest);
}
/// min-param likewise.
template <class Recipes>
Search add_min_param(CLI::App& app) {
  return internal::add_param_search<Recipes>(app, search::Direction::kSmallest);
}

}  // namespace rrl::cli
