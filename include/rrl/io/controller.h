#pragma once
/// \file
/// Controller files: everything needed to run a learned controller again (task and plant with
/// their parameters, costs, scheme and settings, every network's grid and weights), as JSON.
/// The reader checks every field and rejects a file for another task, or a truncated or corrupt
/// one, with a one-line std::invalid_argument.

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "rrl/io/files.h"
#include "rrl/io/json.h"
#include "rrl/learn/swing_up.h"

namespace rrl::io {

inline constexpr const char* kControllerFormat = "rrl-controller";
inline constexpr int kControllerVersion = 1;
/// The most steps a trial of a loaded controller may take (the learner counts them in an int):
/// 10 million, 2e5 s at the paper's dt = 0.02 s.
inline constexpr long kMaxTrialSteps = 10'000'000;

/// The longest eligibility trace a controller file may ask for, in steps: κ ≤ 1e6 dt (the
/// paper's is κ = 0.1 s = 5 steps). The trace decays by λ = 1 - dt/κ per step (trace.h): for
/// κ/dt beyond ~1e15 λ rounds to 1, and well before that its fold interval overflows an int.
inline constexpr long kMaxKappaSteps = 1'000'000;

/// Throws std::invalid_argument("<where>: ...") unless a trial of `duration` seconds takes at
/// most kMaxTrialSteps steps of `dt`.
inline void check_trial_steps(double duration, double dt, const std::string& where) {
  if (duration / dt <= static_cast<double>(kMaxTrialSteps)) return;
  char text[160];
  std::snprintf(text, sizeof text, "a trial of %g s takes more than %ld steps of dt = %g s",
                duration, kMaxTrialSteps, dt);
  bad(where, text);
}

/// The checks of loaded settings beyond LearnerSettings::validate(): the step counts of the
/// task's trials and the length of the eligibility trace (both counted in int by the learner).
template <class Task>
void check_step_counts(const Task& task, const LearnerSettings& s, const std::string& where) {
  check_trial_steps(std::max(task.trial_duration, task.terminal_duration), s.dt, where + ".dt");
  if (s.kappa <= static_cast<double>(kMaxKappaSteps) * s.dt) return;
  char text[160];
  std::snprintf(text, sizeof text, "\"kappa\" = %g s is more than %ld steps of dt = %g s", s.kappa,
                kMaxKappaSteps, s.dt);
  bad(where, text);
}

template <class Task>
json controller_to_json(const NGnetLearner<Task>& learner, std::uint64_t seed) {
  const Task& task = learner.task();
  json j;
  j["format"] = kControllerFormat;
  j["version"] = kControllerVersion;
  j["task"] = Task::kName;
  j["plant"] = Task::Plant::kName;
  j["parameters"] = parameters_to_json(task.plant);
  json cc = json::array(), dc = json::array();
  for (const auto& c : task.control_cost) cc.push_back(to_json(c));
  for (const auto& c : task.disturbance_cost) dc.push_back(to_json(c));
  j["control_cost"] = cc;
  j["disturbance_cost"] = dc;
  j["settings"] = to_json(learner.settings());
  j["seed"] = seed;
  j["critic"] = to_json(learner.critic());
  j["actor"] = learner.actor() ? to_json(*learner.actor()) : json(nullptr);
  j["disturber"] = learner.disturber() ? to_json(*learner.disturber()) : json(nullptr);
  j["model"] = learner.model() ? to_json(*learner.model()) : json(nullptr);
  return j;
}

/// The task name a controller file is for (checks the format first).
inline std::string controller_task(const json& j, const std::string& where) {
  if (!j.is_object()) bad(where, "not a controller file (expected a JSON object)");
  if (!j.contains("format") || !j["format"].is_string() || j["format"] != kControllerFormat)
    bad(where, "not a controller file (no \"format\": \"rrl-controller\")");
  if (integer(j, "version", where) != kControllerVersion)
    bad(where, "unsupported controller version");
  return string(j, "task", where);
}

/// Parses a controller file's text (throws std::invalid_argument naming `where` on any error).
inline json parse_controller_text(const std::string& text, const std::string& where) {
  try {
    return json::parse(text);
  } catch (const json::parse_error&) {
    bad(where, "not valid JSON (truncated or corrupt file?)");
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    bad(where, std::string("unreadable JSON: ") + e.what());
  }
}

/// Rebuilds the learner of a controller file for task type Task.
template <class Task>
NGnetLearner<Task> controller_from_json(const json& j, const std::string& where) {
  using Plant = typename Task::Plant;
  const std::string task_name = controller_task(j, where);
  if (task_name != Task::kName)
    bad(where, "controller is for task " + task_name + ", not " + Task::kName);
  if (const std::string plant = string(j, "plant", where); plant != Plant::kName)
    bad(where, "controller is for plant " + plant + ", not " + Plant::kName + " of task " +
                   Task::kName);
  Task task;
  parameters_from_json(member(j, "parameters", where), &task.plant, where + ".parameters");
  const json& cc = member(j, "control_cost", where);
  const json& dc = member(j, "disturbance_cost", where);
  if (!cc.is_array() || cc.size() != task.control_cost.size()) bad(where, "bad \"control_cost\"");
  if (!dc.is_array() || dc.size() != task.disturbance_cost.size())
    bad(where, "bad \"disturbance_cost\"");
  for (size_t i = 0; i < cc.size(); ++i)
    from_json_checked(cc[i], &task.control_cost[i], where + ".control_cost");
  for (size_t i = 0; i < dc.size(); ++i)
    from_json_checked(dc[i], &task.disturbance_cost[i], where + ".disturbance_cost");
  const LearnerSettings settings =
      settings_from_json(member(j, "settings", where), where + ".settings");
  check_step_counts(task, settings, where + ".settings");
  // A seed is an unsigned 64-bit integer: -1 must not wrap to 2^64 - 1 (the parser keeps
  // non-negative integers unsigned, negative ones signed, too large ones as doubles).
  const json& seed_json = member(j, "seed", where);
  if (!seed_json.is_number_unsigned()) bad(where, "\"seed\" must be an integer >= 0");
  auto optional_net = [&](const char* key) -> std::optional<NGnet> {
    const json& v = member(j, key, where);
    if (v.is_null()) return std::nullopt;
    return ngnet_from_json(v, where + "." + key);
  };
  NGnet critic = ngnet_from_json(member(j, "critic", where), where + ".critic");
  auto actor = optional_net("actor");
  auto disturber = optional_net("disturber");
  auto model = optional_net("model");
  // Learner's constructor checks the shapes against the plant and the scheme.
  try {
    return NGnetLearner<Task>(task, settings, std::move(critic), std::move(actor),
                              std::move(disturber), std::move(model),
                              seed_json.get<std::uint64_t>());
  } catch (const std::invalid_argument& e) {
    bad(where, e.what());
  }
}

template <class Task>
NGnetLearner<Task> load_controller(const std::string& path) {
  return controller_from_json<Task>(parse_controller_text(read_file(path), path), path);
}

}  // namespace rrl::io
