#pragma once
/// \file
/// How a study ends (docs/RELIABILITY.md): the exit codes the programs return for it, and the
/// checked write of its result to standard output.

#include <string>

namespace rrl::study {

inline constexpr int kEnvironmentFailure = 1;  ///< a write failed, memory ran out
inline constexpr int kBadInput = 2;            ///< refused before the work
inline constexpr int kDiverged = 3;            ///< a learner diverged (DivergenceError)
inline constexpr int kInterrupted = 130;       ///< SIGINT or SIGTERM: what finished is kept

/// Writes `text` to standard output and flushes it; std::runtime_error if it did not all arrive
/// (a full disk, /dev/full): a result that is lost is an error, not exit 0.
void print_result(const std::string& text);

}  // namespace rrl::study
