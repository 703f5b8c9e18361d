#pragma once
/// \file
/// The flags of `diagnose` (study/diagnose.h), for the controller files of any list of recipes
/// (the `diagnose` of a user's task program: cli/task_program.h):
///
///   diagnose --controller DIR/controller-K.json --out DIR2 [--trials N] [--seed S] [--slice N]
///            [--replace]

#include <CLI/CLI.hpp>

#include "rrl/cli/program.h"
#include "rrl/cli/studies.h"
#include "rrl/cli/validators.h"
#include "rrl/study/diagnose.h"

namespace rrl::cli {

/// diagnose's subcommand of `app`, for the controller files of `Recipes` (a recipes::RecipeList).
template <class Recipes>
CLI::App* add_diagnose(CLI::App& app, DiagnoseRequest& o) {
  CLI::App* c =
      app.add_subcommand("diagnose",
                         "why a controller does not learn: a slice of V and the greedy actions, "
                         "learning and greedy trials, hints");
  c->add_option(
       "--controller", o.controller,
       "controller file (controller-<k>.json) of a task this program knows: " + Recipes::names())
      ->required()
      ->check(non_empty());
  c->add_option("--out", o.out, "output folder (slice.csv, trials.csv, diagnosis.json)")
      ->required()
      ->check(non_empty());
  c->add_option("--trials", o.trials, "learning trials, and as many greedy ones (default 20)")
      ->check(whole_in(limits::kDiagnoseTrials));
  c->add_option("--seed", o.seed, "seed of the trials' initial states and noise (default 1)")
      ->check(seed());
  c->add_option("--slice", o.slice, "slice points per axis (default 61)")
      ->check(whole_in(limits::kSlicePoints));
  c->add_flag("--replace", o.replace, "replace an earlier run in the --out folder");
  return c;
}

}  // namespace rrl::cli
