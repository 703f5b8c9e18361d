// own_plant: robust reinforcement learning on a plant rrl does not ship, through the installed
// package only. Docs: docs/TUTORIAL.md walks through this file.
//
//   1. the plant: a pendulum driven through a linkage whose torque gain depends on the angle;
//   2. its exact Jacobians through Jets, checked against central differences;
//   3. a swing-up task for it (reward, costs, protocol, grids);
//   4. robust (γ finite) and standard (γ = ∞) value-gradient controllers, learned with the
//      learned-model input gain (D.9);
//   5. the maximum-mass search (rrl::search::max_parameter) on each, and a comparison table.
//
//   own_plant [--controllers K] [--trials N] [--seed S] [--gamma G] [--threads J]
//             [--set NAME=VALUE]... [--exact-gain] [--expect-robust-wins]
// Exit codes: 0 it ran (and, with --expect-robust-wins, the robust controllers' mean maximum mass
// exceeds the standard ones'); 1 the Jacobian check failed; 2 bad arguments; 3 learning diverged;
// 4 --expect-robust-wins and the robust controllers did not tolerate a larger mass; 5 the
// fixed-policy test disagrees with rrl::search::max_parameter for the learned-model gain.

#include <Eigen/Core>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrl/learn/ngnet_learner.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/parameters.h"
#include "rrl/plant/plant.h"
#include "rrl/plant/rk4.h"
#include "rrl/search/robustness.h"
#include "rrl/problem/problem.h"

namespace own {

using rrl::kPi;

/// A pendulum swung by a motor through a linkage: the torque the motor command u produces depends
/// on the angle, b(θ) = b0 (1 + c cos θ), largest upright (θ = 0) and smallest hanging (θ = π).
/// State x = (θ, θ̇) with θ from upright [rad], control u the motor command [N·m at unit gain],
/// disturbance w on the angular acceleration [rad/s²]:
///
///   m l² θ̈ = -μ θ̇ + m g l sin θ + b(θ) u
///   ẋ = (θ̇, (g/l) sin θ - μ/(m l²) θ̇)' + (0, b(θ)/(m l²))' u + (0, 1)' w
///
/// Input-affine in u and w (the value-gradient policies of section 3.2 need that), but the input
/// gain ∂f/∂u = (0, b(θ)/(m l²))' varies with the state, which the learned model has to capture.
/// θ is not wrapped: the task ends a trial on over-rotation.
struct LinkagePendulum {
  static constexpr int kStates = 2;
  static constexpr int kControls = 1;
  static constexpr int kDisturbances = 1;
  static constexpr const char* kName = "linkage_pendulum";

  double m = 1.0;    ///< mass [kg], > 0
  double l = 1.0;    ///< length [m], > 0
  double g = 9.8;    ///< gravity [m/s²], >= 0
  double mu = 0.01;  ///< viscous friction [N·m·s/rad], >= 0
  double b0 = 2.0;   ///< mean torque per unit command [N·m], > 0
  double c = 0.5;    ///< depth of the gain's modulation [-], in [0, 1) (upper bound: task)

  static std::array<bool, kStates> periodic() { return {true, false}; }
  static std::array<const char*, kStates> state_names() { return {"theta", "theta_dot"}; }
  static auto parameters() {
    return std::array<rrl::Parameter<LinkagePendulum>, 6>{{
        {"m", "kg", "pendulum mass", &LinkagePendulum::m, 0.0, false},
        {"l", "m", "pendulum length", &LinkagePendulum::l, 0.0, false},
        {"g", "m/s^2", "gravity", &LinkagePendulum::g, 0.0, true},
        {"mu", "N*m*s/rad", "viscous friction", &LinkagePendulum::mu, 0.0, true},
        {"b0", "N*m", "mean torque per unit command", &LinkagePendulum::b0, 0.0, false},
        {"c", "1", "modulation depth of the linkage gain (< 1)", &LinkagePendulum::c, 0.0, true},
    }};
  }

  /// The flow for any scalar T (double or ceres::Jet). Constants are doubles and meet T only
  /// through *, + and -; the one division is between doubles (plant.h's rules), so the double and
  /// the Jet evaluation round identically. No comparison: the flow is smooth everywhere.
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    using std::cos;
    using std::sin;
    const double inv_ml2 = 1.0 / (m * l * l);               // double / double
    const T gain = (b0 * inv_ml2) * (1.0 + c * cos(x[0]));  // b(θ)/(m l²)
    xdot[0] = x[1];
    xdot[1] = (g / l) * sin(x[0]) - (mu * inv_ml2) * x[1] + gain * u[0] + w[0];
  }

