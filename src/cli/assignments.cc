// NAME=VALUE assignments (rrl/cli/assignments.h).

#include "rrl/cli/assignments.h"

#include <stdexcept>

#include "rrl/io/settings.h"
#include "rrl/io/text.h"

namespace rrl::cli {

CLI::Option* add_set_flag(CLI::App& app, std::vector<std::string>& sets, const std::string& help) {
  return app.add_option("--set", sets, help);
}

CLI::Option* add_setting_flag(CLI::App& app, std::vector<std::string>& settings) {
  return app.add_option("--setting", settings,
                        "learner setting NAME=VALUE instead of the default (repeatable; the "
                        "settings the outputs record under \"settings\", e.g. eta=100, "
                        "charge_noise=true, noise=inside_output)");
}

Assignment split_assignment(const std::string& s, const std::string& flag) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(flag + " expects NAME=VALUE, got '" + s + "'");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

std::vector<Assignment> split_assignments(const std::vector<std::string>& texts,
                                          const std::string& flag) {
  std::vector<Assignment> all;
  for (const std::string& text : texts) {
    Assignment a = split_assignment(text, flag);
    for (const Assignment& earlier : all)
      if (earlier.name == a.name)
        throw std::invalid_argument(flag + " " + a.name + " is given twice (" + earlier.name + "=" +
                                    earlier.text + ", then " + a.name + "=" + a.text +
                                    "): give each name once");
    all.push_back(std::move(a));
  }
  return all;
}

double assignment_value(const Assignment& a, const std::string& flag) {
  return io::parse_number(a.text, flag + " " + a.name);
}

learn::LearnerSettings apply_settings(const learn::LearnerSettings& settings,
                                      const std::vector<std::string>& assignments) {
  learn::LearnerSettings s = settings;
  for (const Assignment& a : split_assignments(assignments, "--setting"))
    io::assign_setting(&s, a.name, a.text, "--setting");
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--setting: ") + e.what());
  }
  return s;
}

}  // namespace rrl::cli
