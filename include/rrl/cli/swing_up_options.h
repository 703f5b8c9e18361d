#pragma once
/// \file
/// The flags of a swing-up learning program (pendulum_swingup, cartpole_swingup, the `learn`
/// of a user's task program: cli/task_program.h), mapped onto the typed request of a learning
/// study (study/learning.h, recipes/request.h), which refuses every flag the scheme or the task
/// does not use (docs/RELIABILITY.md#every-flag-is-used-or-refused).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rrl/cli/assignments.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/cli/studies.h"
#include "rrl/cli/validators.h"
#include "rrl/io/format.h"
#include "rrl/io/text.h"
#include "rrl/recipes/request.h"
#include "rrl/study/learning.h"

namespace rrl::cli {

/// The flags as given.
struct SwingUpOptions {
  std::string scheme = "vg-robust";
  double gamma = 0.0;                   // 0: the recipe's γ for the scheme
  study::LearningRun learn;             // --trials 1000 --controllers 10 --seed 1, all cores
  std::string input_gain;               // empty: not given (model)
  std::string angle_grid = "periodic";  // the networks' angle axes (learn/angle_grid.h)
  std::string out;
  bool replace = false;
  bool resume = false;  // go on from the units an earlier run of the same study kept
  std::string shard;    // --shard K/N (empty: the whole study)
  std::vector<recipes::ParameterValue> set;
  std::vector<recipes::SettingValue> setting;
  std::vector<double> w_max;           // empty: the task's w_j^max
  std::vector<std::string> arguments;  // the command line, recorded in the run folder
};

/// The request of --scheme, --set and --setting (the other parts left at their defaults).
recipes::LearningRequest learning_request(const std::string& scheme,
                                          const std::vector<recipes::ParameterValue>& set,
                                          const std::vector<recipes::SettingValue>& setting);
/// The recipe's part of the flags: --scheme, --gamma, --w-max, --set, --setting, --input-gain,
/// --angle-grid.
recipes::LearningRequest learning_request(const SwingUpOptions& o);

/// The whole study the flags ask for.
study::SwingUpRequest swing_up_request(const SwingUpOptions& o);

/// --w-max's help for Task's defaults ("" for a task without bounds: no such flag).
template <class Task>
std::string w_max_help() {
  if constexpr (!recipes::kHasDisturbanceBounds<Task>) {
    return "";
  } else {
    std::string defaults;
    for (const auto& d : Task{}.disturbance_cost)
      defaults += (defaults.empty() ? "" : ",") + io::formatted("%g", d.maximum);
    return "the disturbances' bounds w_j^max, comma-separated, one per disturbance (default " +
           defaults + "): with their prices they set the robustness (C.9)";
  }
}

/// The flags of a swing-up program; `schemes` are those its task is learned with.
/// `gamma_default` says in --help what a robust scheme's γ is without --gamma; `w_max` is
/// --w-max's help, empty for a task without disturbance bounds (w_max_help).
void add_swing_up_options(CLI::App& app, SwingUpOptions& o, const std::vector<std::string>& schemes,
                          const std::string& gamma_default, const std::string& w_max);

}  // namespace rrl::cli
