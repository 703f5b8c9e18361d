#include "rrl/search/from_nominal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace rrl::search {

std::string status_name(NominalStatus status) {
  switch (status) {
    case NominalStatus::kBracketed:
      return "bracketed";
    case NominalStatus::kPassesToBound:
      return "passes_to_bound";
    case NominalStatus::kFailsAtNominal:
      return "fails_at_nominal";
    case NominalStatus::kUnresolved:
      break;
  }
  return "unresolved";
}

namespace {

// The points a search may try: x_k = x0 + sign·k·step for k = 0 .. last - 1, and x_last = B.
// Indices grow away from the nominal in either direction, so one code serves both.
class Ladder {
 public:
  Ladder(double nominal, double bound, double step) : x0_(nominal), bound_(bound), step_(step) {
    if (!(std::isfinite(nominal) && std::isfinite(bound) && bound != nominal))
      throw std::invalid_argument("search: needs a finite nominal value and bound, not equal");
    if (!(step > 0 && std::isfinite(step))) throw std::invalid_argument("search: xtol must be > 0");
    const double steps = std::abs(bound - nominal) / step;
    if (!(steps < 0x1p50)) throw std::invalid_argument("search: xtol too small for the range");
    full_ = static_cast<std::int64_t>(std::floor(steps));
    // B is the last point; it is x_full itself unless it lies (visibly) beyond it.
    last_ = std::abs(bound - nominal) - full_ * step > 1e-9 * step ? full_ + 1 : full_;
  }
  std::int64_t last() const { return last_; }
  double point(std::int64_t k) const {
    return k >= last_ ? bound_ : x0_ + (bound_ > x0_ ? 1 : -1) * static_cast<double>(k) * step_;
  }
  double distance(std::int64_t k) const { return std::abs(point(k) - x0_); }
  // The point nearest distance d from the nominal (d in [0, |B - x0|]).
  std::int64_t index(double d) const {
    const double k = std::round(d / step_);
    return k >= static_cast<double>(last_) ? last_ : std::max<std::int64_t>(0, std::llround(k));
  }

 private:
  double x0_, bound_, step_;
  std::int64_t full_ = 0, last_ = 0;
};

using Outcomes = std::map<std::int64_t, bool>;  // ladder index -> passed

// The first failing index and the last passing one before it (-1: none such).
std::pair<std::int64_t, std::int64_t> bracket(const Outcomes& tried) {
  std::int64_t fail = -1, pass = -1;
  for (const auto& [k, passed] : tried) {
    if (!passed) {
      fail = k;
      break;
    }
    pass = k;
  }
  return {pass, fail};
}

// The result's verdict from the outcomes of the ladder points tried (file comment of the
// header): status, found, value, first_failure and the passing runs beyond it.
void summarise(const Ladder& ladder, const Outcomes& tried, NominalSearchResult& r) {
  if (tried.empty() || tried.begin()->first != 0) return;  // the nominal is undecided
  if (!tried.begin()->second) {
    r.status = NominalStatus::kFailsAtNominal;
    return;
  }
  r.found = true;
  const auto [pass, fail] = bracket(tried);
  r.value = ladder.point(pass);
  if (fail < 0) {
    r.status = pass == ladder.last() ? NominalStatus::kPassesToBound : NominalStatus::kUnresolved;
    return;
  }
  r.first_failure = ladder.point(fail);
  r.status = fail - pass == 1 ? NominalStatus::kBracketed : NominalStatus::kUnresolved;
  bool in_run = false;
  for (auto it = tried.upper_bound(fail); it != tried.end(); ++it) {
    if (!it->second) {
      in_run = false;
      continue;
    }
    const double x = ladder.point(it->first);
    if (!in_run) r.passing_beyond.emplace_back(x, x);
    auto& run = r.passing_beyond.back();
    run = {std::min(run.first, x), std::max(run.second, x)};
    in_run = true;
  }
}

// The search of search_from_nominal, filling the result as it goes (a Stopped leaves it).
class FromNominal {
 public:
  FromNominal(const std::function<TestOutcome(double)>& test, const NominalSearchOptions& o,
              NominalSearchResult& result)
      : test_(test), o_(o), ladder_(o.nominal, o.bound, o.xtol), result_(result) {
    if (o.max_evaluations < 1 || o.global_evaluations < 1)
      throw std::invalid_argument("search: evaluation budgets must be >= 1");
  }

