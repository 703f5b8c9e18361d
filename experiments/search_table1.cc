// robustness_search table1: Table 1. K value-gradient controllers for each γ ∈ {0.25, 0.5,
// 1.0, ∞} (∞: the standard scheme), and the heaviest pendulum up to which each swings up from
// 5π/6 with μ = 0.01 without a gap, from the nominal 1 kg; a row is kept only whole.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rrl/cli/assignments.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/cli/search_flags.h"
#include "rrl/cli/stop.h"
#include "rrl/cli/unit_journal.h"
#include "rrl/cli/validators.h"
#include "rrl/io/memory.h"
#include "rrl/io/settings.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/run/batch.h"
#include "rrl/search/robustness.h"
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
        "--controllers " + std::to_string(o.learn.controllers),
        io::thread_reserve_bytes(cli::thread_count(o.learn.threads)));
    all.push_back(settings);
  }
  return all;
}

// Unit (γ, seed) of row `row`: learn the controller, then the heaviest m up to which it swings
// up without a gap, searched from the nominal m up to 10 m. A controller that fails at the
// nominal mass, or whose learning diverged, counts 0 kg (docs/DEVIATIONS.md#mass-search).
// Nothing when a stop cut the learning or the search short.
run::Result table1_unit(const Table1Options& o, double gamma,
                        const learn::LearnerSettings& settings, std::uint64_t seed,
                        cli::Progress& progress) {
  problem::PendulumSwingUp task;  // m = 1.0 kg, μ = 0.01 (Table 1 protocol, NOTES.md)
  task.set_gamma(gamma);
  const auto learned = learn::learn_controller(
      task, Recipe::architecture(), settings, seed, o.learn.trials, [&](int) { progress.tick(); },
      &cli::stop_requested());
  json c = {{"seed", seed}, {"max_m", 0.0}};
  if (!learned.divergence.empty()) {  // learned nothing usable: 0 kg, flagged
    c.update({{"status", "diverged"}, {"evaluations", 0}, {"diverged", learned.divergence}});
    return c.dump();
  }
  if (!learned.complete) return std::nullopt;
  search::BoundarySearchOptions s = boundary_options(o.boundary);
  s.lower = task.plant.m;
  s.upper = 10 * task.plant.m;
  const auto r = search::max_parameter(*learned.learner, "m", task.test_angle, s);
  if (r.interrupted) return std::nullopt;
  c["max_m"] = r.found ? r.value : 0.0;
  json found = nominal_json(r);
  found.erase("found");
  found.erase("value");  // max_m says it
  c.update(found);
  return c.dump();
}

// Checks a unit before a resumed Table 1 adopts it: one of the table's (γ, seed) units holding
// that seed's controller, its heaviest mass in [0, 10 m] and the search's status.
void check_table1_unit(const std::string& id, const std::string& text,
                       const std::set<std::string>& ids) {
  cli::unit_check::known(id, ids);
  const json unit = cli::unit_check::object(text);
  const std::string seed = id.substr(id.rfind('-') + 1);
  if (cli::unit_check::member(unit, "seed", "number").dump() != seed)
    throw std::invalid_argument("its result is the controller of seed " + unit["seed"].dump() +
                                ", not " + seed);
  cli::unit_check::number(unit, "max_m", 0, 10 * problem::PendulumSwingUp().plant.m);
  cli::unit_check::member(unit, "status", "string");
}

// Row `row` from its units' results (all there): the masses' mean and standard deviation.
json table1_row(const Table1Options& o, double gamma, const learn::LearnerSettings& settings,
                const std::vector<run::Result>& results, size_t first) {
  json per = json::array();
  std::vector<double> masses;
  for (int k = 0; k < o.learn.controllers; ++k) {
    per.push_back(json::parse(*results[first + k]));
    masses.push_back(per.back()["max_m"].get<double>());
  }
  double mean = 0.0, var = 0.0;
  for (double m : masses) mean += m / masses.size();
  for (double m : masses) var += (m - mean) * (m - mean) / std::max<size_t>(1, masses.size() - 1);
  if (!o.learn.quiet)
    std::fprintf(stderr, "table1: γ = %g done: mean max m %.2f kg\n", gamma, mean);
  return json{{"gamma", io::inf_or_number(gamma)},
              {"scheme", learn::scheme_name(scheme_of(gamma))},
              {"mean_max_m", mean},
              {"std_max_m", std::sqrt(var)},
              {"settings", io::to_json(settings)},
              {"controllers", per}};
}

