#pragma once
/// \file
/// The one-dimensional search behind both robustness searches: the largest x in [lower, upper]
/// at which an expensive pass/fail test passes.
///
/// Phase 1, global: NLopt's DIRECT-L (deterministic, derivative-free; it trisects the interval,
/// keeping both the best point and the largest unexplored parts in play, so it does not assume
/// the test is monotone in x) maximises, for at most `global_evaluations` tests,
///     F(x) = x               where the test passes,
///     F(x) = lower - 1 + c(x) where it fails, c(x) ∈ [0, 1) saying how close it came,
/// so every passing point ranks above every failing one and among passing points the larger wins.
/// Phase 2, local: DIRECT-L refines a step boundary slowly (it keeps sampling the big unexplored
/// intervals), so the bracket between the largest passing point x_p and the smallest failing
/// point above it is bisected until it is narrower than `xtol`. If phase 1 found no passing
/// point, `lower` is tested, and the bracket is [lower, the smallest failing point above].
/// Returned: the largest passing x evaluated. Exact for the points tried; a passing island that
/// phase 1 did not sample (narrower than the intervals it left unexplored) can be missed.
/// (tests/search_test.cc compares the result with a fine grid scan.)

#include <functional>
#include <utility>
#include <vector>

namespace rrl::search {

/// Outcome of one test: passed, and closeness in [0, 1) for a failure.
struct TestOutcome {
  bool passed = false;
  double closeness = 0.0;
};

struct BoundarySearchOptions {
  double lower = 0.0;           ///< smallest x tried
  double upper = 1.0;           ///< largest x tried
  double xtol = 0.01;           ///< resolution in x of the final bracket
  int global_evaluations = 20;  ///< budget of tests of phase 1 (DIRECT-L)
  int max_evaluations = 60;     ///< budget of tests in all
};

struct BoundarySearchResult {
  bool found = false;  ///< some evaluated x passed
  double value = 0.0;  ///< the largest passing x evaluated (meaningful when found)
  int evaluations = 0;
  std::vector<std::pair<double, bool>> tried;  ///< every (x, passed), in evaluation order
};

/// The largest x in [lower, upper] at which `test` passes (see the file comment).
BoundarySearchResult largest_passing(const std::function<TestOutcome(double)>& test,
                                     const BoundarySearchOptions& options);

}  // namespace rrl::search
