#pragma once
/// \file
/// The flags of the max-param and min-param subcommands (study/parameter_search.h), of
/// robustness_search and of a user's task program (cli/task_program.h), for the controller
/// files of any list of recipes.

#include <CLI/CLI.hpp>
#include <string>

#include "rrl/cli/assignments.h"
#include "rrl/cli/search_flags.h"
#include "rrl/cli/studies.h"
#include "rrl/cli/validators.h"
#include "rrl/study/parameter_search.h"

namespace rrl::cli {
namespace internal {

template <class Recipes>
void add_param_flags(CLI::App& c, ParamRequest& o) {
  c.add_option("--controller", o.controllers,
               "controller files (several: one result line each), of one task this program "
               "knows: " +
                   Recipes::names())
      ->required()
      ->check(cli::non_empty());
  c.add_option("--param", o.param, "plant parameter to search")->required();
  c.add_option("--theta0", o.theta0, "initial angle [rad] (default: the task's test angle)")
      ->check(number_in(limits::kStartAngle));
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
  add_thread_flag(c, o.files.learn.threads);
  c.add_option("--result", o.files.result,
               "also write the result lines to this file (a regular file or none)")
      ->check(cli::non_empty());
  c.add_flag("--resume", o.files.resume,
             "go on from the searches an earlier, interrupted run of the same command kept in "
             "RESULT.units (docs/CLUSTER.md#resume)")
      ->needs("--result");
  add_search_shard_flag(c, o.files);
}

template <class Recipes>
Search add_param_search(CLI::App& app, search::Direction direction) {
  const bool max = direction == search::Direction::kLargest;
  return make_search<ParamRequest>(
      app, max ? "max-param" : "min-param",
      max ? "the largest value of a plant parameter up to which a saved controller copes, from "
            "its nominal value"
          : "the smallest value of a plant parameter down to which a saved controller copes, "
            "from its nominal value",
      [direction](CLI::App& c, ParamRequest& o) {
        o.direction = direction;
        add_param_flags<Recipes>(c, o);
      },
      [](const CLI::App& command, const ParamRequest& o,
         const std::vector<std::string>& command_line) {
        check_budget(command, o.boundary);
        check_result(o.files.result);
        return with_controller_task<Recipes>(o.controllers.front(), [&](auto recipe) {
          return study::param_searches<typename decltype(recipe)::type>(o, command_line);
        });
      });
}

}  // namespace internal

/// max-param for the controller files of `Recipes` (a recipes::RecipeList).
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
