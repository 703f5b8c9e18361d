#pragma once
/// \file
/// The command line's number rule as CLI11 validators (docs/RELIABILITY.md#numbers-and-names:
/// io/text.h's grammar, bounds shown with %g), the bounds every program shares, and the check
/// that a run's seeds stay 64-bit.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace rrl::cli {

/// The most threads a program starts (--threads).
inline constexpr int kMaxThreads = 1024;
/// The most tests one search may run (--max-evaluations, --global-evaluations): each is a
/// greedy trial, and each is kept in the result.
inline constexpr int kMaxEvaluations = 1'000'000;
/// The most controllers one run may learn (each is a file; all are held in memory, within the
/// memory check of io/memory.h).
inline constexpr int kMaxControllers = 100'000;

/// Numbers in [lo, hi] (lo excluded when `lo_open`).
CLI::Validator number_in(double lo, double hi, bool lo_open = false);
/// Any finite number.
CLI::Validator finite_number();
/// A finite number > 0.
CLI::Validator positive_number();

/// Whole numbers (digits only) in [lo, hi].
CLI::Validator whole_in(std::uint64_t lo, std::uint64_t hi);
CLI::Validator positive_int();     ///< 1 to 2^31 - 1
CLI::Validator nonnegative_int();  ///< 0 to 2^31 - 1
CLI::Validator seed();             ///< 0 to 2^64 - 1

/// Non-empty strings (paths).
CLI::Validator non_empty();

/// The numbers of a comma-separated list, each by the rule of io/text.h and `each` (e.g.
/// number_in); std::invalid_argument naming `what` for an empty list or an empty element
/// ('1,,2', a leading or a trailing comma), which would otherwise be dropped or read as 0.
std::vector<double> number_list(const std::string& text, const std::string& what,
                                const CLI::Validator& each = CLI::Validator());

/// Refuses a γ (given by `flag`) whose square, the disturbance cost's weight γ², underflows to
/// 0 (γ = 1e-320 passes positive_number()).
void check_gamma(double gamma, const std::string& flag);

/// Throws std::invalid_argument unless seeds seed, ..., seed + count - 1 are all 64-bit.
void check_seed_range(std::uint64_t seed, int count);

}  // namespace rrl::cli
