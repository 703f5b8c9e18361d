#pragma once
/// \file
/// The command line's number rule as CLI11 validators (docs/RELIABILITY.md#numbers-and-names:
/// io/text.h's grammar; the ranges and the wording of a refusal are study/limits.h's).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rrl/cli/studies.h"
#include "rrl/study/limits.h"

namespace rrl::cli {

/// Numbers in `range`.
CLI::Validator number_in(const study::NumberRange& range);
/// Any finite number.
CLI::Validator finite_number();
/// A finite number > 0.
CLI::Validator positive_number();

/// Whole numbers (digits only) in `range`.
CLI::Validator whole_in(const study::WholeRange& range);
CLI::Validator positive_int();     ///< 1 to 2^31 - 1
CLI::Validator nonnegative_int();  ///< 0 to 2^31 - 1
CLI::Validator seed();             ///< 0 to 2^64 - 1

/// Non-empty strings (paths).
CLI::Validator non_empty();

/// io::parse_number_list with each value checked by `each` (e.g. number_in).
std::vector<double> number_list(const std::string& text, const std::string& what,
                                const CLI::Validator& each = CLI::Validator());

}  // namespace rrl::cli
