#pragma once
/// \file
/// What a learning run asks of a recipe, as a value (the programs' flags, task_main's, a Python
/// call all build it): the scheme, γ, the disturbance bounds, the plant's values, the learner
/// settings instead of the recipe's defaults, the input gain and the angle grid. It builds the
/// task, the settings and the networks, with every part the scheme or the task has no use for
/// refused (docs/RELIABILITY.md#every-flag-is-used-or-refused), each message naming the part
/// by the name its caller gave it (RequestNames: the flags, or Python's arguments).

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rrl/detect.h"
#include "rrl/io/settings.h"
#include "rrl/io/text.h"
#include "rrl/learn/angle_grid.h"
#include "rrl/learn/settings.h"
#include "rrl/plant/parameters.h"
#include "rrl/problem/linear_game.h"
#include "rrl/recipes/concept.h"

namespace rrl::recipes {

/// A plant parameter's value by name (plant/parameters.h).
struct ParameterValue {
  std::string name;
  double value = 0.0;
};

/// A learner setting's value by name (learn/settings.h's fields; io::SettingValue).
struct SettingValue {
  std::string name;
  io::SettingValue value;
};

/// What the parts of a request are called in messages: the programs' flags by default.
struct RequestNames {
  std::string plant = "--set", settings = "--setting", gamma = "--gamma", w_max = "--w-max",
              input_gain = "--input-gain";
};

struct LearningRequest {
  learn::Scheme scheme = learn::Scheme::kValueGradientRobust;
  double gamma = 0.0;                  ///< 0: the recipe's γ for a robust scheme
  std::vector<double> w_max;           ///< the disturbances' bounds; empty: the task's
  std::vector<ParameterValue> plant;   ///< in order; a name at most once
  std::vector<SettingValue> settings;  ///< instead of the recipe's defaults; a name at most once
  std::optional<learn::InputGain> input_gain;                 ///< none: the learned model (D.9)
  learn::AngleGrid angle_grid = learn::AngleGrid::kPeriodic;  ///< learn/angle_grid.h
  RequestNames names;
};

namespace internal {
template <class C>
using CostMaximum = decltype(std::declval<C&>().maximum);

template <class Values>
void refuse_repeats(const Values& values, const std::string& what) {
  for (size_t i = 0; i < values.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (values[j].name == values[i].name)
        throw std::invalid_argument(what + " " + values[i].name + " is given twice");
}
}  // namespace internal

/// Whether Task's disturbance channels have bounds w_j^max (reward/costs.h SaturatingCost,
/// reward/channel_cost.h), which a request's w_max sets.
template <class Task>
inline constexpr bool kHasDisturbanceBounds =
    detected<internal::CostMaximum, typename decltype(Task{}.disturbance_cost)::value_type>;

/// `values` applied to `plant` in order, each name at most once; a value the plant refuses is
/// refused naming it as `name` gave it ("--set m=0: pendulum: parameter m = 0 kg must be > 0").
template <class Plant>
void apply_plant_values(const std::vector<ParameterValue>& values, const std::string& name,
                        Plant& plant) {
  internal::refuse_repeats(values, name);
  for (const ParameterValue& p : values) try {
      plant::set_parameter(plant, p.name, p.value);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(name + " " + p.name + "=" + io::exact_number(p.value) + ": " +
                                  e.what());
    }
}

/// "NAME=VALUE" of each value, as a study records what it was asked.
inline std::vector<std::string> plant_value_texts(const std::vector<ParameterValue>& values) {
  std::vector<std::string> texts;
  for (const ParameterValue& p : values) texts.push_back(p.name + "=" + io::exact_number(p.value));
  return texts;
}

/// `settings` with `values` applied in order (each name at most once), validated; refusals name
/// the values as `name` gave them.
inline learn::LearnerSettings apply_setting_values(const std::vector<SettingValue>& values,
                                                   const std::string& name,
                                                   learn::LearnerSettings settings) {
  internal::refuse_repeats(values, name);
  for (const SettingValue& v : values) io::assign_setting(&settings, v.name, v.value, name);
  try {
    settings.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
  return settings;
}

/// The request's plant values applied to `plant`.
template <class Plant>
void apply_plant_values(const LearningRequest& r, Plant& plant) {
  apply_plant_values(r.plant, r.names.plant, plant);
}

/// `defaults` with the request's settings applied, validated.
inline learn::LearnerSettings apply_settings(const LearningRequest& r,
                                             learn::LearnerSettings defaults) {
  return apply_setting_values(r.settings, r.names.settings, std::move(defaults));
}

/// The γ a run learns with: ∞ for a standard scheme; for a robust one the request's, else the
/// recipe's printed_gamma when it has one, else the rule of problem/linear_game.h (kGammaMargin
/// γ* of the plant, with the request's values, linearised at the goal, discounted with the
/// run's τ). Only for a task with a γ.
template <class Recipe>
double robust_gamma(const LearningRequest& r) {
  if (!learn::is_robust(r.scheme)) return std::numeric_limits<double>::infinity();
  if (r.gamma > 0) return r.gamma;
  if constexpr (has_printed_gamma<Recipe>) {
    return Recipe::printed_gamma(r.scheme);
  } else {
    typename Recipe::Problem task;
    apply_plant_values(r, task.plant);
    const double tau = apply_settings(r, Recipe::default_settings(r.scheme)).tau;
    try {
      return problem::robust_rule(task, tau).gamma;
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(r.names.gamma + " is required for the robust scheme " +
                                  learn::scheme_name(r.scheme) + ": the linearised game of " +
                                  Recipe::Problem::kName + " gives no γ* (" + e.what() + ")");
    }
  }
}

/// Refuses a γ whose square, the disturbance cost's weight γ², underflows to 0 (γ = 1e-320 is
/// > 0).
inline void check_gamma(double gamma, const std::string& name) {
  if (!(gamma * gamma > 0))
    throw std::invalid_argument(name + " " + io::shown_number(gamma) +
                                " is too small: the disturbance cost's weight γ² underflows to 0");
}

/// Sets the task's robustness from the request's γ (a task with a γ) and w_max (one with bounded
/// disturbances), refusing what the task or the scheme has no use for.
template <class Recipe, class Task>
void set_robustness(const LearningRequest& r, Task& task) {
  const std::string name = Task::kName, scheme = learn::scheme_name(r.scheme);
  if constexpr (Task::kHasGamma) {
    if (r.gamma > 0 && !learn::is_robust(r.scheme))
      throw std::invalid_argument(r.names.gamma + " is for the robust schemes (adc, vg-robust): " +
                                  scheme + " learns without a disturber");
    if (r.gamma > 0) check_gamma(r.gamma, r.names.gamma);
    task.set_gamma(robust_gamma<Recipe>(r));
  } else if (r.gamma > 0) {
    throw std::invalid_argument(name + " has no gamma: its disturbance costs set the robustness");
  }
  if (r.w_max.empty()) return;
  if constexpr (kHasDisturbanceBounds<Task>) {
    if (!learn::is_robust(r.scheme))
      throw std::invalid_argument(r.names.w_max + " is for the robust scheme: " + scheme +
                                  " learns without a disturber");
    if (r.w_max.size() != task.disturbance_cost.size())
      throw std::invalid_argument(r.names.w_max + ": give " +
                                  std::to_string(task.disturbance_cost.size()) + " values, not " +
                                  std::to_string(r.w_max.size()));
    for (size_t j = 0; j < r.w_max.size(); ++j) task.disturbance_cost[j].maximum = r.w_max[j];
  } else {
    throw std::invalid_argument(name + " has no " + r.names.w_max +
                                ": its disturbance is unbounded");
  }
}

/// The task of the request: the plant's values, γ and w_max applied and checked.
template <class Recipe>
typename Recipe::Problem make_task(const LearningRequest& r) {
  typename Recipe::Problem task;
  apply_plant_values(r, task.plant);
  set_robustness<Recipe>(r, task);
  task.validate();
  return task;
}

/// The networks of the request: the recipe's, with its angle grid applied to the angle axes.
template <class Recipe>
learn::NGnetArchitecture make_architecture(const LearningRequest& r) {
  return learn::with_angle_grid<typename Recipe::Problem::Plant>(Recipe::architecture(),
                                                                 r.angle_grid);
}

/// The learner settings of the request for `task`, checked with the rules of the controller
/// reader.
template <class Recipe, class Task>
learn::LearnerSettings make_settings(const LearningRequest& r, const Task& task) {
  if (r.input_gain && !learn::is_value_gradient(r.scheme))
    throw std::invalid_argument(r.names.input_gain + " is for the value-gradient schemes: " +
                                learn::scheme_name(r.scheme) + " has an actor");
  learn::LearnerSettings settings = Recipe::default_settings(r.scheme);
  settings.input_gain = r.input_gain.value_or(learn::InputGain::kLearnedModel);
  settings = apply_settings(r, settings);
  learn::check_step_counts(task, settings, r.names.settings);
  return settings;
}

}  // namespace rrl::recipes
