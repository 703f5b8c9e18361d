// own_plant: robust reinforcement learning on a plant rrl does not ship, through the installed
// package only (docs/TUTORIAL.md): the plant and its Jacobians through Jets, its swing-up problem
// and recipe; robust (γ finite) and standard (γ = ∞) value-gradient controllers and the heaviest
// pendulum each swings up; flags, progress, errors and exit codes through rrl::cli (rrl/cli/).
//
//   own_plant [--controllers K] [--trials N] [--seed S] [--threads J] [--quiet] [--gamma G]
//             [--set NAME=VALUE]... [--exact-gain] [--expect-robust-wins] [--record FILE]
// --record also writes the results as JSON, with rrl's provenance (rrl/io/provenance.h: which
// rrl, built how, and this command line) and the settings each scheme learned with.
// Exit codes: rrl::cli's (0 done, 2 bad input, 1 a failed write), and 4 when the Jacobians
// disagree or, with --expect-robust-wins, the robust controllers tolerate no larger mass.

#include <cmath>
#include <limits>
#include <numeric>

#include "rrl/cli/assignments.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/cli/program.h"
#include "rrl/cli/validators.h"
#include "rrl/io/files.h"
#include "rrl/io/format.h"
#include "rrl/io/output.h"
#include "rrl/io/provenance.h"
#include "rrl/io/settings.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/jacobian_check.h"
#include "rrl/problem/problem.h"
#include "rrl/random.h"
#include "rrl/run/cluster.h"
#include "rrl/search/robustness.h"
#include "rrl/study/run_report.h"

namespace own {

using rrl::reward::kPi;

/// m l² θ̈ = -μ θ̇ + m g l sin θ + b(θ) u + w with b(θ) = b0 (1 + c cos θ): the torque per unit
/// command is largest upright (θ = 0). Input-affine in u and w, as the value-gradient policies
/// need; θ is not wrapped (the problem ends a trial on over-rotation).
struct LinkagePendulum {
  static constexpr int kStates = 2, kControls = 1, kDisturbances = 1;
  static constexpr const char* kName = "linkage_pendulum";
  double m = 1.0, l = 1.0, g = 9.8, mu = 0.01, b0 = 2.0, c = 0.5;

  static std::array<bool, 2> periodic() { return {true, false}; }
  static std::array<const char*, 2> state_names() { return {"theta", "theta_dot"}; }
  static auto parameters() {
    using P = LinkagePendulum;
    return std::array<rrl::plant::Parameter<P>, 6>{
        {{"m", "kg", "pendulum mass", &P::m, 0.0, false},
         {"l", "m", "pendulum length", &P::l, 0.0, false},
         {"g", "m/s^2", "gravity", &P::g, 0.0, true},
         {"mu", "N*m*s/rad", "friction", &P::mu, 0.0, true},
         {"b0", "N*m", "mean gain", &P::b0, 0.0, false},
         {"c", "1", "gain modulation (< 1)", &P::c, 0.0, true}}};
  }
  /// For T = double and ceres::Jet: constants meet T only through *, + and - (plant.h).
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    using std::cos;
    using std::sin;
    const double inv_ml2 = 1.0 / (m * l * l);
    xdot[0] = x[1];
    xdot[1] = (g / l) * sin(x[0]) - (mu * inv_ml2) * x[1] +
              (b0 * inv_ml2) * (1.0 + c * cos(x[0])) * u[0] + w[0];
  }
};

/// The pendulum's swing-up (section 4.2): q = (cos θ - 1) - R u² + γ² w², R = 0.05; 20 s
/// trials from θ(0) ~ U(-π, π); |θ| > 5π ends one with r = -2 for 0.5 s; t_up counts |θ| < π/4;
/// a test from rest at 5π/6 succeeds when t_up > 5 s.
struct LinkageSwingUp {
  using Plant = LinkagePendulum;
  static constexpr const char* kName = "linkage_swing_up";
  Plant plant;
  std::array<rrl::reward::QuadraticCost, 1> control_cost{{{0.05}}}, disturbance_cost{{{0.25}}};
  double trial_duration = 20.0, over_rotation = 5 * kPi, up_angle = kPi / 4;
  double terminal_reward = -2.0, terminal_duration = 0.5;
  double success_time = 5.0, test_angle = 5 * kPi / 6;