  /// ∂θ̈/∂u = b(θ)/(m l²), by hand, for the check against the Jets.
  double input_gain(double theta) const { return b0 * (1.0 + c * std::cos(theta)) / (m * l * l); }
};

/// Swing-up of the linkage pendulum, with the pendulum's reward and protocol (section 4.2):
///   q = (cos θ - 1) - R u² + γ² w²,  R = 0.05.
/// Trials of 20 s from θ(0) ~ U(-π, π), θ̇(0) = 0; |θ| > 5π ends a trial with r = -2 for 0.5 s;
/// t_up is the time with |θ| < π/4 (θ wrapped); a test from rest at 5π/6 succeeds when t_up > 5 s.
struct LinkageSwingUp {
  using Plant = LinkagePendulum;
  static constexpr const char* kName = "linkage_swing_up";

  Plant plant;
  std::array<rrl::QuadraticCost, 1> control_cost{{{0.05}}};           // R
  std::array<rrl::QuadraticCost, 1> disturbance_cost{{{0.5 * 0.5}}};  // γ²
  double trial_duration = 20.0;
  double over_rotation = 5 * kPi;
  double up_angle = kPi / 4;
  double terminal_reward = -2.0;
  double terminal_duration = 0.5;
  double success_time = 5.0;        ///< a test trial succeeds when t_up > success_time
  double test_angle = 5 * kPi / 6;  ///< θ(0) of the robustness tests

  static constexpr bool kHasGamma = true;  ///< Ω(w) = γ² w²
  double gamma() const { return std::sqrt(disturbance_cost[0].weight); }
  void set_gamma(double g) { disturbance_cost[0].weight = g * g; }  // ∞: the standard policy

  double state_reward(const Eigen::Vector2d& x) const { return std::cos(x[0]) - 1.0; }
  bool failed(const Eigen::Vector2d& x) const { return std::abs(x[0]) > over_rotation; }
  bool up(const Eigen::Vector2d& x) const { return std::abs(rrl::wrap_angle(x[0])) < up_angle; }
  template <class Rng>
  Eigen::Vector2d initial_state(Rng& rng) const {
    std::uniform_real_distribution<double> u(-kPi, kPi);
    return Eigen::Vector2d(u(rng), 0.0);
  }
  Eigen::Vector2d start_at(double theta0) const { return Eigen::Vector2d(theta0, 0.0); }

  void validate() const {
    rrl::validate_parameters(plant);  // the lower bounds of parameters()
    // rrl::Parameter has no upper bound: c >= 1 would stall or reverse the motor when hanging.
    if (!(plant.c < 1.0)) throw std::invalid_argument("linkage_pendulum: parameter c must be < 1");
    control_cost[0].validate();
    disturbance_cost[0].validate();
  }
};

// ---- 2. Jacobians through Jets against central differences ----

