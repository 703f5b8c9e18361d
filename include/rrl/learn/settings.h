#pragma once
/// \file
/// The settings of a learner, described once: visit_settings() lists every field with its name,
/// meaning and rule, and validation, the JSON forms (io/settings.h), `--setting NAME=VALUE` and
/// the reports' settings tables are all written over that one list. Adding a setting is one
/// member and one line of visit_settings().

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "rrl/learn/trial.h"
#include "rrl/plant/rk4.h"

namespace rrl::learn {

/// The four learning schemes of section 4.2.
enum class Scheme {
  kActorDisturberCritic,   ///< "adc": model-free, robust (3.11-3.14)
  kActorCritic,            ///< "ac": model-free, standard
  kValueGradientRobust,    ///< "vg-robust": value gradient with disturber (3.20, 3.21)
  kValueGradientStandard,  ///< "vg-standard": value gradient, γ = ∞, no disturbance
};
inline bool is_robust(Scheme s) {
  return s == Scheme::kActorDisturberCritic || s == Scheme::kValueGradientRobust;
}
inline bool is_value_gradient(Scheme s) {
  return s == Scheme::kValueGradientRobust || s == Scheme::kValueGradientStandard;
}

/// Where the value-gradient policies take the input gain ∂f/∂u from.
enum class InputGain {
  kLearnedModel,  ///< ∂f̂/∂u of the online dynamics model at u = 0, through Jets (D.9)
  kExact,         ///< the plant's own ∂f/∂u through Jets (plant_jacobians)
};

/// The output functions s_u, s_w of the actor and disturber (3.11, 3.12).
enum class ActorOutput {
  kGreedyInverse,  ///< s = S'⁻¹ (Ω'⁻¹): u = (1/2R)(A_u + n) for a quadratic cost (4.6, 4.7)
  kIdentity,       ///< s = identity: u = A_u + n (the linear case of 4.1)
};

/// Where the exploration noise enters (section 4, "Exploration strategy";
/// docs/DEVIATIONS.md#noise has why rrl does not use the printed form).
enum class NoisePlacement {
  /// u = s_u(z + n), as printed in (3.11, 3.12, D.5, D.6): σ is in the units of s_u's input.
  kInsideOutput,
  /// u = s_u(z + S''(0) n): σ is the size of the perturbation of the action itself near the
  /// centre of s_u (s_u'(0) = 1/S''(0)), e.g. a torque [N·m] or a force [N]; a saturating
  /// output still keeps the action in its range. For a quadratic cost this is s_u(z) + n; for
  /// identity outputs (4.1) the two placements are the same.
  kOnAction,
};

/// How the setting `eta` gives the critic's learning rate η (3.9).
enum class EtaRule {
  kFixed,  ///< η = eta, whatever the critic's grid (the paper's recipes)
  /// η = eta / E|φ|², E|φ|² the critic's mean feature energy over its box
  /// (approx/feature_energy.h): a TD step then moves V by about eta κ δ at a typical state on
  /// any grid, so one eta serves grids of any size and dimension (docs/TUTORIAL.md
  /// #the-critics-learning-rate). The pendulum's η = 10 is eta = 1.62 under this rule.
  kFeatureEnergy,
};

/// The names of an enum's values in files and on the command line, in declaration order.
template <class E>
struct Choices;
template <>
struct Choices<Scheme> {
  static constexpr std::array<std::pair<Scheme, const char*>, 4> kNames{
      {{Scheme::kActorDisturberCritic, "adc"},
       {Scheme::kActorCritic, "ac"},
       {Scheme::kValueGradientRobust, "vg-robust"},
       {Scheme::kValueGradientStandard, "vg-standard"}}};
};
template <>
struct Choices<InputGain> {
  static constexpr std::array<std::pair<InputGain, const char*>, 2> kNames{
      {{InputGain::kExact, "exact"}, {InputGain::kLearnedModel, "model"}}};
};
template <>
struct Choices<ActorOutput> {
  static constexpr std::array<std::pair<ActorOutput, const char*>, 2> kNames{
      {{ActorOutput::kIdentity, "identity"}, {ActorOutput::kGreedyInverse, "greedy_inverse"}}};
};
template <>
struct Choices<NoisePlacement> {
  static constexpr std::array<std::pair<NoisePlacement, const char*>, 2> kNames{
      {{NoisePlacement::kOnAction, "on_action"}, {NoisePlacement::kInsideOutput, "inside_output"}}};
};

template <>
struct Choices<EtaRule> {
  static constexpr std::array<std::pair<EtaRule, const char*>, 2> kNames{
      {{EtaRule::kFixed, "fixed"}, {EtaRule::kFeatureEnergy, "feature_energy"}}};
};

template <class E>
const char* choice_name(E value) {
  for (const auto& [e, name] : Choices<E>::kNames)
    if (e == value) return name;
  return "?";
}
/// The accepted names as `"a" or "b"`, or `"a", "b" or "c"`.
template <class E>
std::string choice_list() {
  std::string text;
  const auto& names = Choices<E>::kNames;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += std::string("\"") + names[i].second + "\"";
  }
  return text;
}
/// Whether `text` names a value of E; the value into *value if so.
template <class E>
bool find_choice(const std::string& text, E* value) {
  for (const auto& [e, name] : Choices<E>::kNames)
    if (text == name) {
      *value = e;
      return true;
    }
  return false;
}
/// The value named `text`; throws std::invalid_argument("\"<what>\" must be ...") otherwise.
template <class E>
E parse_choice(const std::string& text, const std::string& what) {
  E value;
  if (find_choice(text, &value)) return value;
  throw std::invalid_argument("\"" + what + "\" must be " + choice_list<E>());
}