  static constexpr bool kHasGamma = true;  ///< Ω(w) = γ² w²; γ = ∞: the standard policy
  double gamma() const { return std::sqrt(disturbance_cost[0].weight); }
  void set_gamma(double g) { disturbance_cost[0].weight = g * g; }
  double state_reward(const Eigen::Vector2d& x) const { return std::cos(x[0]) - 1.0; }
  bool failed(const Eigen::Vector2d& x) const { return std::abs(x[0]) > over_rotation; }
  bool up(const Eigen::Vector2d& x) const {
    return std::abs(rrl::problem::wrap_angle(x[0])) < up_angle;
  }
  template <class Rng>
  Eigen::Vector2d initial_state(Rng& rng) const {
    return {rrl::uniform(rng, -kPi, kPi), 0.0};
  }
  Eigen::Vector2d start_at(double theta0) const { return {theta0, 0.0}; }
  void validate() const {
    rrl::plant::validate_parameters(plant);  // parameters()' lower bounds; c >= 1 stalls the motor
    if (!(plant.c < 1.0)) throw std::invalid_argument("linkage_pendulum: parameter c must be < 1");
    control_cost[0].validate();
    disturbance_cost[0].validate();
  }
};

/// How it is learned: 21×21 NGnet bases over (θ, θ̇) and a 4×4×2 model over (θ, θ̇, u), the
/// pendulum's of 4.2, and the settings of 4.2.1: LearnerSettings' defaults with the pendulum's
/// printed η = 10 held fixed, as on the pendulum's own grid (examples/dc_motor/ learns with the
/// default rate rule instead, docs/TUTORIAL.md#the-critics-learning-rate).
struct LinkageSwingUpRecipe {
  using Problem = LinkageSwingUp;
  static rrl::learn::NGnetArchitecture architecture() {
    rrl::learn::NGnetArchitecture a;
    a.value_grid = {{-kPi, kPi, 21, true}, {-2 * kPi, 2 * kPi, 21, false}};
    a.model_grid = {{-kPi, kPi, 4, true}, {-2 * kPi, 2 * kPi, 4, false}, {-10.0, 10.0, 2, false}};
    return a;
  }
  static rrl::learn::LearnerSettings default_settings(rrl::learn::Scheme scheme) {
    rrl::learn::LearnerSettings s;
    s.scheme = scheme;
    s.eta_rule = rrl::learn::EtaRule::kFixed;
    s.eta = 10.0;
    return s;
  }
};

/// The library's Jacobian check (rrl/plant/jacobian_check.h) at points (θ, θ̇, u, w) where every
/// term acts: the Jets' f is the double f bit for bit, and the Jacobians equal central
/// differences.
rrl::plant::JacobianCheck check_plant(const LinkagePendulum& plant) {
  using V1 = Eigen::Matrix<double, 1, 1>;
  return rrl::plant::check_jacobians<LinkagePendulum>(
      plant, {{Eigen::Vector2d(0, 0), V1(0), V1(0)},
              {Eigen::Vector2d(2 * kPi / 3, -1.5), V1(3), V1(0.2)},
              {Eigen::Vector2d(kPi, 4), V1(-7), V1(-1)},
              {Eigen::Vector2d(-1, 2), V1(0.5), V1(0)}});
}

struct Options {
  rrl::study::LearningRun learn{200, 3, 1, 1, false};  // trials, controllers, seed, threads, quiet
  double gamma = 0.5;
  std::vector<rrl::recipes::ParameterValue> set;  // --set NAME=VALUE
  bool exact_gain = false, expect_robust_wins = false;
  std::string record;  // --record FILE: empty for none
};

