#pragma once
/// \file
/// The flags of the min-gamma subcommand (study/min_gamma.h), robustness_search's for the
/// pendulum and a user's task program's (cli/task_program.h), for any recipe whose problem has a
/// γ; and the refusals that depend on which flags were given.

#include <CLI/CLI.hpp>
#include <string>

#include "rrl/cli/assignments.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/cli/search_flags.h"
#include "rrl/cli/studies.h"
#include "rrl/cli/validators.h"
#include "rrl/recipes/request.h"
#include "rrl/study/min_gamma.h"

namespace rrl::cli {
namespace internal {

// The sweep tests 1.0, 0.95, ... down to --gamma-lo: NLopt's budget and range are not used.
inline void refuse_for_sweep(const CLI::App& command, const MinGammaRequest& o) {
  if (o.method != "sweep") return;
  for (const char* flag : {"--gamma-hi", "--xtol", "--max-evaluations", "--global-evaluations"})
    if (command.count(flag) > 0)
      throw std::invalid_argument(std::string(flag) + " is not used by --method sweep");
}

// The γ range before the work, each bound named: NLopt's [--gamma-lo, --gamma-hi] (lo < hi,
// lo² > 0) and its budget; the sweep's floor, which must keep it from γ = 0.
inline void check_gamma_range(const CLI::App& command, const MinGammaRequest& o) {
  const auto given = [&](const char* flag) {
    return std::string(command.count(flag) > 0 ? "" : " (the default)");
  };
  if (o.method != "sweep") {
    check_budget(command, o.boundary);
    recipes::check_gamma(o.gamma_lo, "--gamma-lo");
    if (!(o.gamma_lo < o.gamma_hi))
      throw std::invalid_argument("--gamma-lo " + io::shown_number(o.gamma_lo) +
                                  given("--gamma-lo") + " must be < --gamma-hi " +
                                  io::shown_number(o.gamma_hi) + given("--gamma-hi"));
  }
  if (o.method != "nlopt" && !(o.gamma_lo > 1e-12))  // search::min_gamma_sweep's tolerance
    throw std::invalid_argument("--gamma-lo " + io::shown_number(o.gamma_lo) +
                                " would take the sweep 1.0, 0.95, ... down to γ = 0 (its last "
                                "γ is 0.05 for any --gamma-lo from 1e-12 to 0.05)");
}

inline void add_min_gamma_flags(CLI::App& c, MinGammaRequest& o) {
  c.add_option("--scheme", o.scheme, "adc or vg-robust")
      ->check(CLI::IsMember({"adc", "vg-robust"}))
      ->capture_default_str();
  c.add_option("--method", o.method, "nlopt, sweep or both")
      ->check(CLI::IsMember({"nlopt", "sweep", "both"}))
      ->capture_default_str();
  c.add_option("--required", o.required, "learners that must swing up")
      ->check(cli::positive_int())
      ->capture_default_str();
  c.add_option("--gamma-lo", o.gamma_lo, "smallest γ searched")
      ->check(cli::positive_number())
      ->capture_default_str();
  c.add_option("--gamma-hi", o.gamma_hi, "largest γ searched (NLopt)")
      ->check(cli::positive_number())
      ->capture_default_str();
  cli::add_set_flag(c, o.set, "plant parameter NAME=VALUE to learn with (repeatable)");
  add_learning_search_flags(c, o, "learner");
}

}  // namespace internal

/// min-gamma for `Recipe` (its problem has a γ: kHasGamma).
template <class Recipe>
Search add_min_gamma(CLI::App& app) {
  static_assert(recipes::check_recipe<Recipe>() && Recipe::Problem::kHasGamma);
  return make_search<MinGammaRequest>(
      app, "min-gamma", "the smallest γ with which a robust scheme still learns the swing-up",
      internal::add_min_gamma_flags,
      [](const CLI::App& command, const MinGammaRequest& o,
         const std::vector<std::string>& command_line) {
        internal::refuse_for_sweep(command, o);
        internal::check_gamma_range(command, o);
        check_result(o.result);
        return study::min_gamma<Recipe>(o, command_line);
      });
}

}  // namespace rrl::cli
