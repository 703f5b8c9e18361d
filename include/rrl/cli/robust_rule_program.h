#pragma once
/// \file
/// The flags of `robust-rule` (study/robust_rule.h): --scheme, --set, --setting.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rrl/cli/assignments.h"
#include "rrl/cli/program.h"
#include "rrl/cli/studies.h"
#include "rrl/cli/swing_up_options.h"
#include "rrl/study/robust_rule.h"

namespace rrl::cli {

struct RobustRuleOptions {
  std::string scheme = "vg-robust";
  std::vector<recipes::ParameterValue> set;
  std::vector<recipes::SettingValue> setting;
  std::vector<std::string> arguments;
};

inline CLI::App* add_robust_rule(CLI::App& app, RobustRuleOptions& o,
                                 const std::vector<std::string>& schemes) {
  CLI::App* c = app.add_subcommand(
      "robust-rule", "γ* of the plant linearised at its goal, the rule's γ and w_max, and hints");
  c->add_option("--scheme", o.scheme, "the robust scheme whose γ the recipe gives")
      ->check(CLI::IsMember(schemes));
  add_set_flag(*c, o.set, "plant parameter NAME=VALUE (repeatable)");
  add_setting_flag(*c, o.setting);
  return c;
}

/// The program of study/robust_rule.h for Recipe's task.
template <class Recipe>
int run_robust_rule(const RobustRuleOptions& o) {
  return study::run_robust_rule<Recipe>(learning_request(o.scheme, o.set, o.setting), o.arguments);
}

}  // namespace rrl::cli