// Every row's units: (γ, seed) for each γ and the K seeds, row by row.
run::Batch table1_batch(const Table1Options& o, const std::vector<learn::LearnerSettings>& settings,
                        cli::Progress& progress) {
  run::Batch batch;
  for (double gamma : kGammas)
    for (int k = 0; k < o.learn.controllers; ++k)
      batch.ids.push_back(run::unit_id(
          {"gamma", run::number_part(gamma), "seed", std::to_string(o.learn.seed + k)}));
  batch.compute = [&o, &settings, &progress](int i, const std::atomic<bool>&) {
    const int row = i / o.learn.controllers, k = i % o.learn.controllers;
    return table1_unit(o, kGammas[row], settings[row], o.learn.seed + k, progress);
  };
  return batch;
}

int table1(const Table1Options& o, const std::vector<std::string>& command_line) {
  cli::check_seed_range(o.learn.seed, o.learn.controllers);
  const std::vector<learn::LearnerSettings> settings = row_settings(o);
  cli::Progress progress("table1: learning", 4L * o.learn.trials * o.learn.controllers,
                         o.learn.quiet);
  json out = {{"format", "rrl-table1"},
              {"version", kTable1Version},
              {"search", "table1"},
              {"trials", o.learn.trials},
              {"controllers", o.learn.controllers},
              {"seed", o.learn.seed},
              {"theta0", problem::PendulumSwingUp().test_angle},
              {"mu", 0.01},
              {"paper", {{"0.25", 5.9}, {"0.5", 3.9}, {"1.0", 3.2}, {"inf", 3.1}}},
              {"rows", json::array()}};
  add_budget(out, o.boundary);
  json study = out;
  study["settings"] = json::array();
  for (const auto& s : settings) study["settings"].push_back(io::to_json(s));
  const run::Batch batch = table1_batch(o, settings, progress);
  const std::set<std::string> ids(batch.ids.begin(), batch.ids.end());
  SearchJournal journal(
      o, "robustness_search table1", command_line, study,
      [&](const std::string& id, const std::string& text) { check_table1_unit(id, text, ids); });
  cli::install_stop_handlers();
  run::BatchOptions options;
  options.threads = cli::thread_count(o.learn.threads);
  options.journal = journal.get();
  options.stop = &cli::stop_requested();
  options.shard = shard_of(o.shard);
  options.on_remote_result = [&](int) {
    for (int t = 0; t < o.learn.trials; ++t) progress.tick();
  };
  const run::BatchResult r = run::run_batch(batch, options);
  if (r.partial && !r.stopped) return journal.finish_shard("table1", options.shard, r);
  // The rows in γ order up to the first one a stop left incomplete (a row is kept only whole).
  for (size_t row = 0; row < kGammas.size() && !r.results.empty(); ++row) {
    const size_t first = row * o.learn.controllers;
    bool whole = true;
    for (int k = 0; k < o.learn.controllers; ++k) whole = whole && r.results[first + k];
    if (!whole) break;
    out["rows"].push_back(table1_row(o, kGammas[row], settings[row], r.results, first));
  }
  if (r.stopped) out["interrupted"] = true;  // only then: as before
  journal.finish(r.stopped);
  return finish_search(o.result, out, 1, command_line);
}

}  // namespace

Search add_table1(CLI::App& app) {
  return make_search<Table1Options>(
      app, "table1", "Table 1: the heaviest pendulum swung up for γ = 0.25, 0.5, 1.0 and ∞",
      [](CLI::App& c, Table1Options& o) {
        add_learning_search_flags(c, o, "controller");
        add_search_shard_flag(c, o);
      },
      [](const CLI::App& command, const Table1Options& o,
         const std::vector<std::string>& command_line) {
        check_budget(command, o.boundary);
        const double m = problem::PendulumSwingUp().plant.m;  // searched from m to 10 m
        check_resolution(m, 10 * m, o.boundary, "m", "from the nominal to 10 times it");
        check_result(o.result);
        return table1(o, command_line);
      });
}

}  // namespace rrl::programs
