// robustness_search: the NLopt searches around the learners (sections 4.2.1 and 4.2.3).
//
//   robustness_search --search max-param --controller FILE --param NAME [--theta0 RAD]
//       [--set NAME=VALUE]... [--lower L] [--upper U] [--xtol T] [--max-evaluations N]
//       [--grid-step S]
//     The largest value of NAME in [L, U] (default: the controller's value to 10 times it) at
//     which the controller still succeeds (t_up > 5 s in a 20 s greedy trial) from θ(0); with
//     --grid-step also a grid scan of the same controller for comparison. Pendulum and cart-pole
//     controllers alike (e.g. --param mp --theta0 2.5 for a cart-pole controller).
//   robustness_search --search min-gamma --scheme {adc,vg-robust} [--controllers K] [--trials N]
//       [--required R] [--seed S] [--threads J] [--method nlopt|sweep|both]
//       [--setting NAME=VALUE]...
//     The smallest γ with which the scheme still acquires the swing-up: at least R of K
//     learners (default 8 of 10) swing up from 5π/6 after N trials. NLopt searches
//     [--gamma-lo, --gamma-hi]; the sweep tests 1.0, 0.95, ... down to --gamma-lo.
//   robustness_search --search table1 [--controllers K] [--trials N] [--seed S] [--threads J]
//       [--setting NAME=VALUE]... [--result FILE]
//     Table 1: K value-gradient controllers for each γ ∈ {0.25, 0.5, 1.0, ∞}, and the heaviest
//     pendulum each swings up from 5π/6 with μ = 0.01.
// Prints one JSON object on stdout.

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli.h"
#include "rrl/io/controller.h"
#include "rrl/io/memory.h"
#include "rrl/io/output.h"
#include "rrl/search/robustness.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "swing_up_main.h"