inline const char* scheme_name(Scheme s) { return choice_name(s); }
/// Parses "adc", "ac", "vg-robust", "vg-standard"; throws std::invalid_argument("unknown
/// scheme 'x' (known: adc, ac, vg-robust, vg-standard)") otherwise (the names of Choices).
inline Scheme parse_scheme(const std::string& s) {
  Scheme scheme;
  if (find_choice(s, &scheme)) return scheme;
  std::string known;
  for (const auto& choice : Choices<Scheme>::kNames)
    known += (known.empty() ? "" : ", ") + std::string(choice.second);
  throw std::invalid_argument("unknown scheme '" + s + "' (known: " + known + ")");
}

/// What a setting is: its name in files, on the command line and in reports, what it means,
/// and the rule its value obeys.
struct SettingInfo {
  enum class Rule { kNone, kFinite, kPositive, kNonnegative };
  const char* name;
  const char* meaning;
  Rule rule = Rule::kNone;
  /// Written to controller files and summaries (false: a safety limit of the simulation, not
  /// part of what was learned).
  bool in_files = true;
  /// `--setting NAME=VALUE` may change it (false: another flag or the program decides).
  bool settable = true;
  /// Files written before the setting existed lack it: they mean this value (as `--setting`
  /// text); null for a setting every file has.
  const char* if_absent = nullptr;
};

/// The default `eta` under EtaRule::kFeatureEnergy: the middle of the band 2-4 that learned on the
/// DC-motor, pendulum and cart-pole grids (analysis/eta_rule_study.py; docs/TUTORIAL.md
/// #the-critics-learning-rate has the table).
inline constexpr double kDefaultNormalizedEta = 3.0;

