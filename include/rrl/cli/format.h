#pragma once
/// \file
/// How the programs write numbers into text: CSV values with 10 significant digits, and
/// printf-style lines built as strings (so that they go through print_result's checked write).

#include <string>

namespace rrl::cli {

/// `v` with 10 significant digits (std::ostream's default notation), the CSV files' format.
std::string format_double(double v);

/// printf into a string.
std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace rrl::cli