bool check_jacobians(const LinkagePendulum& plant) {
  using Plant = LinkagePendulum;
  struct Point {
    double theta, theta_dot, u, w;
  };
  const Point points[] = {{0.0, 0.0, 0.0, 0.0},
                          {2 * kPi / 3, -1.5, 3.0, 0.2},
                          {kPi, 4.0, -7.0, -1.0},
                          {-1.0, 2.0, 0.5, 0.0}};
  // Central differences with h = 1e-6 on a flow of size ~10: truncation h² f''' ~ 1e-11,
  // rounding ~ 1e-16 · 10 / h = 1e-9. The Jets are exact to rounding, so 1e-6 is a loose bound.
  const double h = 1e-6, fd_tolerance = 1e-6, hand_tolerance = 1e-12;
  bool ok = true;
  std::printf("Jacobians through Jets (rrl::plant_jacobians) against central differences, h = %g\n",
              h);
  std::printf("  %7s %7s %6s %6s | %12s %12s %12s | %9s %s\n", "theta", "th_dot", "u", "w",
              "df2/du Jet", "central diff", "b/(m l^2)", "max|J-FD|", "f bitwise");
  for (const Point& p : points) {
    const rrl::StateOf<Plant> x(p.theta, p.theta_dot);
    rrl::ControlOf<Plant> u;
    u << p.u;
    rrl::DisturbanceOf<Plant> w;
    w << p.w;
    const auto jac = rrl::plant_jacobians(plant, x, u, w);
    // Every column of [∂f/∂x ∂f/∂u ∂f/∂w] by central differences.
    Eigen::Matrix<double, 2, 4> fd;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d in(x[0], x[1], u[0], w[0]), ip = in, im = in;
      ip[k] += h;
      im[k] -= h;
      auto f_at = [&](const Eigen::Vector4d& v) {
        rrl::ControlOf<Plant> uu;
        uu << v[2];
        rrl::DisturbanceOf<Plant> ww;
        ww << v[3];
        return rrl::flow(plant, rrl::StateOf<Plant>(v[0], v[1]), uu, ww);
      };
      fd.col(k) = (f_at(ip) - f_at(im)) / (2 * h);
    }
    Eigen::Matrix<double, 2, 4> jet;
    jet << jac.dfdx, jac.dfdu, jac.dfdw;
    const double worst = (jet - fd).cwiseAbs().maxCoeff();
    const double hand = plant.input_gain(p.theta);
    // plant.h promises that the value part of the Jet evaluation equals the double one exactly.
    const bool bitwise = jac.f == rrl::flow(plant, x, u, w);
    const bool point_ok = worst < fd_tolerance &&
                          std::abs(jac.dfdu(1, 0) - hand) < hand_tolerance &&
                          jac.dfdu(0, 0) == 0.0 && jac.dfdw(0, 0) == 0.0 && jac.dfdw(1, 0) == 1.0;
    ok = ok && point_ok && bitwise;
    std::printf("  %7.4f %7.3f %6.2f %6.2f | %12.9f %12.9f %12.9f | %9.2e %s\n", p.theta,
                p.theta_dot, p.u, p.w, jac.dfdu(1, 0), fd(1, 2), hand, worst,
                bitwise ? "equal" : "DIFFER");
  }
  std::printf("  Jacobian check: %s\n\n", ok ? "passed" : "FAILED");
  return ok;
}

// ---- 4, 5. Learning, searching, evaluating ----

struct Options {
  int controllers = 3;
  int trials = 200;
  std::uint64_t seed = 1;
  double gamma = 0.5;
  int threads = 1;
  bool expect_robust_wins = false;
  bool exact_gain = false;  ///< the plant's own ∂f/∂u instead of the learned model's
  std::vector<std::pair<std::string, double>> set;  ///< plant parameters NAME=VALUE
};

// std::stod and std::stoi with the argument's name in the error and no trailing garbage.
double number(const std::string& flag, const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(flag + ": '" + text + "' is not a finite number");
  return v;
}
int integer(const std::string& flag, const std::string& text) {
  const double v = number(flag, text);
  if (v != std::floor(v) || std::abs(v) > 1e9)
    throw std::invalid_argument(flag + ": '" + text + "' is not an integer");
  return static_cast<int>(v);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--controllers") {
      o.controllers = integer(a, value());
    } else if (a == "--trials") {
      o.trials = integer(a, value());
    } else if (a == "--seed") {
      const int seed = integer(a, value());
      if (seed < 0) throw std::invalid_argument("--seed must be >= 0");
      o.seed = static_cast<std::uint64_t>(seed);
    } else if (a == "--gamma") {
      o.gamma = number(a, value());
    } else if (a == "--threads") {
      o.threads = integer(a, value());
    } else if (a == "--set") {
      const std::string nv = value();
      const auto eq = nv.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--set expects NAME=VALUE");
      o.set.emplace_back(nv.substr(0, eq), number("--set " + nv.substr(0, eq), nv.substr(eq + 1)));
    } else if (a == "--exact-gain") {
      o.exact_gain = true;
    } else if (a == "--expect-robust-wins") {
      o.expect_robust_wins = true;
    } else {
      throw std::invalid_argument("unknown argument '" + a + "'");
    }
  }
  if (o.controllers < 1 || o.trials < 1 || o.threads < 1 || !(o.gamma > 0.0))
    throw std::invalid_argument("--controllers, --trials, --threads and --gamma must be > 0");
  return o;
}

