// Table 1 as a study (rrl/study/table1.h).

#include "rrl/study/table1.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rrl/io/memory.h"
#include "rrl/io/settings.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/run/batch.h"
#include "rrl/search/robustness.h"
#include "rrl/study/assignments.h"
#include "rrl/study/progress.h"
#include "rrl/study/stop.h"
#include "rrl/study/unit_check.h"
#include "rrl/study/unit_study.h"

namespace rrl::study {
namespace {

using nlohmann::json;
using Recipe = recipes::PendulumSwingUpRecipe;

const std::vector<double> kGammas = {0.25, 0.5, 1.0, std::numeric_limits<double>::infinity()};

learn::Scheme scheme_of(double gamma) {  // γ = ∞: the standard scheme
  return std::isinf(gamma) ? learn::Scheme::kValueGradientStandard
                           : learn::Scheme::kValueGradientRobust;
}

// Every row's settings, each checked (and its controllers' memory) before any work.
std::vector<learn::LearnerSettings> row_settings(const LearningSearch& o) {
  std::vector<learn::LearnerSettings> all;
  for (double gamma : kGammas) {
    const problem::PendulumSwingUp task;
    const auto settings = recipes::apply_setting_values(o.setting, "--setting",
                                                        Recipe::default_settings(scheme_of(gamma)));
    learn::check_step_counts(task, settings, "--setting");
    const auto one =
        learn::make_ngnet_learner(task, Recipe::architecture(), settings, o.learn.seed);
    io::check_memory(
        o.learn.controllers * (learn::learner_memory_bytes(one) + 16.0 * o.learn.trials),
        "--controllers " + std::to_string(o.learn.controllers),
        io::thread_reserve_bytes(thread_count(o.learn.threads)));
    all.push_back(settings);
  }
  return all;
}

// Unit (γ, seed) of row `row`: learn the controller, then the heaviest m up to which it swings
// up without a gap, searched from the nominal m up to 10 m. A controller that fails at the
// nominal mass, or whose learning diverged, counts 0 kg (docs/DEVIATIONS.md#mass-search).
// Nothing when a stop cut the learning or the search short.
run::Result table1_unit(const LearningSearch& o, double gamma,
                        const learn::LearnerSettings& settings, std::uint64_t seed,
                        Progress& progress) {
  problem::PendulumSwingUp task;  // m = 1.0 kg, μ = 0.01 (Table 1 protocol, NOTES.md)
  task.set_gamma(gamma);
  const auto learned = learn::learn_controller(
      task, Recipe::architecture(), settings, seed, o.learn.trials, [&](int) { progress.tick(); },
      &stop_requested());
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
  unit_check::known(id, ids);
  const json unit = unit_check::object(text);
  const std::string seed = id.substr(id.rfind('-') + 1);
  if (unit_check::member(unit, "seed", "number").dump() != seed)
    throw std::invalid_argument("its result is the controller of seed " + unit["seed"].dump() +
                                ", not " + seed);
  unit_check::number(unit, "max_m", 0, 10 * problem::PendulumSwingUp().plant.m);
  unit_check::member(unit, "status", "string");
}

// Row `row` from its units' results (all there): the masses' mean and standard deviation.
json table1_row(const LearningSearch& o, double gamma, const learn::LearnerSettings& settings,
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
run::Batch table1_batch(const LearningSearch& o,
                        const std::vector<learn::LearnerSettings>& settings, Progress& progress) {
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

}  // namespace

int table1(const LearningSearch& o, const std::vector<std::string>& command_line) {
  check_seed_range(o.learn.seed, o.learn.controllers);
  const std::vector<learn::LearnerSettings> settings = row_settings(o);
  Progress progress("table1: learning", 4L * o.learn.trials * o.learn.controllers, o.learn.quiet);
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
  UnitStudy units("robustness_search table1", {o.learn.threads, o.shard, o.learn.quiet},
                  search_units_folder(o.result, o.resume, "robustness_search table1", command_line,
                                      study, [ids](const std::string& id, const std::string& text) {
                                        check_table1_unit(id, text, ids);
                                      }));
  const run::BatchResult r = units.run(batch, &progress, o.learn.trials, true);
  if (const std::optional<int> code = units.ended_here(r)) return *code;
  // The rows in γ order up to the first one a stop left incomplete (a row is kept only whole).
  for (size_t row = 0; row < kGammas.size() && !r.results.empty(); ++row) {
    const size_t first = row * o.learn.controllers;
    bool whole = true;
    for (int k = 0; k < o.learn.controllers; ++k) whole = whole && r.results[first + k];
    if (!whole) break;
    out["rows"].push_back(table1_row(o, kGammas[row], settings[row], r.results, first));
  }
  if (r.stopped) out["interrupted"] = true;  // only then: as before
  units.finish(r.stopped);
  return finish_search(o.result, out, 1, command_line);
}

}  // namespace rrl::study
