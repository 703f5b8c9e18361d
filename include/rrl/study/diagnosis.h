#pragma once
/// \file
/// What `diagnose` (study/diagnose.h) measures of a saved controller, and the hints it
/// draws from that, for any swing-up problem (problem/problem.h: kAngle, start_at):
///   - a slice of the state space: the angle × the next state (kAngle + 1) over the critic
///     grid's ranges, every other state at the goal start_at(0): V, the greedy u and w, and the
///     input gain the value-gradient policy uses (the learned model's ∂f̂/∂u, or the plant's under
///     input_gain exact) against the plant's exact ∂f/∂u (plant/jacobian.h);
///   - trials: learning trials (Mode::kLearn: noise, disturber, learning) on a copy of the
///     controller, then greedy trials of the controller itself, each with the share of its steps
///     at which a control or disturbance sits at its bound (|a| >= 0.95 maximum,
///     Saturation::at_bound below; none for a cost without a bound, reward::QuadraticCost);
///   - the hints drawn from them: study/diagnosis_hints.h.

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rrl/approx/feature_energy.h"
#include "rrl/io/format.h"
#include "rrl/learn/controllers.h"
#include "rrl/learn/success.h"
#include "rrl/plant/jacobian.h"
#include "rrl/problem/linear_game.h"
#include "rrl/random.h"

namespace rrl::study {

/// An action is at its bound when |a| >= kBoundFraction · maximum.
inline constexpr double kBoundFraction = 0.95;
/// The normalised critic rates η E|φ|² that learned on every grid studied
/// (docs/TUTORIAL.md#the-critics-learning-rate; learn::kDefaultNormalizedEta is their middle).
inline constexpr double kEtaBandLow = 2.0, kEtaBandHigh = 4.0;
/// The thresholds of the hints (diagnosis_hints).
inline constexpr double kSaturatedShare = 0.5, kFailedShare = 0.5, kGainErrorLimit = 0.25;
/// Hint (g): learning trials up less than this share of the greedy trials' t_up, with greedy
/// trials up more than kGreedyUpShare of the success time.
inline constexpr double kLearningGapShare = 0.25, kGreedyUpShare = 0.5;
/// Hint (i): more than kStalledShare of the greedy trials stalled, settled (their last quarter,
/// from kSettledFrom of the trial) short of the goal's state reward by more than kStallGap of the
/// state reward's spread over the slice.
inline constexpr double kStalledShare = 0.5, kStallGap = 0.1, kSettledFrom = 0.75;

/// Steps at the bound of each control and disturbance channel, and the sums of |a|.
struct Saturation {
  std::vector<double> u_max, w_max;  ///< each channel's bound (+∞: none)
  std::vector<long> u, w;            ///< steps at the bound, per channel
  long steps = 0;
  std::vector<double> u_abs, w_abs;  ///< Σ |a| over the steps, per channel