/// A greedy test trial of `controller` as a fixed policy, written out step by step: the
/// simulated plant gets parameter `name` = value, the controller keeps the task and plant it
/// learned with. The protocol is rrl::search::test_controller's (same steps, t_up, failure,
/// success), which does the same through the learner's environment(); the program checks that
/// the two agree.
template <class Task>
rrl::search::TestOutcome test_fixed_policy(const rrl::NGnetLearner<Task>& controller,
                                           const std::string& name, double value, double theta0) {
  using Plant = typename Task::Plant;
  rrl::NGnetLearner<Task> learner = controller;  // greedy_action fills its feature buffers
  const Task& task = learner.task();
  Plant plant = task.plant;
  rrl::set_parameter(plant, name, value);
  const double dt = learner.settings().dt;
  const int steps = static_cast<int>(std::lround(task.trial_duration / dt));
  rrl::StateOf<Plant> x = task.start_at(theta0);
  int up_steps = 0;
  for (int k = 0; k < steps; ++k) {
    // greedy_action also returns the disturber's worst w for a robust scheme; a test runs
    // without it, as Mode::kGreedy does.
    const rrl::ControlOf<Plant> u = learner.greedy_action(x).first;
    x = rrl::rk4_step(plant, x, u, rrl::DisturbanceOf<Plant>::Zero(), dt);
    if (!x.allFinite()) break;
    if (task.up(x)) ++up_steps;
    if (task.failed(x)) break;
  }
  const double t_up = up_steps * dt;
  return {t_up > task.success_time, t_up / task.trial_duration};
}

/// What one learned controller did.
struct Row {
  std::uint64_t seed = 0;
  double learn_t_up = 0.0;    ///< mean t_up of the last 50 learning trials [s]
  double nominal_t_up = 0.0;  ///< greedy t_up from 5π/6 on the nominal plant [s]
  double gain_up = 0.0;       ///< the policy's ∂θ̈/∂u upright (true b(0)/(m l²) = 3)
  double gain_down = 0.0;     ///< the policy's ∂θ̈/∂u hanging (true b(π)/(m l²) = 1)
  double heavy_t_up = 0.0;    ///< greedy t_up from 5π/6 with m = 3, μ = 0.5 [s]
  bool found = false;         ///< succeeded at the nominal mass at all
  double max_m = 0.0;         ///< the largest mass it swings up (0 when not even the nominal)
  int evaluations = 0;        ///< greedy trials the search used
  double max_m_fixed = 0.0;   ///< the same with the policy held fixed (test_fixed_policy)
  double max_m_exact = 0.0;   ///< the same critic with the plant's nominal ∂f/∂u, policy fixed
};

double mean_of_last(const std::vector<double>& v, int count) {
  const int n = std::min<int>(count, static_cast<int>(v.size()));
  double s = 0.0;
  for (int i = static_cast<int>(v.size()) - n; i < static_cast<int>(v.size()); ++i) s += v[i];
  return n ? s / n : 0.0;
}

