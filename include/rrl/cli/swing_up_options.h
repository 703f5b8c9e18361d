#pragma once
/// \file
/// The options of a swing-up learning program (pendulum_swingup, cartpole_swingup, the `learn`
/// of a user's task program: cli/task_program.h) and their rules: which task and which learner
/// settings a command line asks for, refusing every flag the scheme or the task does not use
/// (docs/RELIABILITY.md#every-flag-is-used-or-refused).

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rrl/cli/assignments.h"
#include "rrl/cli/format.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/cli/unit_journal.h"
#include "rrl/cli/validators.h"
#include "rrl/detect.h"
#include "rrl/learn/angle_grid.h"
#include "rrl/learn/settings.h"
#include "rrl/problem/linear_game.h"
#include "rrl/recipes/concept.h"

namespace rrl::cli {

struct SwingUpOptions {
  std::string scheme = "vg-robust";
  double gamma = 0.0;                   // 0: the recipe's γ for the scheme
  cli::LearnFlags learn;                // --trials 1000 --controllers 10 --seed 1, all cores
  std::string input_gain;               // empty: not given (model)
  std::string angle_grid = "periodic";  // the networks' angle axes (learn/angle_grid.h)
  std::string out;
  bool replace = false;
  bool resume = false;  // go on from the units an earlier run of the same study kept
  std::string shard;    // --shard K/N (empty: the whole study)
  std::vector<std::string> set;
  std::vector<std::string> setting;
  std::vector<double> w_max;           // empty: the task's w_j^max
  std::vector<std::string> arguments;  // the command line, recorded in the run folder
};

namespace internal {
template <class C>
using CostMaximum = decltype(std::declval<C&>().maximum);
}  // namespace internal

/// Whether Task's disturbance channels have bounds w_j^max (reward/costs.h SaturatingCost,
/// reward/channel_cost.h), which --w-max sets.
template <class Task>
inline constexpr bool kHasDisturbanceBounds =
    detected<internal::CostMaximum, typename decltype(Task{}.disturbance_cost)::value_type>;

/// --w-max's help for Task's defaults ("" for a task without bounds: no such flag).
template <class Task>
std::string w_max_help() {
  if constexpr (!kHasDisturbanceBounds<Task>) {
    return "";
  } else {
    std::string defaults;
    for (const auto& d : Task{}.disturbance_cost)
      defaults += (defaults.empty() ? "" : ",") + cli::formatted("%g", d.maximum);
    return "the disturbances' bounds w_j^max, comma-separated, one per disturbance (default " +
           defaults + "): with their prices they set the robustness (C.9)";
  }
}

/// The flags of a swing-up program; `schemes` are those its task is learned with.
/// `gamma_default` says in --help what a robust scheme's γ is without --gamma; `w_max` is
/// --w-max's help, empty for a task without disturbance bounds (w_max_help).
inline void add_swing_up_options(CLI::App& app, SwingUpOptions& o,
                                 const std::vector<std::string>& schemes,
                                 const std::string& gamma_default, const std::string& w_max) {
  std::string names;
  for (const std::string& s : schemes) names += (names.empty() ? "" : ", ") + s;
  app.add_option("--scheme", o.scheme, names)->check(CLI::IsMember(schemes));
  app.add_option("--gamma", o.gamma,
                 "robustness parameter γ of the robust schemes (default: " + gamma_default + ")")
      ->check(cli::positive_number());
  cli::add_learn_flags(app, o.learn);
  app.add_option("--input-gain", o.input_gain,
                 "value-gradient input gain: model (D.9, the default) or exact")
      ->check(CLI::IsMember({"model", "exact"}));
  std::vector<std::string> grids;
  for (const auto& choice : learn::Choices<learn::AngleGrid>::kNames)
    grids.push_back(choice.second);
  app.add_option("--angle-grid", o.angle_grid,
                 "the networks' axes over the plant's angles (the states periodic() marks): "
                 "periodic (one period [-pi, pi), the default), bounded (centres over [-pi, pi] "
                 "inclusive, fed the angle unwrapped as the plant integrates it) or wrapped (the "
                 "same centres, fed the angle wrapped into [-pi, pi))")
      ->check(CLI::IsMember(grids));
  cli::add_set_flag(app, o.set, "plant parameter NAME=VALUE to learn with (repeatable)");
  cli::add_setting_flag(app, o.setting);
  // Parsed as one list (cli::number_list), not by CLI11's delimiter, which drops an empty value.
  if (!w_max.empty())
    app.add_option_function<std::string>(
           "--w-max",
           [&o](const std::string& text) {
             o.w_max = cli::number_list(text, "--w-max", cli::number_in(0.0, 1e6, true));
           },
           w_max)
        ->type_name("W1,W2,...");
  app.add_option("--out", o.out, "results folder (created; must not hold an earlier run)")
      ->required()
      ->check(cli::non_empty());
  auto* replace = app.add_flag("--replace", o.replace,
                               "replace the earlier run in --out (its files only; other files "
                               "stay)");
  app.add_flag("--resume", o.resume,
               "go on from the controllers an earlier, interrupted run of the same command kept "
               "in --out (docs/CLUSTER.md#resume)")
      ->excludes(replace);
  add_shard_flag(app, o.shard);
}

/// The γ a swing-up run learns with: ∞ for a standard scheme; for a robust one --gamma, else
/// the recipe's printed_gamma when it has one, else the rule of problem/linear_game.h (kGammaMargin
/// γ* of the plant, with --set applied, linearised at the goal, discounted with the run's τ).
/// Only for a task with a γ.
template <class Recipe>
double swing_up_gamma(const SwingUpOptions& o, learn::Scheme scheme) {
  if (!learn::is_robust(scheme)) return std::numeric_limits<double>::infinity();
  if (o.gamma > 0) return o.gamma;
  if constexpr (recipes::has_printed_gamma<Recipe>) {
    return Recipe::printed_gamma(scheme);
  } else {
    typename Recipe::Problem task;
    cli::apply_sets(task.plant, o.set);
    const double tau = cli::apply_settings(Recipe::default_settings(scheme), o.setting).tau;
    try {
      return problem::robust_rule(task, tau).gamma;
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument("--gamma is required for the robust scheme " + o.scheme + ": " +
                                  "the linearised game of " + Recipe::Problem::kName +
                                  " gives no γ* (" + e.what() + ")");
    }
  }
}

/// Sets the task's robustness from --gamma (a task with a γ) and --w-max (one with bounded
/// disturbances), refusing the flag the task or the scheme has no use for.
template <class Recipe, class Task>
void set_robustness(const SwingUpOptions& o, learn::Scheme scheme, Task& task) {
  const std::string name = Task::kName;
  if constexpr (Task::kHasGamma) {
    if (o.gamma > 0 && !learn::is_robust(scheme))
      throw std::invalid_argument("--gamma is for the robust schemes (adc, vg-robust): " +
                                  o.scheme + " learns without a disturber");
    if (o.gamma > 0) check_gamma(o.gamma, "--gamma");
    task.set_gamma(swing_up_gamma<Recipe>(o, scheme));
  } else if (o.gamma > 0) {
    throw std::invalid_argument(name + " has no gamma: its disturbance costs set the robustness");
  }
  if (o.w_max.empty()) return;
  if constexpr (kHasDisturbanceBounds<Task>) {
    if (!learn::is_robust(scheme))
      throw std::invalid_argument("--w-max is for the robust scheme: " + o.scheme +
                                  " learns without a disturber");
    if (o.w_max.size() != task.disturbance_cost.size())
      throw std::invalid_argument("--w-max: give " + std::to_string(task.disturbance_cost.size()) +
                                  " values, not " + std::to_string(o.w_max.size()));
    for (size_t j = 0; j < o.w_max.size(); ++j) task.disturbance_cost[j].maximum = o.w_max[j];
  } else {
    throw std::invalid_argument(name + " has no --w-max: its disturbance is unbounded");
  }
}

/// The task of a swing-up run: --set, --gamma and --w-max applied and checked.
template <class Recipe>
typename Recipe::Problem swing_up_task(const SwingUpOptions& o, learn::Scheme scheme) {
  typename Recipe::Problem task;
  cli::apply_sets(task.plant, o.set);
  set_robustness<Recipe>(o, scheme, task);
  task.validate();
  return task;
}

/// The networks of a swing-up run: the recipe's, with --angle-grid applied to the angle axes.
template <class Recipe>
learn::NGnetArchitecture swing_up_architecture(const SwingUpOptions& o) {
  using Plant = typename Recipe::Problem::Plant;
  return learn::with_angle_grid<Plant>(
      Recipe::architecture(), learn::parse_choice<learn::AngleGrid>(o.angle_grid, "--angle-grid"));
}

/// The learner settings of a swing-up run, checked with the rules of the controller reader.
template <class Recipe, class Task>
learn::LearnerSettings swing_up_settings(const SwingUpOptions& o, learn::Scheme scheme,
                                         const Task& task) {
  if (!o.input_gain.empty() && !learn::is_value_gradient(scheme))
    throw std::invalid_argument("--input-gain is for the value-gradient schemes: " + o.scheme +
                                " has an actor");
  learn::LearnerSettings settings = Recipe::default_settings(scheme);
  settings.input_gain =
      o.input_gain == "exact" ? learn::InputGain::kExact : learn::InputGain::kLearnedModel;
  settings = cli::apply_settings(settings, o.setting);
  learn::check_step_counts(task, settings, "--setting");
  return settings;
}

}  // namespace rrl::cli