  /// No steps yet, with the bounds of `task`'s costs (problem::cost_bound).
  template <class Task>
  static Saturation of(const Task& task) {
    Saturation s;
    for (const auto& c : task.control_cost) s.u_max.push_back(problem::cost_bound(c));
    for (const auto& c : task.disturbance_cost) s.w_max.push_back(problem::cost_bound(c));
    s.u.assign(s.u_max.size(), 0);
    s.w.assign(s.w_max.size(), 0);
    s.u_abs.assign(s.u_max.size(), 0.0);
    s.w_abs.assign(s.w_max.size(), 0.0);
    return s;
  }
  static bool at_bound(double a, double maximum) {
    return std::isfinite(maximum) && std::abs(a) >= kBoundFraction * maximum;
  }
  /// Counts one step with control `u_step` and disturbance `w_step`.
  template <class U, class W>
  void count(const U& u_step, const W& w_step) {
    for (size_t i = 0; i < u.size(); ++i) {
      u[i] += at_bound(u_step[i], u_max[i]);
      u_abs[i] += std::abs(u_step[i]);
    }
    for (size_t j = 0; j < w.size(); ++j) {
      w[j] += at_bound(w_step[j], w_max[j]);
      w_abs[j] += std::abs(w_step[j]);
    }
    ++steps;
  }
  /// Adds the counts of `other` (of the same task).
  void add(const Saturation& other) {
    for (size_t i = 0; i < u.size(); ++i) u[i] += other.u[i];
    for (size_t j = 0; j < w.size(); ++j) w[j] += other.w[j];
    for (size_t i = 0; i < u_abs.size() && i < other.u_abs.size(); ++i) u_abs[i] += other.u_abs[i];
    for (size_t j = 0; j < w_abs.size() && j < other.w_abs.size(); ++j) w_abs[j] += other.w_abs[j];
    steps += other.steps;
  }
  /// Per channel the share of the steps at the bound; NaN for a channel without a bound, or
  /// when there were no steps.
  static std::vector<double> fractions(const std::vector<long>& counts,
                                       const std::vector<double>& bounds, long steps) {
    std::vector<double> f;
    for (size_t i = 0; i < counts.size(); ++i)
      f.push_back(std::isfinite(bounds[i]) && steps > 0
                      ? static_cast<double>(counts[i]) / static_cast<double>(steps)
                      : std::nan(""));
    return f;
  }
  std::vector<double> u_fractions() const { return fractions(u, u_max, steps); }
  std::vector<double> w_fractions() const { return fractions(w, w_max, steps); }
  /// Per channel the mean |a| over the steps (NaN without steps).
  static std::vector<double> means(const std::vector<double>& sums, long steps) {
    std::vector<double> m;
    for (double s : sums) m.push_back(steps > 0 ? s / static_cast<double>(steps) : std::nan(""));
    return m;
  }
  std::vector<double> u_means() const { return means(u_abs, steps); }
  std::vector<double> w_means() const { return means(w_abs, steps); }
};

/// The largest finite entry of `v`; NaN when none is finite.
inline double largest_finite(const std::vector<double>& v) {
  double best = std::nan("");
  for (double x : v)
    if (std::isfinite(x) && !(x <= best)) best = x;
  return best;
}

// ---- trials ----

inline const char* mode_name(learn::Mode mode) {
  return mode == learn::Mode::kLearn ? "learn" : "greedy";
}

/// What one trial of the diagnosis did.
struct DiagnosedTrial {
  learn::Mode mode = learn::Mode::kLearn;
  double theta0 = 0.0;        ///< the start's angle (state kAngle)
  learn::TrialResult result;  ///< t_up, failed, mean |δ| (learning trials; NaN if diverged)
  bool success = false;       ///< learn::test_succeeded
  std::string ended;          ///< "time", "failure" or "diverged"
  Saturation saturation;      ///< its steps at the bounds
  /// The mean state reward over its last quarter (t >= kSettledFrom × trial_duration): where it
  /// settled; NaN for a trial that ended before.
  double settled_reward = std::nan("");
  /// Ended by time without success: neither failed nor held the goal (hint (i)).
  bool stalled() const { return ended == "time" && !success; }
};

/// One trial of `learner` from x0 in `mode` (trial number `index`), every step counted. A trial
/// that diverges is a result, "diverged": a greedy one as learn::run_greedy_trial counts it (t_up
/// 0), a learning one with what it did before (the learner's weights are then unusable).
template <class Learner>
DiagnosedTrial diagnosed_trial(Learner& learner, const typename Learner::State& x0,
                               learn::Mode mode, int index) {
  using Task = std::decay_t<decltype(learner.task())>;
  DiagnosedTrial d;
  d.mode = mode;
  d.theta0 = x0[Task::kAngle];
  const Task& task = learner.task();
  d.saturation = Saturation::of(task);
  const double settled_from = kSettledFrom * task.trial_duration;
  double settled_sum = 0.0;
  long settled_steps = 0;
  const typename Learner::Observer observer = [&](double t, const auto& x, const auto& u,
                                                  const auto& w) {
    d.saturation.count(u, w);
    if (t < settled_from) return;
    settled_sum += task.state_reward(x);
    ++settled_steps;
  };
  bool diverged = false;
  if (mode == learn::Mode::kGreedy) {
    const learn::GreedyTrial g = learn::run_greedy_trial(learner, x0, observer);
    d.result = g.trial;
    diverged = !g.divergence.empty();
  } else {
    try {
      d.result = learner.run_trial(x0, {mode, index}, observer);
    } catch (const rrl::DivergenceError&) {
      d.result = learner.trial_result();
      d.result.failed = diverged = true;
      d.result.mean_abs_td = std::nan("");  // end_trial() never ran
    }
  }
  d.ended = diverged ? "diverged" : d.result.failed ? "failure" : "time";
  if (settled_steps > 0) d.settled_reward = settled_sum / static_cast<double>(settled_steps);
  d.success = !diverged && learn::test_succeeded(task, d.result);
  return d;
}

/// `trials` learning trials on a copy of `controller`, its random engine seeded with `seed` and
/// the starts drawn from it as learn::learn_trials draws them (a copy that diverges is replaced
/// by a fresh copy of the controller, the engine going on); then `trials` greedy trials of the
/// controller from the task's initial states drawn with `seed` (the starts of evaluate --tests
/// N --seed S). Stops early when *stop becomes true.
template <class Learner>
std::vector<DiagnosedTrial> diagnosis_trials(const Learner& controller, int trials,
                                             std::uint64_t seed,
                                             const std::atomic<bool>* stop = nullptr) {
  std::vector<DiagnosedTrial> out;
  Learner copy = controller;
  copy.rng().seed(seed);
  for (int t = 0; t < trials && !(stop && stop->load()); ++t) {
    const auto x0 = copy.task().initial_state(copy.rng());
    out.push_back(diagnosed_trial(copy, x0, learn::Mode::kLearn, t));
    if (out.back().ended == "diverged") {
      const RandomEngine rng = copy.rng();
      copy = controller;
      copy.rng() = rng;
    }
  }
  Learner greedy = controller;
  RandomEngine rng(seed);
  for (int t = 0; t < trials && !(stop && stop->load()); ++t) {
    const auto x0 = greedy.task().initial_state(rng);
    out.push_back(diagnosed_trial(greedy, x0, learn::Mode::kGreedy, t));
  }
  return out;
}

/// The trials of one mode, summed up.
struct ModeSummary {
  int trials = 0, successes = 0;
  int stalled = 0;  ///< ended by time without success (DiagnosedTrial::stalled)
  double mean_t_up = std::nan(""), mean_abs_td = std::nan("");  ///< NaN: no trials, no learning
  /// The mean settled_reward of the stalled trials (NaN: none stalled).
  double mean_settled_reward = std::nan("");
  std::map<std::string, int> ended{{"time", 0}, {"failure", 0}, {"diverged", 0}};
  Saturation saturation;  ///< over all their steps
};

template <class Task>
ModeSummary mode_summary(const Task& task, const std::vector<DiagnosedTrial>& trials,
                         learn::Mode mode) {
  ModeSummary s;
  s.saturation = Saturation::of(task);
  double t_up = 0.0, td = 0.0, settled = 0.0;
  int learned = 0;  // trials with a mean |δ| (not diverged)
  for (const DiagnosedTrial& d : trials) {
    if (d.mode != mode) continue;
    ++s.trials;
    s.successes += d.success;
    if (d.stalled()) {
      ++s.stalled;
      settled += d.settled_reward;
    }
    ++s.ended[d.ended];
    t_up += d.result.t_up;
    if (std::isfinite(d.result.mean_abs_td)) {
      td += d.result.mean_abs_td;
      ++learned;
    }
    s.saturation.add(d.saturation);
  }
  if (s.trials > 0) s.mean_t_up = t_up / s.trials;
  if (s.stalled > 0) s.mean_settled_reward = settled / s.stalled;
  if (learned > 0 && mode == learn::Mode::kLearn) s.mean_abs_td = td / learned;
  return s;
}

// ---- the slice ----

/// One point of the slice.
struct SlicePoint {
  double a = 0.0, b = 0.0;  ///< its two coordinates (states axes[0], axes[1])
  double value = 0.0, state_reward = 0.0;
  std::vector<double> u, w;  ///< the greedy control and the scheme's worst disturbance
  /// Row gain_row of the input gain the policy uses and of the plant's exact one, per control
  /// (empty for a model-free scheme).
  std::vector<double> model_gain, exact_gain;
  double gain_error = std::nan("");  ///< ‖G_used − G_exact‖ / ‖G_exact‖ (Frobenius); NaN: none
};

struct DiagnosisSlice {
  std::array<int, 2> axes{};                      ///< the state indices: kAngle, kAngle + 1
  std::array<std::array<double, 2>, 2> ranges{};  ///< [lo, hi] of each, the critic grid's
  int size = 0;                                   ///< points per axis
  std::string gain_source = "none";               ///< "model", "exact" or "none" (model-free)
  int gain_row = -1;  ///< the state whose row of ∂f/∂u is largest at the goal (-1: none)
  std::vector<SlicePoint> points;  ///< size × size, axes[0]'s index outer
};

/// Coordinate i of `size` from lo to hi, both included.
inline double slice_coordinate(const std::array<double, 2>& range, int i, int size) {
  return range[0] + (range[1] - range[0]) * i / std::max(size - 1, 1);
}

template <class Learner>
SlicePoint slice_point(const Learner& learner, const typename Learner::State& x,
                       const DiagnosisSlice& s) {
  using Plant = typename Learner::Plant;
  SlicePoint p;
  p.a = x[s.axes[0]];
  p.b = x[s.axes[1]];
  p.value = learner.value(x);
  p.state_reward = learner.task().state_reward(x);
  const auto [u, w] = learner.greedy_action(x);
  p.u.assign(u.data(), u.data() + u.size());
  p.w.assign(w.data(), w.data() + w.size());
  if (s.gain_row < 0) return p;
  const auto exact =
      plant::plant_jacobians(learner.task().plant, x, plant::ControlOf<Plant>::Zero(),
                             plant::DisturbanceOf<Plant>::Zero())
          .dfdu;
  const auto used = learner.input_gain(x);
  for (int j = 0; j < Learner::m; ++j) {
    p.model_gain.push_back(used(s.gain_row, j));
    p.exact_gain.push_back(exact(s.gain_row, j));
  }
  if (exact.norm() > 0) p.gain_error = (used - exact).norm() / exact.norm();
  return p;
}

/// The slice of the file comment with `size` points per axis.
template <class Learner>
DiagnosisSlice diagnosis_slice(const Learner& learner, int size) {
  using Task = std::decay_t<decltype(learner.task())>;
  using Plant = typename Learner::Plant;
  static_assert(Task::kAngle + 1 < Learner::n, "diagnose needs a state after the angle");
  DiagnosisSlice s;
  s.axes = {Task::kAngle, Task::kAngle + 1};
  s.size = size;
  for (int k = 0; k < 2; ++k)
    s.ranges[k] = {learner.critic().axes()[s.axes[k]].lo, learner.critic().axes()[s.axes[k]].hi};
  const auto goal = learner.task().start_at(0.0);
  const learn::LearnerSettings& settings = learner.settings();
  if (learn::is_value_gradient(settings.scheme)) {
    s.gain_source = settings.input_gain == learn::InputGain::kLearnedModel && learner.model()
                        ? "model"
                        : "exact";
    const auto g =
        plant::plant_jacobians(learner.task().plant, goal, plant::ControlOf<Plant>::Zero(),
                               plant::DisturbanceOf<Plant>::Zero());
    g.dfdu.rowwise().norm().maxCoeff(&s.gain_row);
  }
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      auto x = goal;
      x[s.axes[0]] = slice_coordinate(s.ranges[0], i, size);
      x[s.axes[1]] = slice_coordinate(s.ranges[1], j, size);
      s.points.push_back(slice_point(learner, x, s));
    }
  return s;
}