std::vector<Row> learn_and_search(const LinkageSwingUp& nominal, rrl::Scheme scheme, double gamma,
                                  const Options& o) {
  LinkageSwingUp task = nominal;
  task.set_gamma(gamma);
  rrl::LearnerSettings settings;  // the paper's pendulum settings of 4.2.1
  settings.scheme = scheme;
  settings.input_gain = o.exact_gain ? rrl::InputGain::kExact          // the plant's, via Jets
                                     : rrl::InputGain::kLearnedModel;  // the model's (D.9)
  // Critic grid: 21×21 over (θ, θ̇), θ periodic over [-π, π), θ̇ over [-2π, 2π]. Model grid:
  // 4×4×2 over (θ, θ̇, u); four periodic centres on θ are enough for the cos θ of the gain, two
  // on u make the model near-linear in u over the torques used.
  rrl::NGnetArchitecture architecture;
  architecture.value_grid = {{-kPi, kPi, 21, true}, {-2 * kPi, 2 * kPi, 21, false}};
  architecture.model_grid = {
      {-kPi, kPi, 4, true}, {-2 * kPi, 2 * kPi, 4, false}, {-10.0, 10.0, 2, false}};
  rrl::LearnOptions learn;
  learn.trials = o.trials;
  learn.controllers = o.controllers;
  learn.seed = o.seed;
  learn.threads = o.threads;
  const auto learned = rrl::learn_controllers(task, architecture, settings, learn);
  for (const auto& c : learned)  // a diverged learner has no usable controller to test
    if (!c.divergence.empty()) throw rrl::DivergenceError(c.divergence);

  std::vector<Row> rows(learned.size());
  rrl::parallel_for(static_cast<int>(learned.size()), o.threads, [&](int k) {
    const auto& learner = *learned[k].learner;
    Row& r = rows[k];
    r.seed = learned[k].seed;
    r.learn_t_up = mean_of_last(learned[k].t_up, 50);
    const double m0 = task.plant.m;
    r.nominal_t_up = rrl::search::test_controller(learner, "m", m0, task.test_angle).closeness *
                     task.trial_duration;
    r.gain_up = learner.input_gain(Eigen::Vector2d(0.0, 0.0))(1, 0);
    r.gain_down = learner.input_gain(Eigen::Vector2d(kPi, 0.0))(1, 0);
    {  // Fig. 7B's changed plant: heavier and stickier.
      auto copy = learner;
      rrl::set_parameter(copy.environment(), "m", 3.0);  // the plant changes, the controller not
      rrl::set_parameter(copy.environment(), "mu", 0.5);
      r.heavy_t_up = copy.run_trial(task.start_at(task.test_angle), rrl::Mode::kGreedy).t_up;
    }
    rrl::search::BoundarySearchOptions s;  // Table 1's protocol: from 5π/6, t_up > 5 s
    s.lower = m0;
    s.upper = 20 * m0;
    s.xtol = 0.01;
    s.global_evaluations = 20;
    s.max_evaluations = 60;
    const auto result = rrl::search::max_parameter(learner, "m", task.test_angle, s);
    r.found = result.found;
    r.max_m = result.found ? result.value : 0.0;
    r.evaluations = result.evaluations;
    const auto fixed = rrl::search::largest_passing(
        [&](double m) { return test_fixed_policy(learner, "m", m, task.test_angle); }, s);
    r.max_m_fixed = fixed.found ? fixed.value : 0.0;
    {  // The learned critic with the exact input gain of the nominal plant instead of the model's:
       // how much of the robustness is the value function's, how much the model's.
      rrl::LearnerSettings exact = learner.settings();
      exact.input_gain = rrl::InputGain::kExact;
      const rrl::NGnetLearner<LinkageSwingUp> swapped(learner.task(), exact, learner.critic(),
                                                      learner.actor(), learner.disturber(),
                                                      learner.model(), r.seed);
      const auto e = rrl::search::largest_passing(
          [&](double m) { return test_fixed_policy(swapped, "m", m, task.test_angle); }, s);
      r.max_m_exact = e.found ? e.value : 0.0;
    }
  });
  return rows;
}

