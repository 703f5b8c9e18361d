#pragma once
/// \file
/// A swing-up learning program for any recipe (recipes/concept.h), as pendulum_swingup and
/// cartpole_swingup are built and as the `learn` of a user's task program (cli/task_program.h)
/// is: learn K controllers of one scheme on the recipe's task, then write every controller, the
/// learning curves, the summary and the task's own files (rrl/cli/run_report.h says what is kept
/// when some diverge or a stop cuts the run short).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rrl/cli/controller_units.h"
#include "rrl/cli/program.h"
#include "rrl/cli/progress.h"
#include "rrl/cli/run_report.h"
#include "rrl/cli/stop.h"
#include "rrl/cli/swing_up_options.h"
#include "rrl/cli/unit_journal.h"
#include "rrl/io/controller.h"
#include "rrl/io/memory.h"
#include "rrl/io/output.h"
#include "rrl/io/provenance.h"
#include "rrl/io/settings.h"
#include "rrl/learn/controllers.h"
#include "rrl/run/cluster.h"

namespace rrl::cli {

/// What learning `controllers` controllers of `learner_bytes` each (learn::learner_memory_bytes)
/// over `trials` trials takes: each holds its learner and its learning curve until the end
/// (per trial: t_up and its JSON in the summary, CSV text), and one controller at a time is
/// serialised (per weight: a JSON value and its text).
inline double learning_memory_bytes(double learner_bytes, long controllers, long trials) {
  constexpr double kPerTrial = 64, kPerSerialisedWeight = 48;
  return controllers * (learner_bytes + kPerTrial * trials) +
         kPerSerialisedWeight * (learner_bytes / sizeof(double));
}

/// Refuses a run whose controllers would not fit in memory (io/memory.h, learning_memory_bytes).
template <class Task>
void check_swing_up_memory(const SwingUpOptions& o, const Task& task,
                           const learn::NGnetArchitecture& architecture,
                           const learn::LearnerSettings& settings) {
  const auto one = learn::make_ngnet_learner(task, architecture, settings, o.learn.seed);
  io::check_memory(
      learning_memory_bytes(learn::learner_memory_bytes(one), o.learn.controllers, o.learn.trials),
      "--controllers " + std::to_string(o.learn.controllers) + " --trials " +
          std::to_string(o.learn.trials),
      io::thread_reserve_bytes(std::min(o.learn.controllers, cli::thread_count(o.learn.threads))));
}

/// summary.json's format (docs/FORMATS.md#swing-up-summaryjson).
inline constexpr const char* kSwingUpSummaryFormat = "rrl-swing-up-summary";
inline constexpr int kSwingUpSummaryVersion = 1;

/// summary.json's keys about what was asked: format, provenance, program, task, scheme, γ or
/// w^max, the input gain, the angle grid, the run's size, the plant, the settings learned with and
/// those printed.
template <class Recipe, class Task>
nlohmann::json swing_up_summary(const std::string& program, const SwingUpOptions& o,
                                learn::Scheme scheme, const Task& task,
                                const learn::LearnerSettings& settings) {
  nlohmann::json summary = {{"format", kSwingUpSummaryFormat},
                            {"version", kSwingUpSummaryVersion},
                            {"provenance", io::provenance(o.arguments)},
                            {"program", program},
                            {"task", Task::kName},
                            {"scheme", o.scheme},
                            {"gamma", nullptr},
                            {"trials", o.learn.trials},
                            {"controllers", o.learn.controllers},
                            {"seed", o.learn.seed},
                            {"parameters", io::parameters_to_json(task.plant)},
                            {"settings", io::to_json(settings)}};
  if constexpr (Task::kHasGamma)
    summary["gamma"] = io::inf_or_number(swing_up_gamma<Recipe>(o, scheme));
  if constexpr (kHasDisturbanceBounds<Task>) {
    nlohmann::json w_max = nlohmann::json::array();
    for (const auto& d : task.disturbance_cost) w_max.push_back(io::inf_or_number(d.maximum));
    summary["w_max"] = w_max;
  }
  summary["input_gain"] =
      learn::is_value_gradient(scheme) ? (o.input_gain.empty() ? "model" : o.input_gain) : "none";
  summary["angle_grid"] = o.angle_grid;
  if constexpr (recipes::has_printed_settings<Recipe>) {
    const recipes::PrintedSettings printed = Recipe::printed_settings(scheme);
    summary["printed_settings"] = io::printed_to_json(printed.values, printed.not_printed);
  } else {
    summary["printed_settings"] = nullptr;  // a recipe of one's own plant prints nothing
  }
  return summary;
}

/// Writes the run into `folder`, each file atomically: the finished controllers (with the
/// summary's provenance), their learning curves, `extra(kept, folder)` (only for a run not
/// interrupted) and the summary. Nothing when nothing finished and the run was interrupted.
template <class Task, class Extra>
void write_swing_up(io::RunFolder& folder, std::vector<learn::LearnedController<Task>>& controllers,
                    const cli::RunReport& report, nlohmann::json summary, int trials,
                    const Extra& extra) {
  for (int k : report.finished()) {
    const nlohmann::json file =
        io::controller_to_json(*controllers[k].learner, controllers[k].seed, summary["provenance"]);
    folder.write("controller-" + std::to_string(k) + ".json", file.dump() + "\n");
  }
  if (!report.finished().empty()) {
    folder.write("learning_curves.csv", report.learning_curves_csv(trials));
    if (!report.interrupted()) {
      std::vector<learn::LearnedController<Task>> kept;  // the task's own files use these
      for (int k : report.finished()) kept.push_back(std::move(controllers[k]));
      extra(kept, folder);
    }
  }
  if (report.finished().empty() && report.interrupted()) return;
  summary.update(report.summary());
  folder.write("summary.json", summary.dump(1) + "\n");
  folder.finish(report.interrupted() ? "interrupted" : "complete");
}

/// The whole program after parsing: checks everything before the work, claims the folder (the
/// root), learns the controllers as units over the study's processes (cli/controller_units.h),
/// writes; the exit code (rrl/cli/program.h).
template <class Recipe, class Extra>
int run_swing_up(const std::string& program, const SwingUpOptions& o, const Extra& extra) {
  static_assert(recipes::check_recipe<Recipe>());
  const learn::Scheme scheme = learn::parse_scheme(o.scheme);
  cli::check_seed_range(o.learn.seed, o.learn.controllers);
  const auto task = swing_up_task<Recipe>(o, scheme);
  const learn::LearnerSettings settings = swing_up_settings<Recipe>(o, scheme, task);
  const learn::NGnetArchitecture architecture = swing_up_architecture<Recipe>(o);
  check_swing_up_memory(o, task, architecture, settings);
  const nlohmann::json summary = swing_up_summary<Recipe>(program, o, scheme, task, settings);
  std::optional<io::RunFolder> folder;
  run::Journal journal;
  if (run::is_root()) {
    nlohmann::json study = summary;
    study.erase("provenance");
    folder.emplace(
        o.out,
        io::RunFolder::Options{
            "--out",
            program,
            o.arguments,
            {"controller-*.json", "learning_curves.csv", "summary.json", "surface.csv", kUnitFiles},
            o.replace,
            io::to_json(settings),
            o.resume,
            study,
            {},
            [&](const std::string& id, const std::string& text) {
              check_learned_unit(id, text, task, io::to_json(settings), o.learn.seed,
                                 o.learn.controllers, o.learn.trials);
            }});
    journal = folder_journal(*folder);
  }
  cli::Progress progress(program + " " + o.scheme,
                         static_cast<long>(o.learn.trials) * o.learn.controllers, o.learn.quiet);
  cli::install_stop_handlers();
  run::BatchOptions units;
  units.journal = folder ? &journal : nullptr;
  units.stop = &cli::stop_requested();
  units.shard = shard_of(o.shard);
  units.on_remote_result = [&](int) {
    for (int t = 0; t < o.learn.trials; ++t) progress.tick();
  };
  auto learned = learn_controller_units(task, architecture, settings,
                                        cli::learn_options(o.learn, progress), units);
  if (!folder) return learned.batch.stopped ? kInterrupted : 0;  // the root writes
  if (learned.batch.partial && !learned.batch.stopped)
    return finish_shard(*folder, program, units.shard, learned.batch);
  auto& controllers = learned.controllers;
  const cli::RunReport report(controllers);
  write_swing_up(*folder, controllers, report, summary, o.learn.trials, extra);
  return report.finish(program, o.scheme, o.learn.trials, o.out);
}

/// The task's own files of a learning run: none (what learn_main writes without `extra`).
struct NoExtraFiles {
  template <class Controllers>
  void operator()(const Controllers&, io::RunFolder&) const {}
};

/// The whole learning program of `Recipe`, as a main: `program` names it in messages and files,
/// `schemes` are those it offers (the recipe's problem decides which make sense),
/// `extra(kept, folder)` writes the task's own files. The exit codes of rrl/cli/program.h.
template <class Recipe, class Extra = NoExtraFiles>
int learn_main(int argc, char** argv, const std::string& program, const std::string& description,
               const std::vector<std::string>& schemes, const Extra& extra = {}) {
  CLI::App app{description, program};
  SwingUpOptions o;
  add_swing_up_options(
      app, o, schemes,
      recipes::has_printed_gamma<Recipe> ? "the paper's" : "none: give it for a robust scheme",
      w_max_help<typename Recipe::Problem>());
  o.arguments = arguments(argc, argv);
  return run(app, o.arguments, [&] { return run_swing_up<Recipe>(program, o, extra); });
}

}  // namespace rrl::cli