/// Learns one scheme's controllers and prints, for each, the heaviest m in [1, 20] kg it swings
/// up from 5π/6 (Table 1's test; 0 when not even m = 1, or when its learning diverged) beside
/// the input gain its policy uses upright and hanging (the plant's: 3 and 1). Returns their mean;
/// `record` gets the scheme's settings and masses.
double mean_heaviest(LinkageSwingUp task, rrl::learn::Scheme scheme, double gamma, const Options& o,
                     nlohmann::json* record) {
  task.set_gamma(gamma);
  rrl::learn::LearnerSettings settings = LinkageSwingUpRecipe::default_settings(scheme);
  settings.input_gain =
      o.exact_gain ? rrl::learn::InputGain::kExact : rrl::learn::InputGain::kLearnedModel;
  const std::string name = rrl::learn::scheme_name(scheme);
  rrl::study::Progress progress("own_plant " + name, 1L * o.learn.trials * o.learn.controllers,
                                o.learn.quiet);
  const auto learned =
      rrl::learn::learn_controllers(task, LinkageSwingUpRecipe::architecture(), settings,
                                    rrl::study::learn_options(o.learn, progress));
  const rrl::study::RunReport report(learned);
  report.print_diverged("own_plant");
  std::vector<double> max_m(learned.size(), 0.0);
  std::vector<std::string> rows(learned.size());
  const int threads = rrl::study::thread_count(o.learn.threads);
  rrl::parallel_for(static_cast<int>(report.finished().size()), threads, [&](int i) {
    const int k = report.finished()[i];
    const auto& learner = *learned[k].learner;
    // The heaviest m up to which it swings up without a gap, from the nominal m up to 20 m;
    // a controller that fails at the nominal m has no maximum (found = false): 0 kg.
    const rrl::search::BoundarySearchOptions range{task.plant.m, 20 * task.plant.m};
    const auto r = rrl::search::max_parameter(learner, "m", task.test_angle, range);
    max_m[k] = r.found ? r.value : 0.0;
    rows[k] = rrl::io::formatted(
        "  %4llu %8.2f s %7.3f %7.3f %8.3f\n", static_cast<unsigned long long>(learned[k].seed),
        rrl::study::mean_of_last(learned[k].t_up, 50), learner.input_gain({0.0, 0.0})(1, 0),
        learner.input_gain({kPi, 0.0})(1, 0), max_m[k]);
  });
  const double mean = std::accumulate(max_m.begin(), max_m.end(), 0.0) / max_m.size();
  std::string text = rrl::io::formatted(
      "%s (gamma = %g):\n  seed learn t_up   b^(0)  b^(pi)    max m\n", name.c_str(), gamma);
  for (const std::string& row : rows) text += row;
  rrl::study::print_result(text + rrl::io::formatted("  mean max m %.3f kg\n\n", mean));
  (*record)[name] = {{"gamma", rrl::io::inf_or_number(gamma)},
                     {"settings", rrl::io::to_json(settings)},
                     {"max_m", max_m},
                     {"mean_max_m", mean}};
  return mean;
}

}  // namespace own

int main(int argc, char** argv) {
  CLI::App app{"Robust and standard controllers for a plant of one's own", "own_plant"};
  own::Options o;
  rrl::cli::add_learn_flags(app, o.learn);
  app.add_option("--gamma", o.gamma, "γ of the robust controllers")
      ->check(rrl::cli::positive_number())
      ->capture_default_str();
  rrl::cli::add_set_flag(app, o.set);
  app.add_flag("--exact-gain", o.exact_gain, "learn with the plant's ∂f/∂u, not the model's");
  app.add_flag("--expect-robust-wins", o.expect_robust_wins,
               "exit 4 unless the robust controllers tolerate a larger mass on average");
  app.add_option("--record", o.record, "also write the results, with rrl's provenance, as JSON")
      ->check(rrl::cli::non_empty());
  const std::vector<std::string> command_line = rrl::cli::arguments(argc, argv);
  return rrl::cli::run(app, command_line, [&] {
    rrl::run::refuse_several_processes("own_plant");  // one process: its work is not in units
    if (!o.record.empty()) rrl::io::check_result_file(o.record, {}, "--record");  // before work
    own::LinkageSwingUp task;
    rrl::recipes::apply_plant_values(o.set, "--set", task.plant);
    task.validate();
    nlohmann::json record = {{"program", "own_plant"},
                             {"provenance", rrl::io::provenance(command_line)},
                             {"parameters", rrl::io::parameters_to_json(task.plant)},
                             {"trials", o.learn.trials},
                             {"controllers", o.learn.controllers},
                             {"seed", o.learn.seed}};
    const rrl::plant::JacobianCheck check = own::check_plant(task.plant);
    rrl::study::print_result(
        "Jacobians through Jets against central differences: " + check.summary() + "\n\n");
    if (!check.passed()) return 4;
    const double robust =
        own::mean_heaviest(task, rrl::learn::Scheme::kValueGradientRobust, o.gamma, o, &record);
    const double standard = own::mean_heaviest(task, rrl::learn::Scheme::kValueGradientStandard,
                                               std::numeric_limits<double>::infinity(), o, &record);
    if (!o.record.empty()) rrl::io::write_file_atomically(o.record, record.dump(1) + "\n");
    rrl::study::print_result(
        rrl::io::formatted("robust controllers tolerate a larger mass: %s (%.3f vs %.3f kg)\n",
                           robust > standard ? "yes" : "no", robust, standard));
    return o.expect_robust_wins && !(robust > standard) ? 4 : 0;
  });
}