/// Settings of a learner. The member defaults are rrl's best measured settings, what a plant of
/// one's own gets: the pendulum's of 4.2.1 with rrl's noise placement, the disturbance noise σ_w
/// = 0.5 and a value-gradient critic charged for the greedy actions (docs/DEVIATIONS.md#noise,
/// #sigma_w, #charge_noise), and the critic's rate by the rule that transfers between grids
/// (eta_rule). The paper's printed values (σ_w = 1.5, the noise charged) are in each paper
/// recipe's printed_settings (include/rrl/recipes/).
struct LearnerSettings {
  Scheme scheme = Scheme::kValueGradientRobust;
  InputGain input_gain = InputGain::kLearnedModel;
  ActorOutput actor_output = ActorOutput::kGreedyInverse;
  NoisePlacement noise = NoisePlacement::kOnAction;
  double dt = plant::kPaperTimeStep;
  double tau = 1.5;
  double kappa = 0.1;
  EtaRule eta_rule = EtaRule::kFeatureEnergy;
  double eta = kDefaultNormalizedEta;
  double eta_u = 5.0;
  double eta_w = 5.0;
  double eta_model = 10.0;
  double tau_n = 0.2;
  double sigma_u = 2.0;
  double sigma_w = 0.5;
  bool modulate_noise = true;
  bool charge_noise = false;
  double v0 = -2.0;
  double v1 = 0.0;
  double initial_value = 0.0;
  double state_bound = 1e6;

  /// Throws std::invalid_argument naming the first bad setting.
  void validate() const;
};

/// Calls visit(info, field) for every setting of `s` (LearnerSettings or const LearnerSettings),
/// in this order. The one list of the settings.
template <class Settings, class Visitor>
void visit_settings(Settings& s, Visitor&& visit) {
  using R = SettingInfo::Rule;
  visit(SettingInfo{"scheme", "learning scheme (section 4.2); --scheme sets it", R::kNone, true,
                    false},
        s.scheme);
  visit(SettingInfo{"input_gain", "value gradient: where ∂f/∂u comes from (learned model, D.9)"},
        s.input_gain);
  visit(SettingInfo{"actor_output", "output functions s_u, s_w of actor and disturber (3.11)"},
        s.actor_output);
  visit(SettingInfo{"noise", "where the exploration noise enters the action"}, s.noise);
  visit(SettingInfo{"dt", "Δt of plant (RK4) and learning (Euler) [s]", R::kPositive}, s.dt);
  visit(SettingInfo{"tau", "τ, time constant of evaluation (3.2) [s]", R::kPositive}, s.tau);
  visit(SettingInfo{"kappa", "κ, eligibility-trace time constant (3.10) [s]", R::kPositive},
        s.kappa);
  // Files written before eta_rule existed held the rate itself.
  visit(SettingInfo{"eta_rule",
                    "how eta sets the critic's rate: fixed (η = eta) or "
                    "feature_energy (η = eta / E|φ|²)",
                    R::kNone, true, true, "fixed"},
        s.eta_rule);
  visit(SettingInfo{"eta", "η (3.9), or η E|φ|² under eta_rule = feature_energy", R::kNonnegative},
        s.eta);
  visit(SettingInfo{"eta_u", "η_u, actor learning rate (3.13)", R::kNonnegative}, s.eta_u);
  visit(SettingInfo{"eta_w", "η_w, disturber learning rate (3.14)", R::kNonnegative}, s.eta_w);
  visit(SettingInfo{"eta_model", "η_M, dynamics-model learning rate (D.8)", R::kNonnegative},
        s.eta_model);
  visit(SettingInfo{"tau_n", "τ_n, exploration-noise time constant [s]", R::kPositive}, s.tau_n);
  visit(
      SettingInfo{"sigma_u", "σ_u⁰, control noise size (maximum when modulated)", R::kNonnegative},
      s.sigma_u);
  visit(SettingInfo{"sigma_w", "σ_w⁰, disturbance noise size", R::kNonnegative}, s.sigma_w);
  visit(SettingInfo{"modulate_noise", "σ modulated by V between V0 and V1 (4.2.1)"},
        s.modulate_noise);
  // Value gradient: whether q charges the actions with their noise (3.3 as printed) or the
  // greedy actions; the model-free schemes always charge the actions taken, since their updates
  // (3.13, 3.14) need the cost of the perturbation (docs/DEVIATIONS.md#charge_noise).
  visit(SettingInfo{"charge_noise", "value gradient: the reward charges the noisy actions"},
        s.charge_noise);
  visit(SettingInfo{"v0", "V0, minimal level of expected reward (4.2.1)", R::kFinite}, s.v0);
  visit(SettingInfo{"v1", "V1, maximal level of expected reward (4.2.1)", R::kFinite}, s.v1);
  // Every critic weight; the NGnet's bases sum to 1, so V ≡ initial_value. 4.2.1 prints v = 0.
  visit(SettingInfo{"initial_value", "the critic's V before learning", R::kFinite, true, true, "0"},
        s.initial_value);
  // A state component beyond ±state_bound counts as divergence, like NaN: the plant's model is
  // meaningless there and the features' window arithmetic would overflow.
  visit(SettingInfo{"state_bound", "divergence limit of every state component", R::kPositive, false,
                    false},
        s.state_bound);
}

