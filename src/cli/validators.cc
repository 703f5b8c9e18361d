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

void check_seed_range(std::uint64_t seed, int count) {
  if (count > 0 && seed > UINT64_MAX - static_cast<std::uint64_t>(count - 1))
    throw std::invalid_argument("--seed " + std::to_string(seed) + ": the seeds of " +
                                std::to_string(count) + " runs (S, S+1, ...) pass 2^64 - 1");
}

}  // namespace rrl::cli
