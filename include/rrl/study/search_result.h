#pragma once
/// \file
/// What the search studies share (robustness_search's subcommands, a user's task program): the
/// budget and resolution of an NLopt boundary search, a search result as JSON and the versions
/// of its formats (docs/FORMATS.md#search-results), and the end of a search (stdout, the result
/// file, exit 130 when interrupted).

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "rrl/recipes/request.h"
#include "rrl/search/boundary.h"
#include "rrl/search/from_nominal.h"
#include "rrl/study/learning_run.h"

namespace rrl::study {

/// The budget of a boundary search: --xtol, --max-evaluations, --global-evaluations.
struct SearchBudget {
  double xtol = 0.01;
  int max_evaluations = 60;
  int global_evaluations = 20;
};
/// A search that learns controllers (min-gamma, table1): the learning run, the boundary
/// searches' budget, learner settings NAME=VALUE, the result file (none: stdout only), whether
/// to go on from the units kept next to it, and --shard K/N where a search offers it.
struct LearningSearch {
  LearningRun learn;
  SearchBudget boundary;
  std::vector<recipes::SettingValue> setting;
  std::string result;
  bool resume = false;  ///< --resume: go on from the units kept next to --result
  std::string shard;    ///< --shard K/N (empty: the whole study)
};

/// Refuses an --xtol too fine for a search of `param` over [lower, upper] (more than 2^50 steps,
/// search/from_nominal.h's ladder), naming --xtol and `range`: where the range comes from ("from
/// the nominal to --upper 1e+308"); before the work, not inside a unit.
void check_resolution(double lower, double upper, const SearchBudget& budget,
                      const std::string& param, const std::string& range);
/// Records the budget in a result: xtol, max_evaluations, global_evaluations.
void add_budget(nlohmann::json& out, const SearchBudget& budget);
/// The boundary search options of `budget` (no range), stopped by the stop flag of study/stop.h.
search::BoundarySearchOptions boundary_options(const SearchBudget& budget);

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
/// says "interrupted". Off the root, writes nothing.
int finish_search(const std::string& result, nlohmann::json out, int indent,
                  const std::vector<std::string>& command_line);

/// The same for results of one line each (a search over several controllers), in order:
/// interrupted when a stop left some out.
int finish_search_lines(const std::string& result, std::vector<nlohmann::json> lines,
                        bool interrupted, const std::vector<std::string>& command_line);

}  // namespace rrl::study
