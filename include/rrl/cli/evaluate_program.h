#pragma once
/// \file
/// The flags of the evaluate program (study/evaluate.h) for the controller files of any list of
/// recipes (the shipped `evaluate`, and the `evaluate` of a user's task program:
/// cli/task_program.h):
///
///   evaluate --controller FILE [--set NAME=VALUE]... [--theta0 RAD] [--duration S] [--trace F.csv]
///       [--linearize]
///   evaluate --controller FILE [--set NAME=VALUE]... --tests N [--seed S] [--duration S]

#include <CLI/CLI.hpp>
#include <string>

#include "rrl/cli/assignments.h"
#include "rrl/cli/program.h"
#include "rrl/cli/studies.h"
#include "rrl/cli/validators.h"
#include "rrl/study/evaluate.h"

namespace rrl::cli {

/// evaluate's flags, for the controller files of `Recipes` (a recipes::RecipeList).
template <class Recipes>
void add_evaluate_options(CLI::App& app, EvaluateRequest& o) {
  app.add_option(
         "--controller", o.controller,
         "controller file (controller-<k>.json) of a task this program knows: " + Recipes::names())
      ->required()
      ->check(non_empty());
  add_set_flag(app, o.set);
  app.add_option("--theta0", o.theta0, "initial angle [rad] (default: the task's test angle)")
      ->check(number_in(limits::kStartAngle));
  app.add_option("--duration", o.duration, "trial length [s] (default: the task's)")
      ->check(positive_number());
  app.add_option("--trace", o.trace, "write t, the state and u of every step to this CSV")
      ->check(non_empty());
  auto* tests = app.add_option("--tests", o.tests,
                               "run this many trials from the task's random initial states and "
                               "report the success rate")
                    ->check(whole_in(limits::kTests));
  app.add_option("--seed", o.seed, "seed of the initial states drawn by --tests")
      ->check(seed())
      ->needs(tests);
  app.add_flag("--linearize", o.linearize,
               "also report the greedy closed loop's Jacobian and poles at the start state");
  tests->excludes("--theta0")->excludes("--trace")->excludes("--linearize");
}

/// The whole evaluate program, as a main.
template <class Recipes>
int evaluate_main(int argc, char** argv, const std::string& program = "evaluate") {
  CLI::App app{"Run a saved controller greedily and report t_up", program};
  EvaluateRequest o;
  add_evaluate_options<Recipes>(app, o);
  o.arguments = arguments(argc, argv);
  return run(app, o.arguments, [&] { return run_evaluate<Recipes>(o); });
}

}  // namespace rrl::cli
