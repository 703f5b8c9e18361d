#pragma once
/// \file
/// What the search programs share (robustness_search's subcommands, a user's task program:
/// cli/task_program.h): the budget and resolution of an NLopt boundary
// search (flags and options), the flags of the searches that learn, --result, a search result
// as JSON, the end of a search (stdout, the result file, exit 130 when interrupted), and the
// making of a search's subcommand.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "rrl/cli/learn_flags.h"
#include "rrl/search/boundary.h"
#include "rrl/search/from_nominal.h"

namespace rrl::cli {

/// A search as a subcommand with only its own flags: add_* functions add it to a program and
/// return what to run once the command line chose it.
struct Search {
  CLI::App* command;  ///< the subcommand, parsed() when chosen
  /// The search with the parsed flags, given the command line to record; the exit code.
  std::function<int(const std::vector<std::string>& command_line)> run;
};

/// --xtol, --max-evaluations, --global-evaluations.
struct BoundaryFlags {
  double xtol = 0.01;
  int max_evaluations = 60;
  int global_evaluations = 20;
};
void add_boundary_flags(CLI::App& command, BoundaryFlags& flags);
/// Records the budget in a result: xtol, max_evaluations, global_evaluations.
void add_budget(nlohmann::json& out, const BoundaryFlags& flags);
/// The boundary search options of `flags` (no range), stopped by the stop flag of cli/stop.h.
search::BoundarySearchOptions boundary_options(const BoundaryFlags& flags);

/// The flags of a search that learns controllers (min-gamma, table1): the learning run
/// (`unit` names one in the help), the boundary searches' budget, --setting and --result FILE
/// (also write the result there).
struct LearningSearchFlags {
  cli::LearnFlags learn;
  BoundaryFlags boundary;
  std::vector<std::string> setting;
  std::string result;
};
void add_learning_search_flags(CLI::App& command, LearningSearchFlags& flags,
                               const std::string& unit);
/// Refuses a --result that cannot take the result (io/output.h), before the work.
void check_result(const std::string& result);

/// found, value, evaluations, tried and interrupted of a boundary search.
nlohmann::json result_json(const search::BoundarySearchResult& r);
/// Every (x, passed) of a search, as [[x, passed], ...].
nlohmann::json tried_json(const std::vector<std::pair<double, bool>>& tried);
/// The verdict of a search from the nominal value: status, found, value (null unless found),
/// first_failure (null: none), passing_beyond ([[low, high], ...]) and evaluations.
nlohmann::json nominal_json(const search::NominalSearchResult& r);

/// The versions of the search results' formats (docs/FORMATS.md#search-results): each result
/// opens with {"format": "rrl-<search>", "version": N}. min-gamma is at 1; max-param and
/// table1 are at 2 since their values became the boundary contiguous with the nominal value
/// (with a status); min-param is new.
inline constexpr int kSearchResultVersion = 1;
inline constexpr int kMaxParamVersion = 2;
inline constexpr int kMinParamVersion = 1;
inline constexpr int kTable1Version = 2;

/// Adds the provenance of `command_line` to `out` and writes it, dumped with `indent` (-1: on
/// one line), to stdout and to `result` when given; exit 130 and a line on stderr when `out`
/// says "interrupted".
int finish_search(const std::string& result, nlohmann::json out, int indent,
                  const std::vector<std::string>& command_line);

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
