#pragma once
/// \file
/// The evaluate study for the controller files of any list of recipes (the shipped `evaluate`,
/// and the `evaluate` of a user's task program: cli/task_program.h; the flags are
/// cli/evaluate_program.h's): runs a saved
/// controller greedily (no exploration noise, no disturber, no learning) on its plant with
/// parameters changed by --set, from rest at --theta0, and prints one JSON object: t_up, success
/// (learn/success.h: t_up > the task's success time and no failure), and what was run, with the
/// controller's settings and the provenance (docs/FORMATS.md#evaluate-result); it is also the
/// record of the --trace CSV, which it names.
/// With --tests N it runs N trials instead, from the task's random initial states (those of
/// learning: θ(0) ~ U(-π, π), the rest zero) drawn with --seed, and reports the success rate
/// (Fig. 8), how many trials ended by the task's failure condition, and every trial's θ(0) and
/// t_up.
///
///   evaluate --controller FILE [--set NAME=VALUE]... [--theta0 RAD] [--duration S] [--trace F.csv]
///       [--linearize]
///   evaluate --controller FILE [--set NAME=VALUE]... --tests N [--seed S] [--duration S]
/// --linearize adds "closed_loop" at the start state: V, ∂V/∂x, the greedy control, the Jacobian
/// of ẋ = f(x, u*(x), 0) (Learner::closed_loop_jacobian: the plant's part through Jets, u*'s by
/// central differences) and its eigenvalues, the closed loop's poles there when the start is an
/// equilibrium (the cart-pole at rest at the bottom: does the controller pump, and how fast?).

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/io/format.h"
#include "rrl/io/memory.h"
#include "rrl/io/output.h"
#include "rrl/io/provenance.h"
#include "rrl/io/settings.h"
#include "rrl/learn/controllers.h"
#include "rrl/learn/greedy_tests.h"
#include "rrl/recipes/concept.h"
#include "rrl/recipes/request.h"
#include "rrl/run/cluster.h"
#include "rrl/study/assignments.h"
#include "rrl/study/controller_file.h"
#include "rrl/study/ending.h"
#include "rrl/study/stop.h"

namespace rrl::study {

/// What evaluate asks (the flags of cli/evaluate_program.h).
struct EvaluateRequest {
  std::string controller;
  std::vector<recipes::ParameterValue> set;  ///< --set
  double theta0 = std::nan("");
  double duration = 0.0;
  std::string trace;
  int tests = 0;  // 0: one trial from --theta0
  bool linearize = false;
  std::uint64_t seed = 1;
  std::vector<std::string> arguments;  // the command line, recorded in the result
};

/// The result's format (docs/FORMATS.md#evaluate-result).
inline constexpr const char* kEvaluationFormat = "rrl-evaluation";
inline constexpr int kEvaluationVersion = 1;

namespace internal {

using nlohmann::json;

// V, ∂V/∂x, u*(x), the closed-loop Jacobian (rows) and its eigenvalues at x, by real part.
template <class Learner, class State>
json closed_loop(Learner& learner, const State& x) {
  const auto jacobian = learner.closed_loop_jacobian(x);
  const auto poles = Eigen::EigenSolver<std::decay_t<decltype(jacobian)>>(jacobian, false);
  std::vector<std::pair<double, double>> eig;
  for (int i = 0; i < jacobian.rows(); ++i)
    eig.emplace_back(poles.eigenvalues()[i].real(), poles.eigenvalues()[i].imag());
  std::sort(eig.begin(), eig.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second > b.second;
  });
  json re = json::array(), im = json::array();
  for (const auto& e : eig) {
    re.push_back(e.first);
    im.push_back(e.second);
  }
  const auto u = learner.greedy_action(x).first;
  using io::matrix_json;
  return {{"state", matrix_json(x)},
          {"value", learner.value(x)},
          {"value_gradient", matrix_json(learner.value_gradient(x))},
          {"control", matrix_json(u)},
          {"jacobian", matrix_json(jacobian)},
          {"poles_real", re},
          {"poles_imag", im}};
}

// --trace: t, the state and u of every step, from the start state (no u there).
template <class Learner>
class Trace {
 public:
  explicit Trace(const typename Learner::State& x0) {
    using Plant = typename Learner::Plant;
    csv_ = "t";
    for (const char* name : Plant::state_names()) csv_ += std::string(",") + name;
    for (int i = 0; i < Plant::kControls; ++i) csv_ += ",u" + std::to_string(i);
    csv_ += "\n0";
    for (int i = 0; i < x0.size(); ++i) csv_ += "," + io::format_double(x0[i]);
    for (int i = 0; i < Plant::kControls; ++i) csv_ += ",";
    csv_ += "\n";
  }
  typename Learner::Observer observer() {
    return [this](double t, const auto& x, const auto& u, const auto&) {
      csv_ += io::format_double(t);
      for (int i = 0; i < x.size(); ++i) csv_ += "," + io::format_double(x[i]);
      for (int i = 0; i < u.size(); ++i) csv_ += "," + io::format_double(u[i]);
      csv_ += "\n";
    };
  }
  const std::string& csv() const { return csv_; }

