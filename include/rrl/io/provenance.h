#pragma once
/// \file
/// The "provenance" object that every JSON file of rrl's programs carries at its top level
/// (docs/FORMATS.md#provenance, schemas/provenance.schema.json): which rrl made the file, how
/// that rrl was built, and the command line that ran. A user's program records its outputs with
/// the same object by calling provenance() with its own command line.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rrl::io {

/// {"rrl_version", "commit", "compiler", "standard_library", "build_type", "command_line"}:
/// rrl::build_info() of the linked library and `command_line` (argv[0] first) as given.
nlohmann::json provenance(const std::vector<std::string>& command_line);

}  // namespace rrl::io
