#pragma once
// robustness_search's searches, one subcommand each with only its own flags: each add_* adds
// its subcommand to the program and returns what to run once the command line chose it.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace rrl::programs {

struct Search {
  CLI::App* command;  ///< the subcommand, parsed() when chosen
  /// The search with the parsed flags, given the command line to record; the exit code.
  std::function<int(const std::vector<std::string>& command_line)> run;
};

/// max-param: the largest plant parameter a saved controller copes with, from its nominal
/// value (search_max_param.cc).
Search add_max_param(CLI::App& app);
/// min-param: the smallest likewise (search_max_param.cc).
Search add_min_param(CLI::App& app);
/// min-gamma: the smallest γ a scheme still learns with (search_min_gamma.cc).
Search add_min_gamma(CLI::App& app);
/// table1: Table 1, the heaviest pendulum for each γ (search_table1.cc).
Search add_table1(CLI::App& app);

}  // namespace rrl::programs
