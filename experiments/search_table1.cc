// robustness_search table1: Table 1. K value-gradient controllers for each γ ∈ {0.25, 0.5,
// 1.0, ∞} (∞: the standard scheme), and the heaviest pendulum up to which each swings up from
// 5π/6 with μ = 0.01 without a gap, from the nominal 1 kg; a row is kept only whole.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rrl/cli/assignments.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/cli/stop.h"
#include "rrl/cli/validators.h"
#include "rrl/io/memory.h"
#include "rrl/io/settings.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/search/robustness.h"
#include "rrl/cli/search_flags.h"
#include "searches.h"

namespace rrl::programs {
namespace {

using namespace cli;  // the search pieces (rrl/cli/search_flags.h)

using nlohmann::json;
using Recipe = recipes::PendulumSwingUpRecipe;

using Table1Options = LearningSearchFlags;

const std::vector<double> kGammas = {0.25, 0.5, 1.0, std::numeric_limits<double>::infinity()};

learn::Scheme scheme_of(double gamma) {  // γ = ∞: the standard scheme
  return std::isinf(gamma) ? learn::Scheme::kValueGradientStandard
                           : learn::Scheme::kValueGradientRobust;
}

// Every row's settings, each checked (and its controllers' memory) before any work.
std::vector<learn::LearnerSettings> row_settings(const Table1Options& o) {
  std::vector<learn::LearnerSettings> all;
  for (double gamma : kGammas) {
    const problem::PendulumSwingUp task;
    const auto settings =
        cli::apply_settings(Recipe::default_settings(scheme_of(gamma)), o.setting);
    learn::check_step_counts(task, settings, "--setting");
    const auto one =
        learn::make_ngnet_learner(task, Recipe::architecture(), settings, o.learn.seed);
    io::check_memory(
        o.learn.controllers * (learn::learner_memory_bytes(one) + 16.0 * o.learn.trials),
        "--controllers " + std::to_string(o.learn.controllers));
    all.push_back(settings);
  }
  return all;
}

// The heaviest m up to which each controller swings up without a gap, searched from the nominal
// m up to 10 m; and what each search found. A controller that fails at the nominal mass, or
// whose learning diverged, counts 0 kg (docs/DEVIATIONS.md#mass-search).
template <class Learned>
std::vector<json> max_masses(const Learned& learned, const problem::PendulumSwingUp& task,
                             const Table1Options& o, std::vector<double>* masses) {
  masses->assign(learned.size(), 0.0);
  std::vector<json> found(learned.size());
  learn::parallel_for(
      static_cast<int>(learned.size()), cli::thread_count(o.learn.threads), [&](int k) {
        if (!learned[k].divergence.empty()) {  // learned nothing usable: 0 kg, flagged
          found[k] = {{"status", "diverged"}, {"evaluations", 0}};
          return;
        }
        search::BoundarySearchOptions s = boundary_options(o.boundary);
        s.lower = task.plant.m;
        s.upper = 10 * task.plant.m;
        const auto r = search::max_parameter(*learned[k].learner, "m", task.test_angle, s);
        (*masses)[k] = r.found ? r.value : 0.0;
        found[k] = nominal_json(r);
        found[k].erase("found");
        found[k].erase("value");  // max_m says it
      });
  return found;
}

// One row: learn, search, the masses' mean and standard deviation; nothing when stopped.
std::optional<json> table1_row(const Table1Options& o, double gamma,
                               const learn::LearnerSettings& settings, cli::Progress& progress) {
  problem::PendulumSwingUp task;  // m = 1.0 kg, μ = 0.01 (Table 1 protocol, NOTES.md)
  task.set_gamma(gamma);
  const auto learned = learn::learn_controllers(task, Recipe::architecture(), settings,
                                                cli::learn_options(o.learn, progress));
  if (cli::stop_requested().load()) return std::nullopt;
  std::vector<double> masses;
  const std::vector<json> found = max_masses(learned, task, o, &masses);
  if (cli::stop_requested().load()) return std::nullopt;  // a search was cut short
  double mean = 0.0, var = 0.0;
  for (double m : masses) mean += m / masses.size();
  for (double m : masses) var += (m - mean) * (m - mean) / std::max<size_t>(1, masses.size() - 1);
  json per = json::array();
  for (size_t k = 0; k < masses.size(); ++k) {
    per.push_back({{"seed", learned[k].seed}, {"max_m", masses[k]}});
    per.back().update(found[k]);
    if (!learned[k].divergence.empty()) per.back()["diverged"] = learned[k].divergence;
  }
  if (!o.learn.quiet)
    std::fprintf(stderr, "table1: γ = %g done: mean max m %.2f kg\n", gamma, mean);
  return json{{"gamma", io::inf_or_number(gamma)},
              {"scheme", learn::scheme_name(scheme_of(gamma))},
              {"mean_max_m", mean},
              {"std_max_m", std::sqrt(var)},
              {"settings", io::to_json(settings)},
              {"controllers", per}};
}

int table1(const Table1Options& o, const std::vector<std::string>& command_line) {
  cli::check_seed_range(o.learn.seed, o.learn.controllers);
  const std::vector<learn::LearnerSettings> settings = row_settings(o);
  cli::Progress progress("table1: learning", 4L * o.learn.trials * o.learn.controllers,
                         o.learn.quiet);
  cli::install_stop_handlers();
  json rows = json::array();
  for (size_t row = 0; row < kGammas.size() && !cli::stop_requested().load(); ++row) {
    const auto r = table1_row(o, kGammas[row], settings[row], progress);
    if (!r) break;  // this row is not complete: left out
    rows.push_back(*r);
  }
  json out = {{"format", "rrl-table1"},
              {"version", kTable1Version},
              {"search", "table1"},
              {"trials", o.learn.trials},
              {"controllers", o.learn.controllers},
              {"seed", o.learn.seed},
              {"theta0", problem::PendulumSwingUp().test_angle},
              {"mu", 0.01},
              {"paper", {{"0.25", 5.9}, {"0.5", 3.9}, {"1.0", 3.2}, {"inf", 3.1}}},
              {"rows", rows}};
  add_budget(out, o.boundary);
  if (cli::stop_requested().load()) out["interrupted"] = true;  // only then: as before
  return finish_search(o.result, out, 1, command_line);
}

}  // namespace

Search add_table1(CLI::App& app) {
  return make_search<Table1Options>(
      app, "table1", "Table 1: the heaviest pendulum swung up for γ = 0.25, 0.5, 1.0 and ∞",
      [](CLI::App& c, Table1Options& o) { add_learning_search_flags(c, o, "controller"); },
      [](const CLI::App&, const Table1Options& o, const std::vector<std::string>& command_line) {
        check_result(o.result);
        return table1(o, command_line);
      });
}

}  // namespace rrl::programs
