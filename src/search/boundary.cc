#include "rrl/search/boundary.h"

#include <cmath>
#include <exception>
#include <map>
#include <nlopt.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrl::search {

namespace {

// The search of largest_passing, filling `result` as it goes (a Stopped leaves it as it is):
// DIRECT-L over the range (phase 1), then bisection at the boundary it found (phase 2).
class Search {
 public:
  Search(const std::function<TestOutcome(double)>& test, const BoundarySearchOptions& o,
         BoundarySearchResult& result)
      : test_(test), o_(o), result_(result) {
    if (!(std::isfinite(o.lower) && std::isfinite(o.upper) && o.upper > o.lower))
      throw std::invalid_argument("search: needs finite lower < upper");
    if (!(o.xtol > 0)) throw std::invalid_argument("search: xtol must be > 0");
    if (o.max_evaluations < 1 || o.global_evaluations < 1)
      throw std::invalid_argument("search: evaluation budgets must be >= 1");
  }

  void run() {
    global_phase();
    // When phase 1 found no passing point, the lower end (the nominal value of a robustness
    // search, the likeliest to pass) decides whether there is anything to refine.
    if (!result_.found && result_.evaluations < o_.max_evaluations) score(o_.lower);
    if (result_.found) refine();
  }

 private:
  // The objective: x where the test passes, else below the range by how close it came.
  double score(double x) {
    auto it = cache_.find(x);
    if (it == cache_.end()) {
      if (o_.stop && o_.stop->load()) throw Stopped();
      it = cache_.emplace(x, test_(x)).first;
      ++result_.evaluations;
      result_.tried.emplace_back(x, it->second.passed);
      if (it->second.passed && (!result_.found || x > result_.value)) {
        result_.found = true;
        result_.value = x;
      }
    }
    const TestOutcome& t = it->second;
    return t.passed ? x : o_.lower - 1.0 + std::min(std::max(t.closeness, 0.0), 0.999);
  }

  // Phase 1: DIRECT-L over the range.
  void global_phase() {
    direct_l_maximise([this](double x) { return score(x); }, o_.lower, o_.upper, o_.xtol,
                      std::min(o_.global_evaluations, o_.max_evaluations));
  }

  // Phase 2: bisect between the largest passing point and the smallest failing point above it.
  void refine() {
    while (result_.evaluations < o_.max_evaluations) {
      double fail_above = o_.upper;
      bool upper_failed = false;
      for (const auto& [x, t] : cache_)
        if (x > result_.value && !t.passed) {
          fail_above = x;
          upper_failed = true;
          break;  // the map is ordered: the first failing point above is the smallest
        }
      if (!upper_failed) {
        if (result_.value >= o_.upper) break;  // passes at the upper end
        score(o_.upper);                       // the upper end decides
        continue;
      }
      if (fail_above - result_.value <= o_.xtol) break;
      score(0.5 * (result_.value + fail_above));
    }
  }

  const std::function<TestOutcome(double)>& test_;
  const BoundarySearchOptions& o_;
  BoundarySearchResult& result_;
  std::map<double, TestOutcome> cache_;  // DIRECT-L may revisit a point: a test is run once
};

}  // namespace

void direct_l_maximise(const std::function<double(double)>& f, double lower, double upper,
                       double xtol, int evaluations) {
  // An exception from f must not cross NLopt's C code: keep it, stop DIRECT-L, rethrow it.
  std::exception_ptr error;
  auto guarded = [&](double x) {
    if (error) throw nlopt::forced_stop();
    try {
      return f(x);
    } catch (...) {
      error = std::current_exception();
      throw nlopt::forced_stop();
    }
  };
  nlopt::opt opt(nlopt::GN_DIRECT_L, 1);
  opt.set_lower_bounds(std::vector<double>{lower});
  opt.set_upper_bounds(std::vector<double>{upper});
  opt.set_xtol_abs(xtol);
  opt.set_maxeval(evaluations);
  opt.set_max_objective([](unsigned, const double* x, double*,
                           void* data) { return (*static_cast<decltype(guarded)*>(data))(x[0]); },
                        &guarded);
  std::vector<double> x{0.5 * (lower + upper)};
  double best = 0.0;
  try {
    opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    // DIRECT-L cannot refine further: the best point so far stands.
  } catch (const nlopt::forced_stop&) {
    // f threw: rethrown below
  } catch (const std::runtime_error& e) {
    if (!error) throw std::runtime_error(std::string("search: NLopt failed: ") + e.what());
  }
  if (error) std::rethrow_exception(error);
}

BoundarySearchResult largest_passing(const std::function<TestOutcome(double)>& test,
                                     const BoundarySearchOptions& options) {
  BoundarySearchResult result;
  try {
    Search(test, options, result).run();
  } catch (const Stopped&) {
    result.interrupted = true;
  }
  return result;
}

}  // namespace rrl::search