void print_rows(const char* label, double gamma, const std::vector<Row>& rows) {
  std::printf("%s (gamma = %g):\n", label, gamma);
  std::printf("  %4s %9s %9s %7s %7s %10s %8s %5s %8s %8s\n", "seed", "learn t_up", "nominal",
              "b^(0)", "b^(pi)", "m=3,mu=.5", "max m", "evals", "fixed", "exact b");
  for (const Row& r : rows) {
    char max_m[32];
    if (r.found)
      std::snprintf(max_m, sizeof max_m, "%8.3f", r.max_m);
    else
      std::snprintf(max_m, sizeof max_m, "%8s", "none");
    std::printf("  %4llu %8.2f s %7.2f s %7.3f %7.3f %8.2f s %s %5d %8.3f %8.3f\n",
                static_cast<unsigned long long>(r.seed), r.learn_t_up, r.nominal_t_up, r.gain_up,
                r.gain_down, r.heavy_t_up, max_m, r.evaluations, r.max_m_fixed, r.max_m_exact);
  }
}

}  // namespace own

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  own::Options o;
  try {
    o = own::parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "own_plant: %s\n", e.what());
    return 2;
  }

  own::LinkageSwingUp task;
  try {
    for (const auto& [name, v] : o.set) rrl::set_parameter(task.plant, name, v);
    task.validate();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "own_plant: %s\n", e.what());
    return 2;
  }
  std::printf("plant %s: m l^2 th'' = -mu th' + m g l sin th + b0 (1 + c cos th) u, plus w\n",
              own::LinkagePendulum::kName);
  std::printf("  parameters:");
  for (const auto& p : own::LinkagePendulum::parameters())
    std::printf(" %s = %g %s;", p.name, task.plant.*(p.field), p.unit);
  std::printf("\n\n");
  if (!own::check_jacobians(task.plant)) return 1;

  std::printf(
      "task %s: %d learning trials of %g s per controller, %d controllers per scheme "
      "(seeds %llu..%llu), %s input gain\n",
      own::LinkageSwingUp::kName, o.trials, task.trial_duration, o.controllers,
      static_cast<unsigned long long>(o.seed),
      static_cast<unsigned long long>(o.seed + o.controllers - 1),
      o.exact_gain ? "exact" : "learned-model");
  std::printf(
      "  learn t_up = mean t_up of the last 50 learning trials; nominal = greedy t_up from 5pi/6,"
      " m = 1\n"
      "  b^(0), b^(pi) = the d(th'')/du the policy uses upright and hanging (true %.3f, %.3f)\n"
      "  m=3,mu=.5 = greedy t_up from 5pi/6 on that plant (Fig. 7B)\n"
      "  max m = rrl::search::max_parameter: heaviest m in [1, 20] still swung up from 5pi/6"
      " (t_up > 5 s)\n"
      "  fixed = the same search with the policy held fixed (test_fixed_policy)\n"
      "  exact b = fixed, with the learned critic and the nominal plant's exact d(th'')/du\n\n",
      task.plant.input_gain(0.0), task.plant.input_gain(own::kPi));
  std::vector<own::Row> robust, standard;
  const double kInf = std::numeric_limits<double>::infinity();
  try {
    robust = own::learn_and_search(task, rrl::Scheme::kValueGradientRobust, o.gamma, o);
    own::print_rows("vg-robust", o.gamma, robust);
    std::printf("  [%.1f s]\n\n", elapsed());
    standard = own::learn_and_search(task, rrl::Scheme::kValueGradientStandard, kInf, o);
    own::print_rows("vg-standard", kInf, standard);
    std::printf("  [%.1f s]\n\n", elapsed());
  } catch (const rrl::DivergenceError& e) {
    std::fprintf(stderr, "own_plant: %s\n", e.what());
    return 3;
  }

  auto swung_up = [](const std::vector<own::Row>& rows) {
    int n = 0;
    for (const auto& r : rows) n += r.found;
    return n;
  };
  auto mean = [](const std::vector<own::Row>& rows, double own::Row::*field) {
    double s = 0.0;
    for (const own::Row& r : rows) s += r.*field;
    return s / rows.size();
  };
  std::printf(
      "comparison: mean over the controllers of the heaviest m [kg] swung up from 5pi/6\n"
      "(nominal m = 1 kg; a controller that fails even at m = 1 counts 0)\n");
  std::printf("  %-12s %6s %9s %9s %9s %9s\n", "scheme", "gamma", "swung up", "max m", "fixed",
              "exact b");
  double fixed_mean[2] = {};
  for (int k = 0; k < 2; ++k) {
    const auto& rows = k == 0 ? robust : standard;
    fixed_mean[k] = mean(rows, &own::Row::max_m_fixed);
    char gamma[16];
    std::snprintf(gamma, sizeof gamma, "%g", k == 0 ? o.gamma : kInf);
    std::printf("  %-12s %6s %6d/%-2d %9.3f %9.3f %9.3f\n", k == 0 ? "vg-robust" : "vg-standard",
                gamma, swung_up(rows), o.controllers, mean(rows, &own::Row::max_m), fixed_mean[k],
                mean(rows, &own::Row::max_m_exact));
  }
  // The verdict uses the written-out fixed-policy search, which equals
  // rrl::search::max_parameter's result (checked below).
  bool agree = true;
  for (const auto* rows : {&robust, &standard})
    for (const auto& r : *rows) agree = agree && r.max_m == r.max_m_fixed;
  std::printf("fixed-policy search equals rrl::search::max_parameter for every controller: %s\n",
              agree ? "yes" : "no");
  const bool robust_wins = fixed_mean[0] > fixed_mean[1];
  std::printf("robust controllers tolerate a larger mass: %s (%.3f vs %.3f kg)\n",
              robust_wins ? "yes" : "no", fixed_mean[0], fixed_mean[1]);
  std::printf("run time %.1f s\n", elapsed());
  if (!o.exact_gain && !agree) return 5;
  if (o.expect_robust_wins && !robust_wins) return 4;
  return 0;
}
