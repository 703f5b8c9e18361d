// The assignment flags (rrl/cli/assignments.h).

#include "rrl/cli/assignments.h"

namespace rrl::cli {

std::vector<recipes::ParameterValue> parameter_values(const std::vector<std::string>& texts,
                                                      const std::string& flag) {
  std::vector<recipes::ParameterValue> values;
  for (const Assignment& a : split_assignments(texts, flag))
    values.push_back({a.name, assignment_value(a, flag)});
  return values;
}

std::vector<recipes::SettingValue> setting_values(const std::vector<std::string>& texts,
                                                  const std::string& flag) {
  std::vector<recipes::SettingValue> values;
  for (const Assignment& a : split_assignments(texts, flag)) values.push_back({a.name, a.text});
  return values;
}

CLI::Option* add_set_flag(CLI::App& app, std::vector<recipes::ParameterValue>& values,
                          const std::string& help) {
  return app.add_option_function<std::vector<std::string>>(
      "--set",
      [&values](const std::vector<std::string>& texts) { values = parameter_values(texts); }, help);
}

CLI::Option* add_setting_flag(CLI::App& app, std::vector<recipes::SettingValue>& values) {
  return app.add_option_function<std::vector<std::string>>(
      "--setting",
      [&values](const std::vector<std::string>& texts) { values = setting_values(texts); },
      "learner setting NAME=VALUE instead of the default (repeatable; the "
      "settings the outputs record under \"settings\", e.g. eta=100, "
      "charge_noise=true, noise=inside_output)");
}

}  // namespace rrl::cli
