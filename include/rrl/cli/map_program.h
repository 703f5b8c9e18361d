#pragma once
/// \file
/// The flags of the robustness map (study/map.h; docs/FORMATS.md#robustness-map), the
/// `map` subcommand of robustness_search:
///
///   robustness_search map --group NAME=DIR... --x NAME=LO:HI:N --y NAME=LO:HI:N
///       [--set NAME=VALUE]... (--tests N [--seed S] | [--theta0 RAD]) [--duration S]
///       [--no-boundary] BUDGET --out DIR [--replace | --resume] [--shard K/N] [--threads T]

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rrl/cli/grid_program.h"
#include "rrl/cli/search_flags.h"
#include "rrl/cli/studies.h"
#include "rrl/study/map.h"

namespace rrl::cli {

namespace internal {

// --no-boundary leaves the boundary's flags unused: the budget, and --theta0 when the points
// run --tests from random starts.
inline void refuse_unused_map_flags(const CLI::App& command, const MapRequest& o) {
  if (!o.no_boundary) return;
  for (const char* flag : {"--xtol", "--max-evaluations", "--global-evaluations"})
    if (command.count(flag) > 0)
      throw std::invalid_argument(std::string(flag) +
                                  " is not used with --no-boundary (it is the "
                                  "boundary searches' budget)");
  if (o.cells.tests > 0 && command.count("--theta0") > 0)
    throw std::invalid_argument(
        "--theta0 is not used with --no-boundary and --tests (the points "
        "start from --tests random states)");
}

template <class Recipes>
void add_map_flags(CLI::App& c, MapRequest& o) {
  c.add_option("--group", o.groups,
               "NAME=DIR: the controllers of a learning run's folder, one group (repeatable; "
               "groups of one task this program knows: " +
                   Recipes::names() + ")")
      ->required();
  c.add_option("--x", o.x,
               "first parameter NAME=LO:HI:N (or NAME=V1,V2,...): the map's x and "
               "the boundary's")
      ->required();
  c.add_option("--y", o.y, "second parameter NAME=LO:HI:N (or NAME=V1,V2,...)")->required();
  add_start_flags(c, o.cells, "point",
                  "initial angle [rad] of the trials without --tests and of the boundary "
                  "searches (default: the task's test angle)",
                  false);
  c.add_flag("--no-boundary", o.no_boundary, "no boundary searches, the map only");
  add_boundary_flags(c, o.boundary);
  add_unit_run_flags(c, o.cells);
}

}  // namespace internal

/// robustness_search map for the controller files of `Recipes` (a recipes::RecipeList).
template <class Recipes>
Search add_map(CLI::App& app) {
  return make_search<MapRequest>(
      app, "map",
      "where the controllers of each group succeed over two plant parameters, and their "
      "boundary by NLopt",
      internal::add_map_flags<Recipes>,
      [](const CLI::App& command, const MapRequest& given,
         const std::vector<std::string>& command_line) {
        internal::refuse_unused_map_flags(command, given);
        check_budget(command, given.boundary);
        MapRequest o = given;
        o.cells.arguments = command_line;
        std::vector<std::string> files;  // the first decides the task
        study::map_groups(o.groups, &files);
        return with_controller_task<Recipes>(files.front(), [&](auto recipe) {
          return study::run_map<typename decltype(recipe)::type>(o);
        });
      });
}

}  // namespace rrl::cli