 private:
  std::string csv_;
};

// One greedy trial from rest at --theta0; --trace and --linearize.
template <class Learner>
int evaluate_trial(Learner& learner, const EvaluateRequest& o, json out) {
  const auto& task = learner.task();
  const double theta0 = std::isnan(o.theta0) ? task.test_angle : o.theta0;
  const auto x0 = task.start_at(theta0);
  Trace<Learner> trace(x0);
  if (o.linearize) out["closed_loop"] = closed_loop(learner, x0);
  const learn::GreedyTrial r = learn::run_greedy_trial(
      learner, x0, o.trace.empty() ? typename Learner::Observer() : trace.observer());
  if (!o.trace.empty()) io::write_file_atomically(o.trace, trace.csv());
  out["theta0"] = theta0;
  out["t_up"] = r.trial.t_up;
  out["failed"] = r.trial.failed;
  out["success"] = learn::test_succeeded(task, r.trial);
  out["diverged"] = r.divergence.empty() ? json(nullptr) : json(r.divergence);
  print_result(out.dump() + "\n");
  return 0;
}

// --tests N: N greedy trials from the task's random initial states; the success rate.
template <class Learner>
int evaluate_tests(Learner& learner, const EvaluateRequest& o, json out) {
  install_stop_handlers();
  const learn::GreedyTests g = learn::run_greedy_tests(learner, o.tests, o.seed, &stop_requested());
  const bool interrupted = g.completed < o.tests;
  out.update(
      {{"tests", o.tests},
       {"completed", g.completed},
       {"interrupted", interrupted},
       {"diverged", g.diverged},  // trials whose state blew up: failed, not an error
       {"seed", o.seed},
       {"successes", g.successes},
       {"success_rate", g.completed > 0 ? static_cast<double>(g.successes) / g.completed : 0.0},
       {"failures", g.failures},  // ended by the task's failure (track end, over-rotation)
       {"theta0", g.theta0},
       {"t_up", g.t_up}});
  print_result(out.dump() + "\n");
  if (interrupted)
    std::fprintf(stderr, "evaluate: interrupted after %d of %d tests\n", g.completed, o.tests);
  return interrupted ? kInterrupted : 0;
}

template <class Recipe>
int evaluate(const json& file, const EvaluateRequest& o) {
  static_assert(recipes::check_recipe<Recipe>());
  using Task = typename Recipe::Problem;
  auto learner = io::controller_from_json<Task>(file, o.controller);
  recipes::apply_plant_values(o.set, "--set", learner.environment());
  if (o.duration > 0) {
    learn::check_trial_steps(o.duration, learner.settings().dt, "--duration");
    learner.task().trial_duration = o.duration;
  }
  if (!o.trace.empty())  // a line of about 100 characters per step, in a string that doubles
    io::check_memory(
        200.0 * learner.task().trial_duration / learner.settings().dt,
        "--trace of a trial of " + io::format_double(learner.task().trial_duration) + " s");
  json out = {{"format", kEvaluationFormat},
              {"version", kEvaluationVersion},
              {"provenance", io::provenance(o.arguments)},
              {"controller", o.controller},
              {"task", Task::kName},
              {"scheme", learn::scheme_name(learner.settings().scheme)},
              {"settings", io::to_json(learner.settings())},
              {"parameters", io::parameters_to_json(learner.environment())},
              {"duration", learner.task().trial_duration}};
  if (!o.trace.empty()) out["trace"] = o.trace;  // the CSV's record is this result
  return o.tests > 0 ? evaluate_tests(learner, o, out) : evaluate_trial(learner, o, out);
}

}  // namespace internal

/// The memory evaluate --tests takes per test beside the controller: its θ(0) and t_up as
/// doubles, as JSON values and as text. Measured 127 bytes (the smallest ulimit -v under which
/// 100000 to 400000 tests run); docs/RELIABILITY.md#memory.
inline constexpr double kEvaluateBytesPerTest = 160;

/// evaluate after parsing: the controller file's recipe among `Recipes`, the trial or the tests,
/// the result on stdout; the exit code. One process only (run::refuse_several_processes): the
/// memory of the controller file and of the tests is checked before it is read.
template <class Recipes>
int run_evaluate(const EvaluateRequest& o) {
  run::refuse_several_processes("evaluate");
  if (!o.trace.empty()) io::check_result_file(o.trace, {o.controller}, "--trace");
  MemoryBeside tests;
  if (o.tests > 0)
    tests = {kEvaluateBytesPerTest * o.tests, " with --tests " + std::to_string(o.tests)};
  return with_controller_file<Recipes>(
      o.controller,
      [&](auto recipe, const nlohmann::json& file) {
        return internal::evaluate<typename decltype(recipe)::type>(file, o);
      },
      tests);
}

}  // namespace rrl::study
