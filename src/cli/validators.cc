// The CLI11 validators of rrl/cli/validators.h, on io/text.h's number rule.

#include "rrl/cli/validators.h"

#include <stdexcept>
#include <string>

#include "rrl/io/text.h"

namespace rrl::cli {

CLI::Validator number_in(double lo, double hi, bool lo_open) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double v = 0.0;
        std::string why;
        if (!io::read_number(s, &v, &why)) return why;
        const bool below = lo_open ? !(v > lo) : !(v >= lo);
        if (below || !(v <= hi))
          return io::quoted(s) + " is out of range: must be " + (lo_open ? "> " : ">= ") +
                 io::shown_number(lo) + " and <= " + io::shown_number(hi);
        return {};
      },
      "NUMBER");
}

CLI::Validator finite_number() { return number_in(-1.7e308, 1.7e308); }
CLI::Validator positive_number() { return number_in(0.0, 1.7e308, true); }

CLI::Validator whole_in(std::uint64_t lo, std::uint64_t hi) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        std::uint64_t v = 0;
        std::string why;
        if (!io::read_whole(s, &v, &why)) return why;
        if (v < lo || v > hi)
          return io::quoted(s) + " is out of range: must be " + std::to_string(lo) + " to " +
                 std::to_string(hi);
        return {};
      },
      "INTEGER");
}

CLI::Validator positive_int() { return whole_in(1, 2147483647); }
CLI::Validator nonnegative_int() { return whole_in(0, 2147483647); }
CLI::Validator seed() { return whole_in(0, UINT64_MAX); }

CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& s) -> std::string { return s.empty() ? "must not be empty" : ""; },
      "NONEMPTY");
}

std::vector<double> number_list(const std::string& text, const std::string& what,
                                const CLI::Validator& each) {
  if (text.empty()) throw std::invalid_argument(what + ": no values");
  std::vector<double> values;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    std::string part = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (part.empty())
      throw std::invalid_argument(what + ": " + io::quoted(text) +
                                  " has an empty value (values are separated by single commas)");
    const std::string why = each(part);
    if (!why.empty()) throw std::invalid_argument(what + ": " + why);
    values.push_back(io::parse_number(part, what));
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

void check_gamma(double gamma, const std::string& flag) {
  if (!(gamma * gamma > 0))
    throw std::invalid_argument(flag + " " + io::shown_number(gamma) +
                                " is too small: the disturbance cost's weight γ² underflows to 0");
}

void check_seed_range(std::uint64_t seed, int count) {
  if (count > 0 && seed > UINT64_MAX - static_cast<std::uint64_t>(count - 1))
    throw std::invalid_argument("--seed " + std::to_string(seed) + ": the seeds of " +
                                std::to_string(count) + " runs (S, S+1, ...) pass 2^64 - 1");
}

}  // namespace rrl::cli
