#pragma once
/// \file
/// NAME=VALUE on the command line: plant parameters (--set, by the names of the plant's
/// parameters()) and learner settings (--setting, every settable field of learn/settings.h).
/// A bad assignment is std::invalid_argument naming the flag (bad input, exit 2).

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrl/learn/settings.h"
#include "rrl/plant/parameters.h"

namespace rrl::cli {

/// --set NAME=VALUE (repeatable): plant parameters.
CLI::Option* add_set_flag(CLI::App& app, std::vector<std::string>& sets,
                          const std::string& help = "plant parameter NAME=VALUE (repeatable)");
/// --setting NAME=VALUE (repeatable): learner settings instead of the recipe's defaults.
CLI::Option* add_setting_flag(CLI::App& app, std::vector<std::string>& settings);

/// One NAME=VALUE assignment of option `flag` (e.g. "--set").
struct Assignment {
  std::string name, text;
};
Assignment split_assignment(const std::string& s, const std::string& flag);
/// The assignment's value, a number of the rule in io/text.h.
double assignment_value(const Assignment& a, const std::string& flag);

/// Every NAME=VALUE of option `flag`, in order; a NAME given twice is refused (the last would
/// silently win).
std::vector<Assignment> split_assignments(const std::vector<std::string>& texts,
                                          const std::string& flag);

/// Applies --set NAME=VALUE assignments to a plant; a value the plant refuses is refused naming
/// the flag ("--set m=0: pendulum: parameter m = 0 kg must be > 0").
template <class Plant>
void apply_sets(Plant& plant, const std::vector<std::string>& sets) {
  for (const Assignment& a : split_assignments(sets, "--set")) {
    const double value = assignment_value(a, "--set");
    try {
      plant::set_parameter(plant, a.name, value);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--set " + a.name + "=" + a.text + ": " + e.what());
    }
  }
}

/// `settings` with --setting NAME=VALUE assignments applied, validated.
learn::LearnerSettings apply_settings(const learn::LearnerSettings& settings,
                                      const std::vector<std::string>& assignments);

}  // namespace rrl::cli
