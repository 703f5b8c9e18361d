#pragma once
/// \file
/// A swing-up learning program for any recipe (recipes/concept.h), as pendulum_swingup and
/// cartpole_swingup are built and as the `learn` of a user's task program (cli/task_program.h)
/// is: the flags of cli/swing_up_options.h mapped onto the learning study of study/learning.h.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rrl/cli/program.h"
#include "rrl/cli/studies.h"
#include "rrl/cli/swing_up_options.h"
#include "rrl/study/learning.h"

namespace rrl::cli {

/// The whole learning program of `Recipe`, as a main: `program` names it in messages and files,
/// `schemes` are those it offers (the recipe's problem decides which make sense),
/// `extra(kept, folder)` writes the task's own files. The exit codes of study/ending.h.
template <class Recipe, class Extra = study::NoExtraFiles>
int learn_main(int argc, char** argv, const std::string& program, const std::string& description,
               const std::vector<std::string>& schemes, const Extra& extra = {}) {
  CLI::App app{description, program};
  SwingUpOptions o;
  add_swing_up_options(
      app, o, schemes,
      recipes::has_printed_gamma<Recipe> ? "the paper's" : "none: give it for a robust scheme",
      w_max_help<typename Recipe::Problem>());
  o.arguments = arguments(argc, argv);
  return run(app, o.arguments,
             [&] { return study::run_swing_up<Recipe>(program, swing_up_request(o), extra); });
}

}  // namespace rrl::cli