/// The median and the largest relative error of the policy's input gain over the slice (NaN
/// for a model-free scheme).
struct GainComparison {
  double median = std::nan(""), max = std::nan("");
};
inline GainComparison gain_comparison(const DiagnosisSlice& s) {
  std::vector<double> e;
  for (const SlicePoint& p : s.points)
    if (std::isfinite(p.gain_error)) e.push_back(p.gain_error);
  GainComparison g;
  if (e.empty()) return g;
  std::sort(e.begin(), e.end());
  const size_t h = e.size() / 2;
  g.median = e.size() % 2 ? e[h] : 0.5 * (e[h - 1] + e[h]);
  g.max = e.back();
  return g;
}

/// max − min of the state reward over the slice.
inline double reward_spread(const DiagnosisSlice& s) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SlicePoint& p : s.points) {
    lo = std::min(lo, p.state_reward);
    hi = std::max(hi, p.state_reward);
  }
  return s.points.empty() ? 0.0 : hi - lo;
}

/// S_i(0.5 u_max) of each control (NaN for one without a bound).
template <class Task>
std::vector<double> half_bound_costs(const Task& task) {
  std::vector<double> out;
  for (const auto& c : task.control_cost) {
    const double bound = problem::cost_bound(c);
    out.push_back(std::isfinite(bound) ? c.cost(0.5 * bound) : std::nan(""));
  }
  return out;
}

/// The critic's normalised rate η E|φ|²: eta itself under eta_rule feature_energy, eta times
/// the critic grid's mean feature energy `energy` (approx::mean_feature_energy) under fixed.
inline double normalized_eta(const learn::LearnerSettings& s, double energy) {
  return s.eta_rule == learn::EtaRule::kFeatureEnergy ? s.eta : s.eta * energy;
}

}  // namespace rrl::study
