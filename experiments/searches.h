#pragma once
// robustness_search's searches of the pendulum's studies (min-gamma, table1), one subcommand
// each with only its own flags; max-param and min-param, for any task, are the library's
// (rrl/cli/parameter_search.h).

#include <CLI/CLI.hpp>

#include "rrl/cli/search_flags.h"

namespace rrl::programs {

using cli::Search;

/// min-gamma: the smallest γ a scheme still learns with (search_min_gamma.cc).
Search add_min_gamma(CLI::App& app);
/// table1: Table 1, the heaviest pendulum for each γ (search_table1.cc).
Search add_table1(CLI::App& app);

}  // namespace rrl::programs
