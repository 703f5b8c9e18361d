// The old mode option as an alias of the subcommands (rrl/cli/subcommand_alias.h).

#include "rrl/cli/subcommand_alias.h"

#include <algorithm>

namespace rrl::cli {

namespace {

bool is_one_of(const std::string& name, const std::vector<std::string>& names) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::vector<std::string> option_as_subcommand(std::vector<std::string> argv,
                                              const std::string& option,
                                              const std::vector<std::string>& names) {
  for (size_t i = 1; i < argv.size(); ++i) {
    std::string name;
    size_t taken = 0;  // arguments that spell option and name
    if (argv[i] == option && i + 1 < argv.size()) {
      name = argv[i + 1];
      taken = 2;
    } else if (argv[i].rfind(option + "=", 0) == 0) {
      name = argv[i].substr(option.size() + 1);
      taken = 1;
    }
    if (taken == 0) continue;
    if (!is_one_of(name, names)) return argv;  // the option itself refuses it
    argv.erase(argv.begin() + i, argv.begin() + i + taken);
    argv.insert(argv.begin() + 1, name);
    return argv;
  }
  return argv;
}

void add_subcommand_alias(CLI::App& app, const std::string& option,
                          const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  const std::string help = option + " NAME ... runs as NAME ... (" + list + ")";
  app.add_option(option, help)->type_name("NAME")->check(CLI::IsMember(names))->group("Old form");
}

}  // namespace rrl::cli
