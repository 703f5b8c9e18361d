// What the search programs share (rrl/cli/search_flags.h).

#include "rrl/cli/search_flags.h"

#include <cmath>
#include <cstdio>

#include "rrl/cli/assignments.h"
#include "rrl/cli/program.h"
#include "rrl/cli/stop.h"
#include "rrl/cli/unit_journal.h"
#include "rrl/cli/validators.h"
#include "rrl/io/files.h"
#include "rrl/io/output.h"
#include "rrl/io/provenance.h"
#include "rrl/io/text.h"
#include "rrl/run/cluster.h"

namespace rrl::cli {

void add_boundary_flags(CLI::App& command, BoundaryFlags& flags) {
  command.add_option("--xtol", flags.xtol, "resolution of the search")
      ->check(cli::positive_number())
      ->capture_default_str();
  command.add_option("--max-evaluations", flags.max_evaluations, "budget of tests in all")
      ->check(cli::whole_in(1, cli::kMaxEvaluations))
      ->capture_default_str();
  command
      .add_option("--global-evaluations", flags.global_evaluations, "budget of the DIRECT-L phase")
      ->check(cli::whole_in(1, cli::kMaxEvaluations))
      ->capture_default_str();
}

void check_budget(const CLI::App& command, const BoundaryFlags& flags) {
  if (command.count("--global-evaluations") == 0 ||
      flags.global_evaluations <= flags.max_evaluations)
    return;
  throw std::invalid_argument("--global-evaluations " + std::to_string(flags.global_evaluations) +
                              " is more than --max-evaluations " +
                              std::to_string(flags.max_evaluations) +
                              (command.count("--max-evaluations") == 0 ? " (the default)" : "") +
                              ", the budget of tests in all that the DIRECT-L phase is part of");
}

void check_resolution(double lower, double upper, const BoundaryFlags& flags,
                      const std::string& param, const std::string& range) {
  if ((upper - lower) / flags.xtol < 0x1p50) return;
  throw std::invalid_argument("--xtol " + io::shown_number(flags.xtol) +
                              " is too fine for the search of " + param + " over [" +
                              io::shown_number(lower) + ", " + io::shown_number(upper) + "] (" +
                              range + "): more than 2^50 steps");
}

void add_budget(nlohmann::json& out, const BoundaryFlags& flags) {
  out["xtol"] = flags.xtol;
  out["max_evaluations"] = flags.max_evaluations;
  out["global_evaluations"] = flags.global_evaluations;
}

search::BoundarySearchOptions boundary_options(const BoundaryFlags& flags) {
  search::BoundarySearchOptions s;
  s.xtol = flags.xtol;
  s.global_evaluations = flags.global_evaluations;
  s.max_evaluations = flags.max_evaluations;
  s.stop = &cli::stop_requested();
  return s;
}

void add_learning_search_flags(CLI::App& command, LearningSearchFlags& flags,
                               const std::string& unit) {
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

SearchJournal::SearchJournal(const LearningSearchFlags& flags, const std::string& program,
                             const std::vector<std::string>& arguments, const nlohmann::json& study,
                             std::function<void(const std::string&, const std::string&)> check) {
  if (flags.result.empty() || !run::is_root()) return;
  folder_.emplace(flags.result + ".units", io::RunFolder::Options{"--result",
                                                                  program,
                                                                  arguments,
                                                                  {kUnitFiles},
                                                                  !flags.resume,
                                                                  nullptr,
                                                                  flags.resume,
                                                                  study,
                                                                  {},
                                                                  std::move(check)});
  journal_ = folder_journal(*folder_);
}

void SearchJournal::finish(bool interrupted) {
  if (folder_) folder_->finish(interrupted ? "interrupted" : "complete");
}

int SearchJournal::finish_shard(const std::string& program, const run::Shard& shard,
                                const run::BatchResult& r) {
  return folder_ ? cli::finish_shard(*folder_, program, shard, r) : 0;
}

void add_search_shard_flag(CLI::App& command, LearningSearchFlags& flags) {
  add_shard_flag(command, flags.shard)->needs("--result");
}

void check_result(const std::string& result) {
  if (!result.empty()) io::check_result_file(result, {}, "--result");
}

nlohmann::json tried_json(const std::vector<std::pair<double, bool>>& tried) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [x, passed] : tried) out.push_back({x, passed});
  return out;
}

nlohmann::json result_json(const search::BoundarySearchResult& r) {
  return {{"found", r.found},
          {"value", r.found ? nlohmann::json(r.value) : nlohmann::json(nullptr)},
          {"evaluations", r.evaluations},
          {"tried", tried_json(r.tried)},
          {"interrupted", r.interrupted}};
}

nlohmann::json nominal_json(const search::NominalSearchResult& r) {
  nlohmann::json beyond = nlohmann::json::array();
  for (const auto& [low, high] : r.passing_beyond) beyond.push_back({low, high});
  const bool failed = !std::isnan(r.first_failure);
  return {{"status", search::status_name(r.status)},
          {"found", r.found},
          {"value", r.found ? nlohmann::json(r.value) : nlohmann::json(nullptr)},
          {"first_failure", failed ? nlohmann::json(r.first_failure) : nlohmann::json(nullptr)},
          {"passing_beyond", beyond},
          {"evaluations", r.evaluations}};
}

namespace {

// The result text to stdout and `result`; 130 and a line on stderr when interrupted.
int finish_text(const std::string& result, const std::string& text, bool interrupted) {
  if (!result.empty()) io::write_file_atomically(result, text);
  cli::print_result(text);
  if (interrupted) {
    std::fprintf(stderr, "robustness_search: interrupted: the result holds the tests finished%s\n",
                 result.empty() ? "" : (", also in " + result).c_str());
    return cli::kInterrupted;
  }
  return 0;
}

}  // namespace

int finish_search(const std::string& result, nlohmann::json out, int indent,
                  const std::vector<std::string>& command_line) {
  const bool interrupted = out.value("interrupted", false);
  if (!run::is_root()) return interrupted ? cli::kInterrupted : 0;  // the root writes
  out["provenance"] = io::provenance(command_line);
  return finish_text(result, out.dump(indent) + "\n", interrupted);
}

int finish_search_lines(const std::string& result, std::vector<nlohmann::json> lines,
                        bool interrupted, const std::vector<std::string>& command_line) {
  if (!run::is_root()) return interrupted ? cli::kInterrupted : 0;
  std::string text;
  for (nlohmann::json& line : lines) {
    line["provenance"] = io::provenance(command_line);
    text += line.dump() + "\n";
  }
  return finish_text(result, text, interrupted);
}

}  // namespace rrl::cli
