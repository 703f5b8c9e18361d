#pragma once
/// \file
/// An option that used to choose a program's mode, kept as an alias of the subcommands that
/// replaced it: `PROG ... --search NAME ...` (or `--search=NAME`) runs as `PROG NAME ...`, so
/// the old command lines keep working with exactly the subcommand's flag rules.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rrl/cli/studies.h"

namespace rrl::cli {

/// `argv` (argv[0] first) with the first `option NAME` or `option=NAME`, NAME one of `names`,
/// removed and NAME put first, where a subcommand goes. Anything else is left as it is.
std::vector<std::string> option_as_subcommand(std::vector<std::string> argv,
                                              const std::string& option,
                                              const std::vector<std::string>& names);

/// Declares `option` on `app` (under "Old form" in --help) so that an unknown NAME is refused
/// as before, naming the option and the known names. A known NAME never reaches it: run the
/// command line through option_as_subcommand first.
void add_subcommand_alias(CLI::App& app, const std::string& option,
                          const std::vector<std::string>& names);

}  // namespace rrl::cli