namespace {

using nlohmann::json;
using rrl::search::BoundarySearchOptions;
using rrl::search::BoundarySearchResult;

struct Options {
  std::string search;
  std::string controller, param;
  double theta0 = std::nan("");
  std::vector<std::string> set;
  double lower = std::nan(""), upper = std::nan(""), xtol = 0.01, grid_step = 0.0;
  int max_evaluations = 60;
  int global_evaluations = 20;
  std::string scheme = "vg-robust", method = "nlopt";
  int controllers = 10, trials = 1000, required = 8, threads = 0;
  std::uint64_t seed = 1;
  double gamma_lo = 0.05, gamma_hi = 1.0;
  std::vector<std::string> setting;
  std::string result;  // --result FILE
  bool quiet = false;
};

// The flags each search reads; any other flag given is refused (cli::refuse_unused).
const std::vector<std::string> kMaxParamFlags = {
    "--search", "--controller", "--param", "--theta0", "--set", "--lower", "--upper", "--xtol",
    "--max-evaluations", "--global-evaluations", "--grid-step", "--quiet"};
const std::vector<std::string> kMinGammaFlags = {
    "--search", "--scheme", "--method", "--controllers", "--trials", "--required", "--seed",
    "--threads", "--gamma-lo", "--gamma-hi", "--setting", "--set", "--result", "--quiet",
    "--xtol", "--max-evaluations", "--global-evaluations"};
const std::vector<std::string> kTable1Flags = {
    "--search", "--controllers", "--trials", "--seed", "--threads", "--setting", "--result",
    "--quiet", "--xtol", "--max-evaluations", "--global-evaluations"};
// The sweep tests 1.0, 0.95, ... down to --gamma-lo: NLopt's budget and range are not used.
const std::vector<std::string> kSweepFlags = {
    "--search", "--scheme", "--method", "--controllers", "--trials", "--required", "--seed",
    "--threads", "--gamma-lo", "--setting", "--set", "--result", "--quiet"};

// Writes the result to stdout and, with --result, to its file; exit 130 when interrupted.
int finish(const Options& o, const json& out, const std::string& text) {
  if (!o.result.empty()) rrl::write_file_atomically(o.result, text);
  rrl::cli::print_result(text);
  if (out.value("interrupted", false)) {
    std::fprintf(stderr, "robustness_search: interrupted: the result holds the tests finished%s\n",
                 o.result.empty() ? "" : (", also in " + o.result).c_str());
    return rrl::cli::kInterrupted;
  }
  return 0;
}

json tried_json(const BoundarySearchResult& r) {
  json t = json::array();
  for (const auto& [x, passed] : r.tried) t.push_back({x, passed});
  return t;
}

json result_json(const BoundarySearchResult& r) {
  return {{"found", r.found},
          {"value", r.found ? json(r.value) : json(nullptr)},
          {"evaluations", r.evaluations},
          {"tried", tried_json(r)},
          {"interrupted", r.interrupted}};
}

int threads_of(const Options& o) {
  return o.threads > 0 ? o.threads
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

template <class Task>
int max_param(const json& file, const Options& o) {
  auto controller = rrl::io::controller_from_json<Task>(file, o.controller);
  rrl::cli::apply_sets(controller.environment(), o.set);
  const double nominal = rrl::get_parameter(controller.environment(), o.param);
  const double theta0 = std::isnan(o.theta0) ? controller.task().test_angle : o.theta0;
  BoundarySearchOptions s;
  s.lower = std::isnan(o.lower) ? nominal : o.lower;
  s.upper = std::isnan(o.upper) ? 10 * nominal : o.upper;
  s.xtol = o.xtol;
  s.global_evaluations = o.global_evaluations;
  s.max_evaluations = o.max_evaluations;
  s.stop = &rrl::cli::stop_requested();
  if (!(s.upper > s.lower)) throw std::invalid_argument("--upper must be > --lower");
  rrl::set_parameter(controller.environment(), o.param, s.lower);  // the range must be admissible
  rrl::set_parameter(controller.environment(), o.param, s.upper);
  rrl::set_parameter(controller.environment(), o.param, nominal);
  if (o.grid_step > 0) {  // a grid too fine is bad input: say so before the search runs
    try {
      rrl::search::grid_points(s.lower, s.upper, o.grid_step);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--grid-step: ") + e.what());
    }
  }
  rrl::cli::install_stop_handlers();
  const BoundarySearchResult r = rrl::search::max_parameter(controller, o.param, theta0, s);
  json out = {{"param", o.param},
              {"value", r.found ? json(r.value) : json(nullptr)},
              {"found", r.found},
              {"evaluations", r.evaluations},
              {"method", "nlopt-direct-l"},
              {"lower", s.lower},
              {"upper", s.upper},
              {"xtol", s.xtol},
              {"theta0", theta0},
              {"parameters", rrl::io::parameters_to_json(controller.environment())},
              {"interrupted", r.interrupted}};
  if (o.grid_step > 0 && !r.interrupted) {
    const auto g = rrl::search::max_parameter_grid(controller, o.param, theta0, s.lower, s.upper,
                                                   o.grid_step, s.stop);
    out["grid"] = {{"step", o.grid_step},
                   {"value", g.found ? json(g.value) : json(nullptr)},
                   {"evaluations", g.evaluations}};
    out["interrupted"] = g.interrupted;
  }
  return finish(o, out, out.dump() + "\n");
}

int min_gamma(const Options& o) {
  const rrl::Scheme scheme = rrl::parse_scheme(o.scheme);
  if (!rrl::is_robust(scheme))
    throw std::invalid_argument("--scheme must be adc or vg-robust for min-gamma");
  if (o.required < 1 || o.required > o.controllers)
    throw std::invalid_argument("--required must be between 1 and --controllers");
  rrl::cli::check_seed_range(o.seed, o.controllers);
  rrl::PendulumSwingUp task;
  rrl::cli::apply_sets(task.plant, o.set);
  rrl::search::AcquisitionTest a;
  a.scheme = scheme;
  a.architecture = rrl::PendulumSwingUpRecipe::architecture();
  a.settings = rrl::cli::apply_settings(rrl::PendulumSwingUpRecipe::default_settings(scheme), o.setting);
  rrl::check_step_counts(task, a.settings, "--setting");
  // At most one learner per thread is alive, each with its learning curve.
  rrl::io::check_memory(
      std::min(o.controllers, threads_of(o)) *
          (rrl::learner_memory_bytes(rrl::make_ngnet_learner(task, a.architecture, a.settings, o.seed)) +
           16.0 * o.trials),
      "--trials " + std::to_string(o.trials));
  a.stop = &rrl::cli::stop_requested();
  a.trials = o.trials;
  a.controllers = o.controllers;
  a.required = o.required;
  a.seed = o.seed;
  a.threads = threads_of(o);
  a.theta0 = task.test_angle;
  // One progress line per acquisition test (its learners' trials), on stderr.
  std::unique_ptr<rrl::cli::Progress> progress;
  int runs = 0;  // learner runs of the search running now
  a.on_test = [&](double gamma) {
    char name[96];
    std::snprintf(name, sizeof name, "min-gamma %s: γ = %.4g (learner runs so far %d)",
                  o.scheme.c_str(), gamma, runs);
    progress = std::make_unique<rrl::cli::Progress>(
        name, static_cast<long>(o.trials) * o.controllers, o.quiet);
  };
  a.on_trial = [&] { progress->tick(); };
  json out = {{"search", "min-gamma"},  {"scheme", o.scheme},
              {"trials", o.trials},     {"controllers", o.controllers},
              {"required", o.required}, {"seed", o.seed},
              {"theta0", a.theta0},     {"settings", rrl::io::to_json(a.settings)}};
  rrl::cli::install_stop_handlers();
  bool interrupted = false;  // a search stopped before its end
  if (o.method == "nlopt" || o.method == "both") {
    runs = 0;
    const auto r = rrl::search::min_gamma(task, a, o.gamma_lo, o.gamma_hi, o.xtol,
                                          o.global_evaluations, o.max_evaluations, &runs);
    interrupted = r.interrupted;
    out["nlopt"] = result_json(r);
    out["nlopt"]["learner_runs"] = runs;
    out["nlopt"]["bounds"] = {o.gamma_lo, o.gamma_hi};
    out["nlopt"]["xtol"] = o.xtol;
  }
  if ((o.method == "sweep" || o.method == "both") && !interrupted) {
    runs = 0;
    const auto r = rrl::search::min_gamma_sweep(task, a, 1.0, 0.05, o.gamma_lo, &runs);
    interrupted = r.interrupted;
    out["sweep"] = result_json(r);
    out["sweep"]["learner_runs"] = runs;
    out["sweep"]["start"] = 1.0;
    out["sweep"]["step"] = 0.05;
    out["sweep"]["floor"] = o.gamma_lo;
    const double stop = rrl::search::last_before_first_failure(r.tried);
    out["sweep"]["last_before_first_failure"] = std::isnan(stop) ? json(nullptr) : json(stop);
  }
  out["interrupted"] = interrupted;
  return finish(o, out, out.dump(1) + "\n");
}

int table1(const Options& o) {
  const double kInf = std::numeric_limits<double>::infinity();
  json rows = json::array();
  rrl::cli::check_seed_range(o.seed, o.controllers);
  const std::vector<double> gammas = {0.25, 0.5, 1.0, kInf};
  auto scheme_of = [](double gamma) {  // γ = ∞: the standard scheme
    return std::isinf(gamma) ? rrl::Scheme::kValueGradientStandard
                             : rrl::Scheme::kValueGradientRobust;
  };
  std::vector<rrl::LearnerSettings> all_settings;
  for (double gamma : gammas) {  // every row's settings are checked before any work
    rrl::PendulumSwingUp task;
    const auto settings = rrl::cli::apply_settings(
        rrl::PendulumSwingUpRecipe::default_settings(scheme_of(gamma)), o.setting);
    rrl::check_step_counts(task, settings, "--setting");
    rrl::io::check_memory(
        o.controllers *
            (rrl::learner_memory_bytes(rrl::make_ngnet_learner(task, rrl::PendulumSwingUpRecipe::architecture(), settings,
                                                          o.seed)) +
             16.0 * o.trials),
        "--controllers " + std::to_string(o.controllers));
    all_settings.push_back(settings);
  }
  rrl::cli::Progress progress("table1: learning", 4L * o.trials * o.controllers, o.quiet);
  rrl::cli::install_stop_handlers();
  const std::atomic<bool>* stop = &rrl::cli::stop_requested();
  for (size_t row = 0; row < gammas.size() && !stop->load(); ++row) {
    const double gamma = gammas[row];
    const rrl::Scheme scheme = scheme_of(gamma);
    rrl::PendulumSwingUp task;  // m = 1.0 kg, μ = 0.01 (Table 1 protocol, NOTES.md)
    task.set_gamma(gamma);
    const rrl::LearnerSettings& settings = all_settings[row];
    rrl::LearnOptions learn;
    learn.trials = o.trials;
    learn.controllers = o.controllers;
    learn.seed = o.seed;
    learn.threads = threads_of(o);
    learn.on_trial = [&](int, int) { progress.tick(); };
    learn.stop = stop;
    const auto learned = rrl::learn_controllers(task, rrl::PendulumSwingUpRecipe::architecture(),
                                                settings, learn);
    if (stop->load()) break;  // this row is not complete: left out
    std::vector<double> masses(learned.size());
    std::vector<int> evaluations(learned.size());
    rrl::parallel_for(static_cast<int>(learned.size()), threads_of(o), [&](int k) {
      if (!learned[k].divergence.empty()) return;  // learned nothing usable: 0 kg, flagged
      BoundarySearchOptions s;
      s.lower = task.plant.m;
      s.upper = 10 * task.plant.m;
      s.xtol = o.xtol;
      s.global_evaluations = o.global_evaluations;
      s.max_evaluations = o.max_evaluations;
      s.stop = stop;
      const auto r = rrl::search::max_parameter(*learned[k].learner, "m", task.test_angle, s);
      masses[k] = r.found ? r.value : 0.0;  // 0: not even the nominal pendulum
      evaluations[k] = r.evaluations;
    });
    if (stop->load()) break;  // a search was cut short: the row is left out
    double mean = 0.0, var = 0.0;
    for (double m : masses) mean += m / masses.size();
    for (double m : masses) var += (m - mean) * (m - mean) / std::max<size_t>(1, masses.size() - 1);
    json per = json::array();
    for (size_t k = 0; k < masses.size(); ++k) {
      per.push_back(
          {{"seed", learned[k].seed}, {"max_m", masses[k]}, {"evaluations", evaluations[k]}});
      if (!learned[k].divergence.empty()) per.back()["diverged"] = learned[k].divergence;
    }
    rows.push_back({{"gamma", rrl::io::inf_or_number(gamma)},
                    {"scheme", rrl::scheme_name(scheme)},
                    {"mean_max_m", mean},
                    {"std_max_m", std::sqrt(var)},
                    {"settings", rrl::io::to_json(settings)},
                    {"controllers", per}});
    if (!o.quiet) std::fprintf(stderr, "table1: γ = %g done: mean max m %.2f kg\n", gamma, mean);
  }
  json out = {{"search", "table1"},
              {"trials", o.trials},
              {"controllers", o.controllers},
              {"seed", o.seed},
              {"theta0", rrl::PendulumSwingUp().test_angle},
              {"mu", 0.01},
              {"xtol", o.xtol},
              {"paper", {{"0.25", 5.9}, {"0.5", 3.9}, {"1.0", 3.2}, {"inf", 3.1}}},
              {"rows", rows}};
  if (stop->load()) out["interrupted"] = true;  // only then: a finished table is as before
  return finish(o, out, out.dump(1) + "\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"NLopt robustness searches around the learners", "robustness_search"};
  Options o;
  app.add_option("--search", o.search, "max-param, min-gamma or table1")
      ->required()
      ->check(CLI::IsMember({"max-param", "min-gamma", "table1"}));
  app.add_option("--controller", o.controller, "controller file (max-param)")
      ->check(rrl::cli::non_empty());
  app.add_option("--param", o.param, "plant parameter to search (max-param)");
  app.add_option("--theta0", o.theta0, "initial angle [rad] (default: the task's test angle)")
      ->check(rrl::cli::number_in(-100.0, 100.0));
  app.add_option("--set", o.set, "plant parameter NAME=VALUE held during the search");
  app.add_option("--lower", o.lower, "smallest value searched (default: the controller's)")
      ->check(rrl::cli::finite_number());
  app.add_option("--upper", o.upper, "largest value searched (default: 10 times the controller's)")
      ->check(rrl::cli::finite_number());
  app.add_option("--xtol", o.xtol, "resolution of the search")->check(rrl::cli::positive_number());
  app.add_option("--max-evaluations", o.max_evaluations, "budget of tests in all")
      ->check(rrl::cli::whole_in(1, rrl::cli::kMaxEvaluations));
  app.add_option("--global-evaluations", o.global_evaluations, "budget of the DIRECT-L phase")
      ->check(rrl::cli::whole_in(1, rrl::cli::kMaxEvaluations));
  app.add_option("--grid-step", o.grid_step, "also scan a grid with this step (max-param)")
      ->check(rrl::cli::positive_number());
  app.add_option("--scheme", o.scheme, "adc or vg-robust (min-gamma)")
      ->check(CLI::IsMember({"adc", "vg-robust"}));
  app.add_option("--method", o.method, "nlopt, sweep or both (min-gamma)")
      ->check(CLI::IsMember({"nlopt", "sweep", "both"}));
  app.add_option("--controllers", o.controllers, "learners per setting")
      ->check(rrl::cli::whole_in(1, rrl::cli::kMaxControllers));
  app.add_option("--trials", o.trials, "learning trials per learner")->check(rrl::cli::positive_int());
  app.add_option("--required", o.required, "learners that must swing up (min-gamma)")
      ->check(rrl::cli::positive_int());
  app.add_option("--seed", o.seed, "seed of the first learner (0 to 2^64 - 1)")
      ->check(rrl::cli::seed());
  app.add_option("--threads", o.threads, "threads (default: all cores; at most 1024)")
      ->check(rrl::cli::whole_in(0, rrl::cli::kMaxThreads));
  app.add_option("--gamma-lo", o.gamma_lo, "smallest γ searched (min-gamma)")
      ->check(rrl::cli::positive_number());
  app.add_option("--gamma-hi", o.gamma_hi, "largest γ searched (min-gamma)")
      ->check(rrl::cli::positive_number());
  app.add_option("--setting", o.setting,
                 "learner setting NAME=VALUE instead of the task's default (min-gamma, table1; "
                 "repeatable, as for pendulum_swingup)");
  app.add_option("--result", o.result,
                 "also write the result to this file (min-gamma, table1; a regular file or none)")
      ->check(rrl::cli::non_empty());
  app.add_flag("--quiet", o.quiet, "no progress lines");
  return rrl::cli::run(app, argc, argv, [&] {
    const std::string mode = "--search " + o.search;
    rrl::cli::refuse_unused(app, mode,
                            o.search == "max-param"   ? kMaxParamFlags
                            : o.search == "min-gamma" ? kMinGammaFlags
                                                      : kTable1Flags);
    if (o.search == "min-gamma" && o.method == "sweep")
      rrl::cli::refuse_unused(app, "--method sweep", kSweepFlags);
    if (!o.result.empty()) rrl::io::check_result_file(o.result, {}, "--result");
    if (o.search == "max-param") {
      if (o.controller.empty() || o.param.empty())
        throw std::invalid_argument("max-param needs --controller and --param");
      const json file = rrl::io::parse_controller_text(rrl::read_file(o.controller), o.controller);
      const std::string task = rrl::io::controller_task(file, o.controller);
      if (task == rrl::PendulumSwingUp::kName) return max_param<rrl::PendulumSwingUp>(file, o);
      if (task == rrl::CartPoleSwingUp::kName) return max_param<rrl::CartPoleSwingUp>(file, o);
      throw std::invalid_argument(o.controller + ": unknown task " + task);
    }
    if (o.search == "min-gamma") return min_gamma(o);
    return table1(o);
  });
}
