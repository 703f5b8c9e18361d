#pragma once
/// \file
/// The one-dimensional search behind min_gamma (robustness.h): the largest x in [lower, upper]
/// at which an expensive pass/fail test passes, wherever in the range it lies. (The parameter
/// searches, which must start from the nominal value, use from_nominal.h instead.)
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
/// A passing island beyond a failure wins over the passing region below it: the right answer
/// for "the smallest γ that acquires the task", not for "how far from the nominal plant".
/// Returned: the largest passing x evaluated. Exact for the points tried; a passing island that
/// phase 1 did not sample (narrower than the intervals it left unexplored) can be missed.
/// (tests/search/search_test.cc compares the result with a fine grid scan.)

#include <atomic>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rrl::search {

/// Outcome of one test: passed, and closeness in [0, 1) for a failure.
struct TestOutcome {
  bool passed = false;
  double closeness = 0.0;
};

/// Thrown by a test when the search is to stop (a stop flag was set): the searches return what
/// they tried so far, marked interrupted.
class Stopped : public std::runtime_error {
 public:
  Stopped() : std::runtime_error("stopped") {}
};

struct BoundarySearchOptions {
  double lower = 0.0;           ///< smallest x tried
  double upper = 1.0;           ///< largest x tried
  double xtol = 0.01;           ///< resolution in x of the final bracket
  int global_evaluations = 20;  ///< budget of tests of phase 1 (DIRECT-L)
  int max_evaluations = 60;     ///< budget of tests in all
  /// When it becomes true, no further test starts and the search returns what it has
  /// (interrupted = true); may be null.
  const std::atomic<bool>* stop = nullptr;
};

struct BoundarySearchResult {
  bool found = false;  ///< some evaluated x passed
  double value = 0.0;  ///< the largest passing x evaluated (meaningful when found)
  int evaluations = 0;
  std::vector<std::pair<double, bool>> tried;  ///< every (x, passed), in evaluation order
  bool interrupted = false;  ///< stopped (the stop flag, or a test threw Stopped) before the end
};

/// The largest x in [lower, upper] at which `test` passes (see the file comment). A test that
/// throws Stopped, or the stop flag, ends the search with the points tried so far.
BoundarySearchResult largest_passing(const std::function<TestOutcome(double)>& test,
                                     const BoundarySearchOptions& options);

/// Phase 1 of the searches: NLopt's DIRECT-L maximising f over [lower, upper] for at most
/// `evaluations` calls, to resolution xtol. An exception thrown by f stops it and reaches the
/// caller (it does not cross NLopt's C code); NLopt's own failures become std::runtime_error.
void direct_l_maximise(const std::function<double(double)>& f, double lower, double upper,
                       double xtol, int evaluations);

}  // namespace rrl::search
