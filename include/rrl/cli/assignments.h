#pragma once
/// \file
/// The flags of NAME=VALUE assignments: --set for plant parameters, --setting for learner
/// settings, read into the values a request carries (recipes/request.h).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rrl/cli/studies.h"
#include "rrl/recipes/request.h"
#include "rrl/study/assignments.h"

namespace rrl::cli {

/// The plant values of --set NAME=VALUE texts (`flag` names them): each split, its value a
/// number, each name once.
std::vector<recipes::ParameterValue> parameter_values(const std::vector<std::string>& texts,
                                                      const std::string& flag = "--set");
/// The learner settings of --setting NAME=VALUE texts, each value as text (io::SettingValue).
std::vector<recipes::SettingValue> setting_values(const std::vector<std::string>& texts,
                                                  const std::string& flag = "--setting");

/// --set NAME=VALUE (repeatable): plant parameters, into `values` as they are parsed.
CLI::Option* add_set_flag(CLI::App& app, std::vector<recipes::ParameterValue>& values,
                          const std::string& help = "plant parameter NAME=VALUE (repeatable)");
/// --setting NAME=VALUE (repeatable): learner settings instead of the recipe's defaults.
CLI::Option* add_setting_flag(CLI::App& app, std::vector<recipes::SettingValue>& values);

}  // namespace rrl::cli
