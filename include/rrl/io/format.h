#pragma once
/// \file
/// How the programs write numbers into text: CSV values at round-trip precision, and
/// printf-style lines built as strings (so that they go through print_result's checked write).

#include <string>

namespace rrl::io {

/// `v` as printf's "%.17g" writes it, the CSV files' format (docs/FORMATS.md#csv-files): 17
/// significant digits read back as the same double (trailing zeros dropped, so 0.5 is "0.5"
/// and 3 is "3"); "inf", "-inf" and "nan" as printf spells them.
std::string format_double(double v);

/// printf into a string.
std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace rrl::io
