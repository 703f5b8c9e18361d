#pragma once
/// \file
/// The whole command line for a task of one's own, in one line of main:
///
///     int main(int argc, char** argv) {
///       return rrl::cli::task_main<MyRecipe>(argc, argv, "my_task", "what it is");
///     }
///
/// gives a program with the subcommands of the shipped programs, for MyRecipe's problem:
///   learn       learn K controllers of one scheme (pendulum_swingup's flags: --scheme, --gamma,
///               --trials, --controllers, --seed, --threads, --set, --setting, --input-gain,
///               --out, ...; cli/learn_program.h)
///   evaluate    run a saved controller greedily, or --tests N random starts
///               (evaluate's flags; cli/evaluate_program.h)
///   grid        saved controllers over a grid of plant conditions and starts
///               (evaluate_grid's flags; cli/grid_program.h)
///   max-param   the largest plant parameter a controller copes with, from the nominal
///   min-param   the smallest (robustness_search's; cli/parameter_search.h)
///   map         a robustness map of groups of controllers over two plant parameters
///               (robustness_search's; cli/map_program.h)
///   min-gamma   the smallest γ a robust scheme still learns with, for a problem with a γ
///               (robustness_search's; cli/min_gamma_search.h)
///   robust-rule γ* of the plant linearised at its goal, the rule's γ and w_max, hints
///               (cli/robust_rule_program.h)
///   diagnose    why a saved controller does not learn: a slice of V and the greedy actions,
///               learning and greedy trials, hints (cli/diagnose_program.h)
/// The recipe is checked (recipes/concept.h): without printed_gamma and --gamma, a robust scheme
/// learns with the rule's γ (problem/linear_game.h). Exit codes and errors as every rrl program
/// (cli/program.h).

#include <string>
#include <vector>

#include "rrl/cli/diagnose_program.h"
#include "rrl/cli/evaluate_program.h"
#include "rrl/cli/grid_program.h"
#include "rrl/cli/learn_program.h"
#include "rrl/cli/map_program.h"
#include "rrl/cli/min_gamma_search.h"
#include "rrl/cli/parameter_search.h"
#include "rrl/cli/program.h"
#include "rrl/cli/robust_rule_program.h"
#include "rrl/cli/studies.h"
#include "rrl/recipes/concept.h"
#include "rrl/recipes/recipe_list.h"

namespace rrl::cli {

/// The schemes a task program offers by default: all four of section 4.2.
inline std::vector<std::string> all_schemes() { return {"adc", "ac", "vg-robust", "vg-standard"}; }

/// The robust ones of `schemes` (robust-rule's --scheme); all four when none is robust.
inline std::vector<std::string> robust_schemes(const std::vector<std::string>& schemes) {
  std::vector<std::string> robust;
  for (const std::string& s : schemes)
    if (learn::is_robust(learn::parse_scheme(s))) robust.push_back(s);
  return robust.empty() ? all_schemes() : robust;
}

/// The program of the file comment, as a main; `schemes` are those `learn` offers.
template <class Recipe>
int task_main(int argc, char** argv, const std::string& program, const std::string& description,
              const std::vector<std::string>& schemes = all_schemes()) {
  static_assert(recipes::check_recipe<Recipe>());
  using Recipes = recipes::RecipeList<Recipe>;
  CLI::App app{description, program};
  app.require_subcommand(1);
  SwingUpOptions learn;
  CLI::App* learn_command = app.add_subcommand("learn", "learn controllers of one scheme");
  add_swing_up_options(
      *learn_command, learn, schemes,
      recipes::has_printed_gamma<Recipe> ? "the recipe's" : "none: give it for a robust scheme",
      w_max_help<typename Recipe::Problem>());
  EvaluateRequest evaluate;
  CLI::App* evaluate_command = app.add_subcommand(
      "evaluate", "run a saved controller greedily and report t_up (or --tests N starts)");
  add_evaluate_options<Recipes>(*evaluate_command, evaluate);
  GridRequest grid;
  CLI::App* grid_command =
      app.add_subcommand("grid", "saved controllers over a grid of plant conditions and starts");
  add_grid_options<Recipes>(*grid_command, grid);
  RobustRuleOptions rule;
  CLI::App* rule_command = add_robust_rule(app, rule, robust_schemes(schemes));
  DiagnoseRequest diagnose;
  CLI::App* diagnose_command = add_diagnose<Recipes>(app, diagnose);
  std::vector<Search> searches = {add_max_param<Recipes>(app), add_min_param<Recipes>(app),
                                  add_map<Recipes>(app)};
  if constexpr (Recipe::Problem::kHasGamma) searches.push_back(add_min_gamma<Recipe>(app));
  const std::vector<std::string> command_line = arguments(argc, argv);
  return run(app, command_line, [&] {
    if (learn_command->parsed()) {
      learn.arguments = command_line;
      return study::run_swing_up<Recipe>(program, swing_up_request(learn), study::NoExtraFiles{});
    }
    if (evaluate_command->parsed()) {
      evaluate.arguments = command_line;
      return study::run_evaluate<Recipes>(evaluate);
    }
    if (grid_command->parsed()) {
      grid.arguments = command_line;
      return study::run_grid<Recipes>(grid);
    }
    if (rule_command->parsed()) {
      rule.arguments = command_line;
      return run_robust_rule<Recipe>(rule);
    }
    if (diagnose_command->parsed()) {
      diagnose.arguments = command_line;
      return study::run_diagnose<Recipes>(diagnose);
    }
    for (const Search& s : searches)
      if (s.command->parsed()) return s.run(command_line);
    return kBadInput;  // unreachable: a subcommand is required
  });
}

}  // namespace rrl::cli
