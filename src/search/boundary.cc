#include "rrl/search/boundary.h"

#include <cmath>
#include <exception>
#include <map>
#include <nlopt.hpp>
#include <stdexcept>
#include <string>

namespace rrl::search {

namespace {

// The search of largest_passing, filling `result` as it goes (a Stopped leaves it as it is).
void search(const std::function<TestOutcome(double)>& test, const BoundarySearchOptions& o,
            BoundarySearchResult& result) {
  if (!(std::isfinite(o.lower) && std::isfinite(o.upper) && o.upper > o.lower))
    throw std::invalid_argument("search: needs finite lower < upper");
  if (!(o.xtol > 0)) throw std::invalid_argument("search: xtol must be > 0");
  if (o.max_evaluations < 1 || o.global_evaluations < 1)
    throw std::invalid_argument("search: evaluation budgets must be >= 1");
  std::map<double, TestOutcome> cache;  // DIRECT-L may revisit a point: a test is run once
  auto score = [&](double x) {
    auto it = cache.find(x);
    if (it == cache.end()) {
      if (o.stop && o.stop->load()) throw Stopped();
      it = cache.emplace(x, test(x)).first;
      ++result.evaluations;
      result.tried.emplace_back(x, it->second.passed);
      if (it->second.passed && (!result.found || x > result.value)) {
        result.found = true;
        result.value = x;
      }
    }
    const TestOutcome& t = it->second;
    return t.passed ? x : o.lower - 1.0 + std::min(std::max(t.closeness, 0.0), 0.999);
  };
  // An exception from the test must not cross NLopt's C code: keep it and stop the search.
  std::exception_ptr error;
  auto guarded = [&](double x) {
    if (error) throw nlopt::forced_stop();
    try {
      return score(x);
    } catch (...) {
      error = std::current_exception();
      throw nlopt::forced_stop();
    }
  };
  nlopt::opt opt(nlopt::GN_DIRECT_L, 1);
  opt.set_lower_bounds(std::vector<double>{o.lower});
  opt.set_upper_bounds(std::vector<double>{o.upper});
  opt.set_xtol_abs(o.xtol);
  opt.set_maxeval(std::min(o.global_evaluations, o.max_evaluations));
  opt.set_max_objective([](unsigned, const double* x, double*,
                           void* data) { return (*static_cast<decltype(guarded)*>(data))(x[0]); },
                        &guarded);
  std::vector<double> x{0.5 * (o.lower + o.upper)};
  double best = 0.0;
  try {
    opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    // DIRECT-L cannot refine further: the best point so far stands.
  } catch (const nlopt::forced_stop&) {
    // the test threw: rethrown below
  } catch (const std::runtime_error& e) {
    if (!error) throw std::runtime_error(std::string("search: NLopt failed: ") + e.what());
  }
  if (error) std::rethrow_exception(error);
  // Phase 2: bisect between the largest passing point and the smallest failing point above it.
  // When phase 1 found no passing point, the lower end (the nominal value of a robustness
  // search, the likeliest to pass) decides whether there is anything to refine.
  if (!result.found && result.evaluations < o.max_evaluations) score(o.lower);
  if (!result.found) return;
  while (result.evaluations < o.max_evaluations) {
    double fail_above = o.upper;
    bool upper_failed = false;
    for (const auto& [x, t] : cache)
      if (x > result.value && !t.passed) {
        fail_above = x;
        upper_failed = true;
        break;  // the map is ordered: the first failing point above is the smallest
      }
    if (!upper_failed) {
      if (result.value >= o.upper) break;  // passes at the upper end
      score(o.upper);                      // the upper end decides
      continue;
    }
    if (fail_above - result.value <= o.xtol) break;
    score(0.5 * (result.value + fail_above));
  }
}

}  // namespace

BoundarySearchResult largest_passing(const std::function<TestOutcome(double)>& test,
                                     const BoundarySearchOptions& options) {
  BoundarySearchResult result;
  try {
    search(test, options, result);
  } catch (const Stopped&) {
    result.interrupted = true;
  }
  return result;
}

}  // namespace rrl::search
