#pragma once
/// \file
/// The flags of the evaluation grid (study/grid.h, docs/FORMATS.md#evaluation-grid) and the
/// evaluate_grid program:
///
///   evaluate_grid --controller FILE... --grid NAME=V1,V2|LO:HI:N... [--set NAME=VALUE]...
///       (--tests N [--seed S] | [--theta0 RAD]) [--duration S]
///       --out DIR [--replace | --resume] [--threads T] [--quiet]

#include <CLI/CLI.hpp>
#include <string>

#include "rrl/cli/assignments.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/cli/program.h"
#include "rrl/cli/studies.h"
#include "rrl/cli/validators.h"
#include "rrl/study/grid.h"

namespace rrl::cli {

/// The flags of the plant and the starts a grid and a map share: --set, --tests (a `point`'s
/// trials), --seed, --theta0 (`theta0_help`; excludes --tests, except where the map's boundary
/// searches also start there) and --duration.
inline void add_start_flags(CLI::App& app, GridRequest& o, const std::string& point,
                            const std::string& theta0_help, bool theta0_excludes_tests = true) {
  add_set_flag(app, o.set, "plant parameter NAME=VALUE held everywhere (repeatable)");
  auto* tests = app.add_option("--tests", o.tests,
                               "trials per controller and " + point +
                                   " from the task's random initial states (default: one from "
                                   "rest at --theta0)")
                    ->check(whole_in(limits::kTests));
  app.add_option("--seed", o.seed, "seed of the starts drawn by --tests")
      ->check(seed())
      ->needs(tests);
  auto* theta0 =
      app.add_option("--theta0", o.theta0, theta0_help)->check(number_in(limits::kStartAngle));
  if (theta0_excludes_tests) theta0->excludes(tests);
  app.add_option("--duration", o.duration, "trial length [s] (default: the task's)")
      ->check(positive_number());
}

/// The flags of a run folder of units: --out, --replace, --resume, --shard, --threads, --quiet.
inline void add_unit_run_flags(CLI::App& app, GridRequest& o) {
  app.add_option("--out", o.out, "results folder (created; must not hold an earlier run)")
      ->required()
      ->check(non_empty());
  auto* replace = app.add_flag("--replace", o.replace, "replace the earlier run in --out");
  app.add_flag("--resume", o.resume,
               "go on from the units an earlier, interrupted run of the same command kept in "
               "--out (docs/CLUSTER.md#resume)")
      ->excludes(replace);
  add_shard_flag(app, o.shard);
  add_thread_flag(app, o.threads);
  app.add_flag("--quiet", o.quiet, "no progress lines");
}

/// The grid's flags, for the controller files of `Recipes` (a recipes::RecipeList).
template <class Recipes>
void add_grid_options(CLI::App& app, GridRequest& o) {
  app.add_option("--controller", o.controllers,
                 "controller files, of one task this program knows: " + Recipes::names())
      ->required()
      ->check(non_empty());
  app.add_option("--grid", o.grid,
                 "plant parameter NAME=V1,V2,... or NAME=LO:HI:N (repeatable: every "
                 "combination)");
  add_start_flags(app, o, "condition", "initial angle [rad] (default: the task's test angle)");
  add_unit_run_flags(app, o);
}

/// The whole evaluate_grid program, as a main.
template <class Recipes>
int grid_main(int argc, char** argv, const std::string& program = "evaluate_grid") {
  CLI::App app{"Evaluate saved controllers over a grid of plant conditions", program};
  GridRequest o;
  add_grid_options<Recipes>(app, o);
  o.arguments = arguments(argc, argv);
  return run(app, o.arguments, [&] { return study::run_grid<Recipes>(o); });
}

}  // namespace rrl::cli
