#pragma once
/// \file
/// The flags the search programs share (robustness_search's subcommands, a user's task program:
/// cli/task_program.h; the searches themselves are study/'s): the budget of an NLopt boundary
/// search, the flags of the searches that learn, --result, and the making of a search's
/// subcommand.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rrl/cli/learn_flags.h"
#include "rrl/cli/studies.h"
#include "rrl/study/search_result.h"

namespace rrl::cli {

/// A search as a subcommand with only its own flags: add_* functions add it to a program and
/// return what to run once the command line chose it.
struct Search {
  CLI::App* command;  ///< the subcommand, parsed() when chosen
  /// The search with the parsed flags, given the command line to record; the exit code.
  std::function<int(const std::vector<std::string>& command_line)> run;
};

void add_boundary_flags(CLI::App& command, SearchBudget& flags);
/// Refuses --global-evaluations above --max-evaluations, given or the default (`command` is the
/// subcommand that has them): the DIRECT-L phase is part of the budget in all, and would be cut
/// short without a word.
void check_budget(const CLI::App& command, const SearchBudget& flags);
/// The flags of a search that learns controllers (min-gamma, table1; study/search_result.h's
/// LearningSearch): the learning run (`unit` names one in the help), the boundary searches'
/// budget, --setting and --result FILE (also write the result there), --resume.
void add_learning_search_flags(CLI::App& command, LearningSearch& flags, const std::string& unit);
/// --shard K/N for a search whose units are independent (table1, max-param): needs --result,
/// next to which the shard's units are kept.
void add_search_shard_flag(CLI::App& command, LearningSearch& flags);
/// Refuses a --result that cannot take the result (io/output.h), before the work.
void check_result(const std::string& result);

/// The subcommand `name` of `app` with the flags add_flags(command, options) adds, running
/// run(command, options, command_line) once the command line chose it.
template <class Options, class AddFlags, class Run>
Search make_search(CLI::App& app, const std::string& name, const std::string& description,
                   AddFlags add_flags, Run run) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(name, description);
  add_flags(*command, *options);
  return {command, [=](const std::vector<std::string>& command_line) {
            return run(*command, *options, command_line);
          }};
}

}  // namespace rrl::cli
