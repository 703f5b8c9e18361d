#pragma once
/// \file
/// The search behind max_parameter and min_parameter (robustness.h): from a nominal value x0
/// (the plant the controller was made for) towards a bound B, how far can x go before the
/// test first fails? The answer is the boundary contiguous with the nominal: the largest (or,
/// with B < x0, the smallest) value up to which every point tried passes without a gap.
///
///  1. x0 is tested first. If it fails, that is the result (kFailsAtNominal): no boundary.
///  2. The points tried lie on a ladder x_k = x0 ± k·xtol (k = 0, 1, ...), ending with B itself.
///     Probes at k = 1, 2, 4, 8, ... (B when k reaches it) go out until the first failure, so
///     where it is found does not depend on B once B lies beyond that probe.
///  3. DIRECT-L (NLopt, deterministic) samples the ladder between x0 and that failing probe
///     (B, if none failed) for at most `global_evaluations` tests, looking for a failure nearer
///     the nominal; it maximises a score of the distance d = |x - x0| that is
///         -d                   where the test fails (the nearer the nominal, the better),
///         d - 2·range - 1      where it passes (below every failure; the farther, the better),
///     which peaks at the first failure seen from the nominal, while DIRECT-L still samples the
///     large unexplored intervals (where a failing gap could hide).
///  4. The bracket between the first failing point and the last passing point before it is
///     bisected on the ladder until they are neighbours (at most xtol apart). When no point
///     failed, B is tested: passing there is kPassesToBound.
///  5. The answer is checked by probes back towards the nominal, 2, 4, 8, ... steps below it
///     (near a ragged boundary a failing gap just below the answer is the likeliest miss); a
///     failure among them becomes the first failure, and 4 and 5 repeat from there.
/// So the answer depends on B only when B comes before the first failing probe.
/// Passing points tried beyond the first failure (islands: passing again after a failure) are
/// reported in `passing_beyond`, never as the answer. Exact for the points tried: a failing
/// gap between the nominal and the answer that no point fell into is not seen.
/// (tests/search/search_test.cc checks all of this on functions with known boundaries.)

#include <atomic>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rrl/search/boundary.h"

namespace rrl::search {

/// What a search from the nominal value established.
enum class NominalStatus {
  kBracketed,       ///< value passes, first_failure fails, |first_failure - value| <= xtol
  kPassesToBound,   ///< every point tried from the nominal to the bound passed, the bound too
  kFailsAtNominal,  ///< the nominal value itself fails: there is no answer (found = false)
  kUnresolved,      ///< the budget, or a stop, ended the search before one of the above
};

/// "bracketed", "passes_to_bound", "fails_at_nominal", "unresolved" (as in the outputs).
std::string status_name(NominalStatus status);

struct NominalSearchOptions {
  double nominal = 0.0;  ///< where the search starts; tested first
  /// How far it may go: above the nominal for a largest value, below it for a smallest value.
  double bound = 1.0;
  double xtol = 0.01;                       ///< the ladder's step: the final bracket's width
  int global_evaluations = 20;              ///< budget of DIRECT-L's tests (after the nominal's)
  int max_evaluations = 60;                 ///< budget of tests in all, the nominal's included
  const std::atomic<bool>* stop = nullptr;  ///< when it becomes true no further test starts
};

struct NominalSearchResult {
  NominalStatus status = NominalStatus::kUnresolved;
  bool found = false;  ///< the nominal passed, so `value` is an answer
  /// The farthest value from the nominal up to which every point tried passed (before the
  /// first failure, or the bound); meaningful when found.
  double value = 0.0;
  double first_failure = std::nan("");  ///< the nearest failing point beyond value; NaN: none
  double nominal = 0.0, bound = 0.0;
  /// Passing points tried beyond first_failure, grouped into runs with no failing point tried
  /// between them: each [low, high] (a single point: low = high), nearest the nominal first.
  std::vector<std::pair<double, double>> passing_beyond;
  int evaluations = 0;
  std::vector<std::pair<double, bool>> tried;  ///< every (x, passed), in evaluation order
  bool interrupted = false;                    ///< stopped (the stop flag, or a test threw Stopped)
};

/// The search of the file comment. Throws std::invalid_argument for a non-finite nominal or
/// bound, bound == nominal, xtol <= 0, budgets < 1, or a ladder of more than 2^50 steps.
NominalSearchResult search_from_nominal(const std::function<TestOutcome(double)>& test,
                                        const NominalSearchOptions& options);

/// The same judged on every point of the ladder with step `step` from the nominal to the
/// bound (the bound included), for checking the search: the same fields, from all the points.
NominalSearchResult scan_from_nominal(const std::function<TestOutcome(double)>& test,
                                      double nominal, double bound, double step,
                                      const std::atomic<bool>* stop = nullptr);

}  // namespace rrl::search
