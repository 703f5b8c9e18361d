#pragma once
/// \file
/// The one-line hints `diagnose` prints where a known cause of not learning shows in what
/// study/diagnosis.h measured (diagnosis_hints): (a) the disturber at its bound in most learning
/// steps, (b) the controls at theirs in most greedy steps, (c) a control cost that outweighs the
/// state reward, (d) a critic rate outside the band that learned, (e) a learned input gain far
/// from the exact one, (f) most learning trials failing, (g) learning trials that stay far from
/// the goal the greedy ones reach, (h) exploration noise larger than half a channel's bound,
/// (i) greedy trials that neither fail nor reach the goal (a local optimum short of it).

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "rrl/io/format.h"
#include "rrl/study/diagnosis.h"

namespace rrl::study {

/// Hint (d): the critic's normalised rate outside the band that learned; none inside it.
inline std::optional<std::string> critic_rate_hint(const learn::LearnerSettings& s, double energy) {
  const double normalized = normalized_eta(s, energy);
  if (normalized >= kEtaBandLow && normalized <= kEtaBandHigh) return std::nullopt;
  const char* link = "(docs/TUTORIAL.md#the-critics-learning-rate)";
  if (s.eta_rule == learn::EtaRule::kFeatureEnergy)
    return io::formatted(
        "the critic's rate eta = %.3g under eta_rule feature_energy is outside the "
        "band %g-%g that learned %s",
        s.eta, kEtaBandLow, kEtaBandHigh, link);
  return io::formatted(
      "the critic's rate eta = %.3g under eta_rule fixed is eta E|phi|^2 = %.3g on "
      "this grid, outside the band %g-%g that learned %s",
      s.eta, normalized, kEtaBandLow, kEtaBandHigh, link);
}

/// Hints (a), (b) and (f): the disturber or the controls at their bounds, trials that fail.
inline std::vector<std::string> trial_hints(const ModeSummary& learning,
                                            const ModeSummary& greedy) {
  std::vector<std::string> hints;
  const double w = largest_finite(learning.saturation.w_fractions());
  if (w > kSaturatedShare)
    hints.push_back(
        io::formatted("the disturber sits at its bound in %.0f%% of the learning steps: "
                      "it outpushes the controls; lower w_max or raise gamma "
                      "(robust-rule prints the rule's values)",
                      100 * w));
  const double u = largest_finite(greedy.saturation.u_fractions());
  if (u > kSaturatedShare)
    hints.push_back(
        io::formatted("the controls sit at their bound in %.0f%% of the greedy steps", 100 * u));
  const int failures = learning.ended.at("failure");
  if (learning.trials > 0 && failures > kFailedShare * learning.trials)
    hints.push_back(
        io::formatted("most learning trials end by failure (%d of %d)", failures, learning.trials));
  return hints;
}

/// Hint (g): the learning trials far from the goal that the greedy ones reach: what acts only
/// while learning (the disturber of a `robust` scheme, the exploration noise) keeps the plant
/// away, so the critic never learns the goal's neighbourhood (a disturber that outpushes the
/// controls without sitting at its bound, as a saturating cost's does).
inline std::optional<std::string> learning_gap_hint(const ModeSummary& learning,
                                                    const ModeSummary& greedy, double success_time,
                                                    bool robust) {
  if (!(greedy.mean_t_up > kGreedyUpShare * success_time &&
        learning.mean_t_up < kLearningGapShare * greedy.mean_t_up))
    return std::nullopt;
  std::string what =
      "the exploration noise keeps the plant from the goal while it learns; "
      "lower sigma_u";
  if (robust) {
    std::vector<double> share;
    const Saturation& w = learning.saturation;
    for (size_t j = 0; j < w.w_max.size(); ++j) share.push_back(w.w_means()[j] / w.w_max[j]);
    const double push = largest_finite(share);
    what =
        (std::isfinite(push) ? io::formatted("the disturber (mean |w| %.0f%% of w_max)", 100 * push)
                             : std::string("the disturber")) +
        " or the exploration noise keeps the plant from the goal while it learns; raise gamma "
        "or lower w_max (robust-rule prints the rule's values)";
  }
  return io::formatted("the learning trials stay up %.2f s on average against %.2f s greedy: ",
                       learning.mean_t_up, greedy.mean_t_up) +
         what;
}

/// Hint (i): most greedy trials stall (end by time without success) and settle short of the
/// goal: the greedy policy keeps to a local optimum of V (a swing that never goes over, a ball
/// held off the centre) that no bound, noise or rate above explains.
inline std::optional<std::string> stall_hint(const ModeSummary& greedy, double goal_reward,
                                             double spread) {
  const double gap = goal_reward - greedy.mean_settled_reward;
  if (!(greedy.trials > 0 && greedy.stalled > kStalledShare * greedy.trials &&
        gap > kStallGap * spread))
    return std::nullopt;
  return io::formatted(
      "%d of %d greedy trials stall short of the goal (no failure, no success): over their last "
      "quarter the state reward is %.3g on average against the goal's %.3g (a spread of %.3g), "
      "a local optimum of V; learn longer or with a finer value grid where they settle "
      "(docs/TUTORIAL.md#13-reading-the-diagnostics)",
      greedy.stalled, greedy.trials, greedy.mean_settled_reward, goal_reward + 0.0, spread);
}

/// Hint (c): a control whose cost at half its bound outweighs the state reward's spread.
inline std::vector<std::string> control_cost_hints(const std::vector<double>& half_bound_costs,
                                                   double spread) {
  std::vector<std::string> hints;
  for (size_t i = 0; i < half_bound_costs.size(); ++i) {
    const double s = half_bound_costs[i];
    if (!(std::isfinite(s) && s > 0.5 * spread)) continue;
    const std::string which = half_bound_costs.size() > 1 ? io::formatted("control %zu: ", i) : "";
    hints.push_back(which +
                    io::formatted("the control cost exceeds the state reward over the useful "
                                  "range: S(0.5 u_max) = %.3g per second against a "
                                  "state-reward spread of %.3g",
                                  s, spread));
  }
  return hints;
}

/// Hint (e): the learned model's input gain far from the plant's.
inline std::optional<std::string> gain_hint(const GainComparison& g) {
  if (!(g.median > kGainErrorLimit)) return std::nullopt;
  return io::formatted(
      "the learned model's input gain is off by %.0f%% (median) from the exact one: "
      "try --input-gain exact",
      100 * g.median);
}

/// Hint (h): exploration noise σ (in the action's units, noise = on_action) above half of a
/// channel's bound: the noisy action then sits at the bound and says nothing about the gain.
inline std::vector<std::string> noise_hints(double sigma, const std::vector<double>& bounds,
                                            const char* channel, const char* setting) {
  std::vector<std::string> hints;
  for (size_t i = 0; i < bounds.size(); ++i)
    if (std::isfinite(bounds[i]) && sigma > kSaturatedShare * bounds[i])
      hints.push_back(
          io::formatted("the exploration noise %s = %g is %.3g times the bound of %s%zu "
                        "(%g): scale it to the actuator (--setting %s=...)",
                        setting, sigma, sigma / bounds[i], channel, i, bounds[i], setting));
  return hints;
}

/// The bounds of a task's cost channels (+∞ for none).
template <class Costs>
std::vector<double> channel_bounds(const Costs& costs) {
  std::vector<double> out;
  for (const auto& c : costs) out.push_back(problem::cost_bound(c));
  return out;
}

/// Every hint of the file comment for `learner` (the controller), its slice and its trials, in
/// the order (a), (b), (f), (g), (i), (c), (d), (e), (h).
template <class Learner>
std::vector<std::string> diagnosis_hints(const Learner& learner, const DiagnosisSlice& slice,
                                         const ModeSummary& learning, const ModeSummary& greedy) {
  const auto& task = learner.task();
  std::vector<std::string> hints = trial_hints(learning, greedy);
  if (auto h = learning_gap_hint(learning, greedy, task.success_time,
                                 learn::is_robust(learner.settings().scheme)))
    hints.push_back(*h);
  const double spread = reward_spread(slice);
  if (auto h = stall_hint(greedy, task.state_reward(problem::goal_state(task)), spread))
    hints.push_back(*h);
  for (std::string& h : control_cost_hints(half_bound_costs(task), spread))
    hints.push_back(std::move(h));
  if (auto h = critic_rate_hint(learner.settings(), approx::mean_feature_energy(learner.critic())))
    hints.push_back(*h);
  if (auto h = gain_hint(gain_comparison(slice))) hints.push_back(*h);
  const learn::LearnerSettings& st = learner.settings();
  for (std::string& h : noise_hints(st.sigma_u, channel_bounds(task.control_cost), "u", "sigma_u"))
    hints.push_back(std::move(h));
  if (learn::is_robust(st.scheme))
    for (std::string& h :
         noise_hints(st.sigma_w, channel_bounds(task.disturbance_cost), "w", "sigma_w"))
      hints.push_back(std::move(h));
  return hints;
}

}  // namespace rrl::study
