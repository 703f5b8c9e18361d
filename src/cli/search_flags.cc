// What the search programs share (rrl/cli/search_flags.h).

#include "rrl/cli/search_flags.h"

#include "rrl/cli/assignments.h"
#include "rrl/cli/validators.h"
#include "rrl/io/output.h"

namespace rrl::cli {

void add_boundary_flags(CLI::App& command, SearchBudget& flags) {
  command.add_option("--xtol", flags.xtol, "resolution of the search")
      ->check(cli::positive_number())
      ->capture_default_str();
  command.add_option("--max-evaluations", flags.max_evaluations, "budget of tests in all")
      ->check(whole_in(limits::kEvaluations))
      ->capture_default_str();
  command
      .add_option("--global-evaluations", flags.global_evaluations, "budget of the DIRECT-L phase")
      ->check(whole_in(limits::kEvaluations))
      ->capture_default_str();
}

void check_budget(const CLI::App& command, const SearchBudget& flags) {
  if (command.count("--global-evaluations") == 0 ||
      flags.global_evaluations <= flags.max_evaluations)
    return;
  throw std::invalid_argument("--global-evaluations " + std::to_string(flags.global_evaluations) +
                              " is more than --max-evaluations " +
                              std::to_string(flags.max_evaluations) +
                              (command.count("--max-evaluations") == 0 ? " (the default)" : "") +
                              ", the budget of tests in all that the DIRECT-L phase is part of");
}

void add_learning_search_flags(CLI::App& command, LearningSearch& flags, const std::string& unit) {
  cli::add_learn_flags(command, flags.learn, unit);
  add_boundary_flags(command, flags.boundary);
  cli::add_setting_flag(command, flags.setting);
  command
      .add_option("--result", flags.result,
                  "also write the result to this file (a regular file or none)")
      ->check(cli::non_empty());
  command
      .add_flag("--resume", flags.resume,
                "go on from the units an earlier, interrupted run of the same command kept in "
                "RESULT.units (docs/CLUSTER.md#resume)")
      ->needs("--result");
}

void add_search_shard_flag(CLI::App& command, LearningSearch& flags) {
  add_shard_flag(command, flags.shard)->needs("--result");
}

void check_result(const std::string& result) {
  if (!result.empty()) io::check_result_file(result, {}, "--result");
}

}  // namespace rrl::cli
