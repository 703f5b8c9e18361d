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
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rrl/cli/learn_flags.h"
#include "rrl/io/output.h"
#include "rrl/run/batch.h"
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
/// Refuses --global-evaluations above --max-evaluations, given or the default (`command` is the
/// subcommand that has them): the DIRECT-L phase is part of the budget in all, and would be cut
/// short without a word.
void check_budget(const CLI::App& command, const BoundaryFlags& flags);
/// Refuses an --xtol too fine for a search of `param` over [lower, upper] (more than 2^50 steps,
/// search/from_nominal.h's ladder), naming --xtol and `range`: where the range comes from ("from
/// the nominal to --upper 1e+308"); before the work, not inside a unit.
void check_resolution(double lower, double upper, const BoundaryFlags& flags,
                      const std::string& param, const std::string& range);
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
  bool resume = false;  ///< --resume: go on from the units kept next to --result
  std::string shard;    ///< --shard K/N, where a search offers it (empty: the whole study)
};
void add_learning_search_flags(CLI::App& command, LearningSearchFlags& flags,
                               const std::string& unit);
/// --shard K/N for a search whose units are independent (table1, max-param): needs --result,
/// next to which the shard's units are kept.
void add_search_shard_flag(CLI::App& command, LearningSearchFlags& flags);
/// Refuses a --result that cannot take the result (io/output.h), before the work.
void check_result(const std::string& result);

/// The journal of a search's work units (run/batch.h): the run folder RESULT.units next to
/// --result, claimed by the root, an earlier run's units there replaced unless --resume goes on
/// from them (docs/CLUSTER.md#resume); none without --result or off the root.
class SearchJournal {
 public:
  /// `study`: what determines the units (a resumed run's must equal the earlier's);
  /// `check_unit`: the content check of a unit to adopt (io::RunFolder::Options::check_unit).
  SearchJournal(const LearningSearchFlags& flags, const std::string& program,
                const std::vector<std::string>& arguments, const nlohmann::json& study,
                std::function<void(const std::string&, const std::string&)> check_unit = {});
  const run::Journal* get() const { return folder_ ? &journal_ : nullptr; }
  /// Records the search's end in the folder ("complete" or "interrupted").
  void finish(bool interrupted);
  /// Ends a shard's run (cli/unit_journal.h: finish_shard); off the root, exit 0.
  int finish_shard(const std::string& program, const run::Shard& shard, const run::BatchResult& r);

 private:
  std::optional<io::RunFolder> folder_;
  run::Journal journal_;
};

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

/// The same for results of one line each (a search over several controllers), in order:
/// interrupted when a stop left some out.
int finish_search_lines(const std::string& result, std::vector<nlohmann::json> lines,
                        bool interrupted, const std::vector<std::string>& command_line);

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
