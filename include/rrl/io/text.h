#pragma once
/// \file
/// One rule for the numbers and the message text of every program (docs/RELIABILITY.md):
/// numbers are written `-?digits[.digits][e[+-]digits]` (no spaces, no `+`, no hexadecimal, no
/// inf or nan), whole numbers as digits; a refusal is one std::invalid_argument line.

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrl::io {

/// `text` on one line: newlines and other control characters shown escaped (\n, \x1b).
inline std::string one_line(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, c == '\n' ? "\\n" : c == '\t' ? "\\t" : "\\x%02x", c);
      out += esc;
    } else {
      out += ch;
    }
  }
  return out;
}

/// `text` as it appears in a message: quoted, on one line, at most 60 characters of it.
inline std::string quoted(const std::string& text) {
  return "'" + one_line(text.substr(0, 60)) + (text.size() > 60 ? "...'" : "'");
}

/// Whether `text` is written as the number grammar above.
inline bool is_number_text(const std::string& text) {
  size_t i = 0, n = text.size();
  auto digits = [&] {
    const size_t start = i;
    while (i < n && text[i] >= '0' && text[i] <= '9') ++i;
    return i - start;
  };
  if (i < n && text[i] == '-') ++i;
  size_t mantissa = digits();
  if (i < n && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == n;
}

/// Reads the finite double written in `text` into *v; false, with the reason in *why ("'1 ' is
/// not a number"), unless it follows the grammar and fits a double (overflow: "too large";
/// underflow to 0 of a non-zero number: "too close to 0"; a subnormal is kept).
inline bool read_number(const std::string& text, double* v, std::string* why) {
  if (!is_number_text(text)) {
    *why = quoted(text) + " is not a number";
    return false;
  }
  errno = 0;
  *v = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE && std::isinf(*v)) {
    *why = quoted(text) + " is too large for a number";
    return false;
  }
  if (errno == ERANGE && *v == 0.0 && text.find_first_of("123456789") < text.find_first_of("eE")) {
    *why = quoted(text) + " is too close to 0 for a number";
    return false;
  }
  return true;
}

/// Reads the whole number written in `text` (digits only, at most `max`) into *v; false, with
/// the reason in *why, otherwise.
inline bool read_whole(const std::string& text, std::uint64_t* v, std::string* why,
                       std::uint64_t max = UINT64_MAX) {
  bool digits = !text.empty();
  for (const char c : text) digits = digits && c >= '0' && c <= '9';
  if (!digits) {
    *why = quoted(text) + " is not a whole number >= 0";
    return false;
  }
  errno = 0;
  *v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || *v > max) {
    *why = quoted(text) + " is too large (at most " + std::to_string(max) + ")";
    return false;
  }
  return true;
}

/// read_number, throwing std::invalid_argument("<what>: <reason>") instead of returning false.
inline double parse_number(const std::string& text, const std::string& what) {
  double v = 0.0;
  std::string why;
  if (!read_number(text, &v, &why)) throw std::invalid_argument(what + ": " + why);
  return v;
}

/// The numbers of a comma-separated list, each by the rule above and `check` (when given: the
/// reason a value is refused, or empty); std::invalid_argument naming `what` for an empty list
/// or an empty element ('1,,2', a leading or a trailing comma), which would otherwise be dropped
/// or read as 0.
inline std::vector<double> parse_number_list(
    const std::string& text, const std::string& what,
    const std::function<std::string(const std::string&)>& check = {}) {
  if (text.empty()) throw std::invalid_argument(what + ": no values");
  std::vector<double> values;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    std::string part = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (part.empty())
      throw std::invalid_argument(what + ": " + quoted(text) +
                                  " has an empty value (values are separated by single commas)");
    const std::string why = check ? check(part) : std::string();
    if (!why.empty()) throw std::invalid_argument(what + ": " + why);
    values.push_back(parse_number(part, what));
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

/// The shortest text that reads back as the same double ("1.2", "1e-05", "inf", "nan"): a value
/// as given, in messages and unit identities.
inline std::string exact_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

/// `v` for a message, with %g (never 309 digits).
inline std::string shown_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace rrl::io
