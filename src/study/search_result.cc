// What the search studies share (rrl/study/search_result.h).

#include "rrl/study/search_result.h"

#include <cmath>
#include <cstdio>

#include "rrl/io/files.h"
#include "rrl/io/provenance.h"
#include "rrl/io/text.h"
#include "rrl/run/cluster.h"
#include "rrl/study/ending.h"
#include "rrl/study/stop.h"

namespace rrl::study {

void check_resolution(double lower, double upper, const SearchBudget& budget,
                      const std::string& param, const std::string& range) {
  if ((upper - lower) / budget.xtol < 0x1p50) return;
  throw std::invalid_argument("--xtol " + io::shown_number(budget.xtol) +
                              " is too fine for the search of " + param + " over [" +
                              io::shown_number(lower) + ", " + io::shown_number(upper) + "] (" +
                              range + "): more than 2^50 steps");
}

void add_budget(nlohmann::json& out, const SearchBudget& budget) {
  out["xtol"] = budget.xtol;
  out["max_evaluations"] = budget.max_evaluations;
  out["global_evaluations"] = budget.global_evaluations;
}

search::BoundarySearchOptions boundary_options(const SearchBudget& budget) {
  search::BoundarySearchOptions s;
  s.xtol = budget.xtol;
  s.global_evaluations = budget.global_evaluations;
  s.max_evaluations = budget.max_evaluations;
  s.stop = &stop_requested();
  return s;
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
  print_result(text);
  if (interrupted) {
    std::fprintf(stderr, "robustness_search: interrupted: the result holds the tests finished%s\n",
                 result.empty() ? "" : (", also in " + result).c_str());
    return kInterrupted;
  }
  return 0;
}

}  // namespace

int finish_search(const std::string& result, nlohmann::json out, int indent,
                  const std::vector<std::string>& command_line) {
  const bool interrupted = out.value("interrupted", false);
  if (!run::is_root()) return interrupted ? kInterrupted : 0;  // the root writes
  out["provenance"] = io::provenance(command_line);
  return finish_text(result, out.dump(indent) + "\n", interrupted);
}

int finish_search_lines(const std::string& result, std::vector<nlohmann::json> lines,
                        bool interrupted, const std::vector<std::string>& command_line) {
  if (!run::is_root()) return interrupted ? kInterrupted : 0;
  std::string text;
  for (nlohmann::json& line : lines) {
    line["provenance"] = io::provenance(command_line);
    text += line.dump() + "\n";
  }
  return finish_text(result, text, interrupted);
}

}  // namespace rrl::study
