#pragma once
/// \file
/// The limits of what a study's request takes (docs/RELIABILITY.md#numbers-and-names): the
/// ranges of its numbers, named once, and the one wording of a refusal. The programs' flags
/// (cli/validators.h) and Python's arguments (python/src/limits.h) check their values here, so
/// that a bound is written once and both say the same ("'101' is out of range: must be >= -100
/// and <= 100").

#include <cstdint>
#include <string>

namespace rrl::study {

/// Numbers of io/text.h's rule in [lo, hi] (lo excluded when `lo_open`).
struct NumberRange {
  double lo, hi;
  bool lo_open = false;
};
/// Whole numbers (digits only) from lo to hi.
struct WholeRange {
  std::uint64_t lo, hi;
};

/// Text that must not be empty (a path).
struct NonEmpty {};

/// Why `text` is empty ("must not be empty"), or empty when it is not.
std::string refusal(const NonEmpty&, const std::string& text);
/// Why `text` is not a number in `r`, or empty when it is.
std::string refusal(const NumberRange& r, const std::string& text);
/// Why `text` is not a whole number in `r`, or empty when it is.
std::string refusal(const WholeRange& r, const std::string& text);

namespace limits {

/// The most threads a program starts (--threads).
inline constexpr int kMaxThreads = 1024;
/// The most controllers one run may learn (each is a file; all are held in memory, within the
/// memory check of io/memory.h).
inline constexpr int kMaxControllers = 100'000;
/// The most tests one search may run (--max-evaluations, --global-evaluations): each is a
/// greedy trial, and each is kept in the result.
inline constexpr int kMaxEvaluations = 1'000'000;
/// The most greedy tests from random starts per controller (evaluate, a grid's cell).
inline constexpr int kMaxTests = 1'000'000;

inline constexpr NonEmpty kNonEmpty{};
inline constexpr NumberRange kFinite{-1.7e308, 1.7e308};
inline constexpr NumberRange kPositive{0.0, 1.7e308, true};
inline constexpr NumberRange kStartAngle{-100.0, 100.0};         ///< θ(0) [rad]
inline constexpr NumberRange kDisturbanceBound{0.0, 1e6, true};  ///< w_j^max

inline constexpr WholeRange kPositiveInt{1, 2147483647};
inline constexpr WholeRange kNonnegativeInt{0, 2147483647};
inline constexpr WholeRange kSeed{0, UINT64_MAX};
inline constexpr WholeRange kThreads{0, kMaxThreads};  ///< 0: all cores
inline constexpr WholeRange kControllers{1, kMaxControllers};
inline constexpr WholeRange kTests{1, kMaxTests};
inline constexpr WholeRange kEvaluations{1, kMaxEvaluations};
inline constexpr WholeRange kDiagnoseTrials{1, 100'000};
inline constexpr WholeRange kSlicePoints{2, 1001};  ///< a diagnosis slice's points per axis

}  // namespace limits
}  // namespace rrl::study
