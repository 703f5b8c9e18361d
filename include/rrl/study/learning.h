#pragma once
/// \file
/// A swing-up learning study for any recipe (recipes/concept.h), as pendulum_swingup and
/// cartpole_swingup run it and as the `learn` of a user's task program (cli/task_program.h)
/// does: learn K controllers of one scheme on the recipe's task, then write every controller,
/// the learning curves, the summary and the task's own files (study/run_report.h says what is
/// kept when some diverge or a stop cuts the run short). The flags are cli/swing_up_options.h's.

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/io/controller.h"
#include "rrl/io/memory.h"
#include "rrl/io/output.h"
#include "rrl/io/provenance.h"
#include "rrl/io/settings.h"
#include "rrl/learn/controllers.h"
#include "rrl/recipes/request.h"
#include "rrl/study/controller_units.h"
#include "rrl/study/learning_run.h"
#include "rrl/study/progress.h"
#include "rrl/study/run_report.h"
#include "rrl/study/unit_study.h"

namespace rrl::study {

/// What a learning study asks: the recipe's part (the task, the settings, the networks), the
/// run's size, the run folder (`out`; --replace or --resume, --shard K/N) and the command line
/// recorded in it.
struct SwingUpRequest {
  recipes::LearningRequest learning;
  LearningRun learn;
  std::string out;
  bool replace = false, resume = false;
  std::string shard;
  std::vector<std::string> arguments;
};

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
void check_swing_up_memory(const LearningRun& run, const Task& task,
                           const learn::NGnetArchitecture& architecture,
                           const learn::LearnerSettings& settings) {
  const auto one = learn::make_ngnet_learner(task, architecture, settings, run.seed);
  io::check_memory(
      learning_memory_bytes(learn::learner_memory_bytes(one), run.controllers, run.trials),
      "--controllers " + std::to_string(run.controllers) + " --trials " +
          std::to_string(run.trials),
      io::thread_reserve_bytes(std::min(run.controllers, thread_count(run.threads))));
}

/// summary.json's format (docs/FORMATS.md#swing-up-summaryjson).
inline constexpr const char* kSwingUpSummaryFormat = "rrl-swing-up-summary";
inline constexpr int kSwingUpSummaryVersion = 1;

/// The input gain a summary records: "none" without a value gradient, else the request's.
inline std::string summary_input_gain(const recipes::LearningRequest& r) {
  if (!learn::is_value_gradient(r.scheme)) return "none";
  return r.input_gain ? learn::choice_name(*r.input_gain) : "model";
}

/// summary.json's keys about what was asked: format, provenance, program, task, scheme, γ or
/// w^max, the input gain, the angle grid, the run's size, the plant, the settings learned with
/// and those printed.
template <class Recipe, class Task>
nlohmann::json swing_up_summary(const std::string& program, const SwingUpRequest& o,
                                const Task& task, const learn::LearnerSettings& settings) {
  const recipes::LearningRequest& r = o.learning;
  nlohmann::json summary = {{"format", kSwingUpSummaryFormat},
                            {"version", kSwingUpSummaryVersion},
                            {"provenance", io::provenance(o.arguments)},
                            {"program", program},
                            {"task", Task::kName},
                            {"scheme", learn::scheme_name(r.scheme)},
                            {"gamma", nullptr},
                            {"trials", o.learn.trials},
                            {"controllers", o.learn.controllers},
                            {"seed", o.learn.seed},
                            {"parameters", io::parameters_to_json(task.plant)},
                            {"settings", io::to_json(settings)}};
  if constexpr (Task::kHasGamma)
    summary["gamma"] = io::inf_or_number(recipes::robust_gamma<Recipe>(r));
  if constexpr (recipes::kHasDisturbanceBounds<Task>) {
    nlohmann::json w_max = nlohmann::json::array();
    for (const auto& d : task.disturbance_cost) w_max.push_back(io::inf_or_number(d.maximum));
    summary["w_max"] = w_max;
  }
  summary["input_gain"] = summary_input_gain(r);
  summary["angle_grid"] = learn::choice_name(r.angle_grid);
  if constexpr (recipes::has_printed_settings<Recipe>) {
    const recipes::PrintedSettings printed = Recipe::printed_settings(r.scheme);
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
                    const RunReport& report, nlohmann::json summary, int trials,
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

/// The run folder of a learning study: its outputs, settings and study (the summary without
/// provenance); each unit checked before a resumed run adopts it.
template <class Task>
UnitFolder swing_up_folder(const std::string& program, const SwingUpRequest& o, const Task& task,
                           const learn::LearnerSettings& settings, const nlohmann::json& summary) {
  nlohmann::json study = summary;
  study.erase("provenance");
  return {o.out,
          {"--out",
           program,
           o.arguments,
           {"controller-*.json", "learning_curves.csv", "summary.json", "surface.csv", kUnitFiles},
           o.replace,
           io::to_json(settings),
           o.resume,
           study,
           {},
           [task, settings = io::to_json(settings), run = o.learn](const std::string& id,
                                                                   const std::string& text) {
             check_learned_unit(id, text, task, settings, run.seed, run.controllers, run.trials);
           }}};
}

/// The whole study: checks everything before the work, claims the folder (the root), learns
/// the controllers as units over the study's processes (study/controller_units.h), writes; the
/// exit code (study/ending.h).
template <class Recipe, class Extra>
int run_swing_up(const std::string& program, const SwingUpRequest& o, const Extra& extra) {
  static_assert(recipes::check_recipe<Recipe>());
  using Task = typename Recipe::Problem;
  check_seed_range(o.learn.seed, o.learn.controllers);
  const Task task = recipes::make_task<Recipe>(o.learning);
  const learn::LearnerSettings settings = recipes::make_settings<Recipe>(o.learning, task);
  const learn::NGnetArchitecture architecture = recipes::make_architecture<Recipe>(o.learning);
  check_swing_up_memory(o.learn, task, architecture, settings);
  const nlohmann::json summary = swing_up_summary<Recipe>(program, o, task, settings);
  UnitStudy study(program, {o.learn.threads, o.shard, o.learn.quiet},
                  swing_up_folder(program, o, task, settings, summary));
  Progress progress(program + " " + learn::scheme_name(o.learning.scheme),
                    static_cast<long>(o.learn.trials) * o.learn.controllers, o.learn.quiet);
  const learn::LearnOptions learn = learn_options(o.learn, progress);
  run::BatchResult r = study.run(controller_batch(task, architecture, settings, learn), &progress,
                                 o.learn.trials, false);
  if (const std::optional<int> code = study.ended_here(r)) return *code;
  auto controllers = learned_controllers<Task>(r, learn);
  const RunReport report(controllers);
  write_swing_up(*study.folder(), controllers, report, summary, o.learn.trials, extra);
  return report.finish(program, learn::scheme_name(o.learning.scheme), o.learn.trials, o.out);
}

/// The task's own files of a learning run: none (what learn_main writes without `extra`).
struct NoExtraFiles {
  template <class Controllers>
  void operator()(const Controllers&, io::RunFolder&) const {}
};

}  // namespace rrl::study