/// Throws std::invalid_argument("setting <name> must be ...") unless `value` obeys `info.rule`.
inline void check_setting(const SettingInfo& info, double value) {
  using R = SettingInfo::Rule;
  const char* what = nullptr;
  if (info.rule == R::kPositive && !(std::isfinite(value) && value > 0.0))
    what = "finite and > 0";
  else if (info.rule == R::kNonnegative && !(std::isfinite(value) && value >= 0.0))
    what = "finite and >= 0";
  else if (info.rule == R::kFinite && !std::isfinite(value))
    what = "finite";
  if (what) throw std::invalid_argument(std::string("setting ") + info.name + " must be " + what);
}

inline void LearnerSettings::validate() const {
  visit_settings(*this, [](const SettingInfo& info, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) check_setting(info, value);
  });
  if (!(kappa > dt)) throw std::invalid_argument("setting kappa must be > dt");
  if (modulate_noise && !(v1 > v0)) throw std::invalid_argument("setting v1 must be > v0");
}

/// The longest eligibility trace, in steps: κ ≤ 1e6 dt (the paper's is κ = 0.1 s = 10 steps).
/// The trace decays by λ = 1 - dt/κ per step (trace.h): for κ/dt beyond ~1e15 λ rounds to 1,
/// and well before that its fold interval overflows an int.
inline constexpr long kMaxKappaSteps = 1'000'000;

/// Throws std::invalid_argument("<where>: ...") unless a trial of `duration` seconds takes at
/// most kMaxTrialSteps steps of `dt`.
inline void check_trial_steps(double duration, double dt, const std::string& where) {
  if (duration / dt <= static_cast<double>(kMaxTrialSteps)) return;
  char text[160];
  std::snprintf(text, sizeof text, "a trial of %g s takes more than %ld steps of dt = %g s",
                duration, kMaxTrialSteps, dt);
  throw std::invalid_argument(where + ": " + text);
}

/// The checks of settings for a problem beyond LearnerSettings::validate(): the step counts of
/// its trials and the length of the eligibility trace (both counted in int). The learner's
/// constructor runs them, so a program that learns and the reader of the controller files it
/// writes apply the same rules.
template <class Problem>
void check_step_counts(const Problem& problem, const LearnerSettings& s, const std::string& where) {
  check_trial_steps(std::max(problem.trial_duration, problem.terminal_duration), s.dt,
                    where + " dt");
  if (s.kappa <= static_cast<double>(kMaxKappaSteps) * s.dt) return;
  char text[160];
  std::snprintf(text, sizeof text, "kappa = %g s is more than %ld steps of dt = %g s", s.kappa,
                kMaxKappaSteps, s.dt);
  throw std::invalid_argument(where + ": " + text);
}

}  // namespace rrl::learn