  void run() {
    if (!passes(0)) return;  // fails at the nominal: nothing to search
    // Phase 1: outward probes 1, 2, 4, ... steps from the nominal, the bound last, up to the
    // first failure. They do not depend on the bound, unless it comes first.
    for (std::int64_t k = 1; result_.evaluations < o_.max_evaluations; k *= 2)
      if (!passes(std::min(k, ladder_.last())) || k >= ladder_.last()) break;
    // Phase 2: DIRECT-L between the nominal and that failure (or the farthest probe).
    const auto [pass, fail] = bracket(tried_);
    const double range = ladder_.distance(fail >= 0 ? fail : pass);
    const int global = std::min(o_.global_evaluations, o_.max_evaluations - result_.evaluations);
    if (global > 0 && range > 0)
      direct_l_maximise([&](double d) { return score(ladder_.index(d), range); }, 0.0, range,
                        o_.xtol, global);
    // Phase 3: bisection of the bracket at the first failure, then probes back (next_point).
    while (result_.evaluations < o_.max_evaluations) {
      const std::int64_t next = next_point();
      if (next < 0) break;
      passes(next);
    }
  }

  const Outcomes& tried() const { return tried_; }

 private:
  // The test at ladder point k, run once.
  bool passes(std::int64_t k) {
    const auto it = tried_.find(k);
    if (it != tried_.end()) return it->second;
    if (o_.stop && o_.stop->load()) throw Stopped();
    const double x = ladder_.point(k);
    const bool passed = test_(x).passed;
    tried_.emplace(k, passed);
    ++result_.evaluations;
    result_.tried.emplace_back(x, passed);
    return passed;
  }

  // DIRECT-L's objective: highest at the failure nearest the nominal (header comment).
  double score(std::int64_t k, double range) {
    const double d = ladder_.distance(k);
    return passes(k) ? d - 2 * range - 1 : -d;
  }

  // Phase 3's next point: the bound while no point failed, else the middle of the bracket;
  // once the bracket is closed, probes back towards the nominal, 2, 4, 8, ... steps below the
  // answer (a failing gap just below a ragged boundary is the likeliest to have been missed;
  // one found becomes the first failure). -1 when the search is done.
  std::int64_t next_point() const {
    const auto [pass, fail] = bracket(tried_);
    if (fail < 0 && !tried_.count(ladder_.last())) return ladder_.last();
    if (fail >= 0 && fail - pass > 1) return pass + (fail - pass) / 2;
    for (std::int64_t step = 2; pass - step > 0; step *= 2)
      if (!tried_.count(pass - step)) return pass - step;
    return -1;
  }

  const std::function<TestOutcome(double)>& test_;
  const NominalSearchOptions& o_;
  Ladder ladder_;
  NominalSearchResult& result_;
  Outcomes tried_;
};

}  // namespace

NominalSearchResult search_from_nominal(const std::function<TestOutcome(double)>& test,
                                        const NominalSearchOptions& options) {
  NominalSearchResult result;
  result.nominal = options.nominal;
  result.bound = options.bound;
  FromNominal search(test, options, result);
  try {
    search.run();
  } catch (const Stopped&) {
    result.interrupted = true;
  }
  summarise(Ladder(options.nominal, options.bound, options.xtol), search.tried(), result);
  return result;
}

NominalSearchResult scan_from_nominal(const std::function<TestOutcome(double)>& test,
                                      double nominal, double bound, double step,
                                      const std::atomic<bool>* stop) {
  const Ladder ladder(nominal, bound, step);
  if (ladder.last() >= 100'000) throw std::invalid_argument("scan: more than 100000 points");
  NominalSearchResult result;
  result.nominal = nominal;
  result.bound = bound;
  Outcomes tried;
  try {
    for (std::int64_t k = 0; k <= ladder.last(); ++k) {
      if (stop && stop->load()) throw Stopped();
      const bool passed = test(ladder.point(k)).passed;
      tried.emplace(k, passed);
      ++result.evaluations;
      result.tried.emplace_back(ladder.point(k), passed);
    }
  } catch (const Stopped&) {
    result.interrupted = true;
  }
  summarise(ladder, tried, result);
  return result;
}

}  // namespace rrl::search
