// robustness_search max-param: the largest value of a plant parameter in [L, U] (default: the
// controller's value to 10 times it) at which a saved controller still succeeds (t_up > the
// task's success time in a greedy trial) from θ(0); with --grid-step also a grid scan of the
// same controller for comparison. Pendulum and cart-pole controllers alike.

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "recipes.h"
#include "rrl/cli/assignments.h"
#include "rrl/cli/stop.h"
#include "rrl/cli/validators.h"
#include "rrl/io/settings.h"
#include "rrl/search/robustness.h"
#include "search_common.h"
#include "searches.h"

namespace rrl::programs {
namespace {

using nlohmann::json;

struct MaxParamOptions {
  std::string controller, param;
  double theta0 = std::nan("");
  std::vector<std::string> set;
  double lower = std::nan(""), upper = std::nan(""), grid_step = 0.0;
  BoundaryFlags boundary;
  bool quiet = false;  // accepted: the search prints no progress
};

// The search's options: --lower and --upper (checked as values of the parameter), the budget.
template <class Learner>
search::BoundarySearchOptions search_range(Learner& controller, const MaxParamOptions& o) {
  const double nominal = plant::get_parameter(controller.environment(), o.param);
  search::BoundarySearchOptions s = boundary_options(o.boundary);
  s.lower = std::isnan(o.lower) ? nominal : o.lower;
  s.upper = std::isnan(o.upper) ? 10 * nominal : o.upper;
  if (!(s.upper > s.lower)) throw std::invalid_argument("--upper must be > --lower");
  plant::set_parameter(controller.environment(), o.param, s.lower);  // the range must be admissible
  plant::set_parameter(controller.environment(), o.param, s.upper);
  plant::set_parameter(controller.environment(), o.param, nominal);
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
int max_param(const json& file, const MaxParamOptions& o,
              const std::vector<std::string>& command_line) {
  auto controller = io::controller_from_json<typename Recipe::Problem>(file, o.controller);
  cli::apply_sets(controller.environment(), o.set);
  const double theta0 = std::isnan(o.theta0) ? controller.task().test_angle : o.theta0;
  const search::BoundarySearchOptions s = search_range(controller, o);
  cli::install_stop_handlers();
  const auto r = search::max_parameter(controller, o.param, theta0, s);
  json out = {{"format", "rrl-max-param"},
              {"version", kSearchResultVersion},
              {"controller", o.controller},
              {"task", Recipe::Problem::kName},
              {"settings", io::to_json(controller.settings())},
              {"param", o.param},
              {"value", r.found ? json(r.value) : json(nullptr)},
              {"found", r.found},
              {"evaluations", r.evaluations},
              {"method", "nlopt-direct-l"},
              {"lower", s.lower},
              {"upper", s.upper},
              {"theta0", theta0},
              {"parameters", io::parameters_to_json(controller.environment())},
              {"interrupted", r.interrupted}};
  add_budget(out, o.boundary);
  if (o.grid_step > 0 && !r.interrupted) {
    const auto g = search::max_parameter_grid(controller, o.param, theta0, s.lower, s.upper,
                                              o.grid_step, s.stop);
    out["grid"] = {{"step", o.grid_step},
                   {"value", g.found ? json(g.value) : json(nullptr)},
                   {"evaluations", g.evaluations}};
    out["interrupted"] = g.interrupted;
  }
  return finish_search("", out, -1, command_line);
}

void add_flags(CLI::App& c, MaxParamOptions& o) {
  c.add_option("--controller", o.controller,
               "controller file of a task this program knows: " + ControllerRecipes::names())
      ->required()
      ->check(cli::non_empty());
  c.add_option("--param", o.param, "plant parameter to search")->required();
  c.add_option("--theta0", o.theta0, "initial angle [rad] (default: the task's test angle)")
      ->check(cli::number_in(-100.0, 100.0));
  cli::add_set_flag(c, o.set, "plant parameter NAME=VALUE held during the search (repeatable)");
  c.add_option("--lower", o.lower, "smallest value searched (default: the controller's)")
      ->check(cli::finite_number());
  c.add_option("--upper", o.upper, "largest value searched (default: 10 times the controller's)")
      ->check(cli::finite_number());
  add_boundary_flags(c, o.boundary);
  c.add_option("--grid-step", o.grid_step, "also scan a grid with this step")
      ->check(cli::positive_number());
  c.add_flag("--quiet", o.quiet, "no progress lines (this search prints none)");
}

}  // namespace

Search add_max_param(CLI::App& app) {
  return make_search<MaxParamOptions>(
      app, "max-param", "the largest value of a plant parameter a saved controller copes with",
      add_flags,
      [](const CLI::App&, const MaxParamOptions& o, const std::vector<std::string>& command_line) {
        return with_controller_file(o.controller, [&](auto recipe, const json& file) {
          return max_param<typename decltype(recipe)::type>(file, o, command_line);
        });
      });
}

}  // namespace rrl::programs
