#pragma once
// robustness_search's search of the pendulum's Table 1, a subcommand with only its own flags;
// max-param, min-param and min-gamma, for any task, are the library's (rrl/cli/).

#include <CLI/CLI.hpp>

#include "rrl/cli/search_flags.h"

namespace rrl::programs {

using cli::Search;

/// table1: Table 1, the heaviest pendulum for each γ (search_table1.cc).
Search add_table1(CLI::App& app);

}  // namespace rrl::programs
