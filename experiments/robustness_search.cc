// robustness_search: the NLopt searches around the learners (sections 4.2.1 and 4.2.3), one
// subcommand each, and each takes only its own flags (--help of a subcommand lists them):
//
//   robustness_search max-param --controller FILE --param NAME [--theta0 RAD]
//       [--set NAME=VALUE]... [--upper U] [--grid-step S] BUDGET
//   robustness_search min-param (as max-param, with [--lower L] instead of [--upper U])
//   robustness_search min-gamma [--scheme adc|vg-robust] [--method nlopt|sweep|both]
//       [--required R] [--gamma-lo G] [--gamma-hi G] [--set NAME=VALUE]... LEARNING
//   robustness_search table1 LEARNING
//   robustness_search map --group NAME=DIR... --x NAME=LO:HI:N --y NAME=LO:HI:N
//       (--tests N [--seed S] | [--theta0 RAD]) BUDGET --out DIR (rrl/cli/map_program.h)
// BUDGET: [--xtol T] [--max-evaluations N] [--global-evaluations N]; LEARNING: [--controllers K]
// [--trials N] [--seed S] [--threads J] [--quiet] [--setting NAME=VALUE]... [--result FILE]
// BUDGET (the sweep of min-gamma --method sweep takes no BUDGET and no --gamma-hi).
//
// `robustness_search --search NAME ...`, the old form, runs as `robustness_search NAME ...`.
// Each prints one JSON object on stdout (docs/FORMATS.md#search-results), with the command line
// as given in its provenance.

#include "rrl/cli/map_program.h"
#include "rrl/cli/min_gamma_search.h"
#include "rrl/cli/parameter_search.h"
#include "rrl/cli/program.h"
#include "rrl/cli/subcommand_alias.h"
#include "rrl/recipes/paper.h"
#include "searches.h"

int main(int argc, char** argv) {
  CLI::App app{"NLopt robustness searches around the learners", "robustness_search"};
  app.require_subcommand(1);
  using Recipes = rrl::recipes::PaperSwingUpRecipes;
  const std::vector<rrl::cli::Search> searches = {
      rrl::cli::add_max_param<Recipes>(app), rrl::cli::add_min_param<Recipes>(app),
      rrl::cli::add_min_gamma<rrl::recipes::PendulumSwingUpRecipe>(app),
      rrl::programs::add_table1(app), rrl::cli::add_map<Recipes>(app)};
  std::vector<std::string> names;
  for (const auto& s : searches) names.push_back(s.command->get_name());
  rrl::cli::add_subcommand_alias(app, "--search", names);
  const std::vector<std::string> command_line = rrl::cli::arguments(argc, argv);  // as given
  const auto args = rrl::cli::option_as_subcommand(command_line, "--search", names);
  return rrl::cli::run(app, args, [&] {
    for (const auto& s : searches)
      if (s.command->parsed()) return s.run(command_line);
    return rrl::study::kBadInput;  // unreachable: a subcommand is required
  });
}
