#pragma once
/// \file
/// Controller files: everything needed to run a learned controller again (task and plant with
/// their parameters, costs, scheme and settings, every network's grid and weights), as JSON
/// (docs/FORMATS.md#controller-files, schemas/controller.schema.json).
/// The reader checks every field and rejects a file for another task, or a truncated or corrupt
/// one, with a one-line std::invalid_argument.
///
/// Version 1 has an optional "provenance" (io/provenance.h): what made the file, which the
/// reader ignores, so files written before it existed load as before and readers that predate
/// it load the new files. A change that a reader must understand gets version 2.

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "rrl/io/files.h"
#include "rrl/io/json.h"
#include "rrl/io/settings.h"
#include "rrl/learn/ngnet_learner.h"

namespace rrl::io {

inline constexpr const char* kControllerFormat = "rrl-controller";
inline constexpr int kControllerVersion = 1;
/// The controller file of `learner`, learned from `seed`; with `provenance` (io::provenance of
/// the command line) unless it is null.
template <class Task>
json controller_to_json(const learn::NGnetLearner<Task>& learner, std::uint64_t seed,
                        const json& provenance = nullptr) {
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
  if (!provenance.is_null()) j["provenance"] = provenance;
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

/// Finds the first key that occurs twice in one object (a JSON parser would keep the last).
class DuplicateKeyCheck : public nlohmann::json_sax<json> {
 public:
  std::string duplicate;  ///< empty if none
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    keys_.emplace_back();
    return true;
  }
  bool key(string_t& k) override {
    if (keys_.back().insert(k).second) return true;
    duplicate = k;
    return false;
  }
  bool end_object() override {
    keys_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;  // json::parse then says what is wrong
  }

 private:
  std::vector<std::set<std::string>> keys_;
};

/// Parses a controller file's text (throws std::invalid_argument naming `where` on any error,
/// a key given twice in one object included).
inline json parse_controller_text(const std::string& text, const std::string& where) {
  DuplicateKeyCheck check;
  json::sax_parse(text, &check);
  if (!check.duplicate.empty()) bad(where, "duplicate key \"" + check.duplicate + "\"");
  try {
    return json::parse(text);
  } catch (const json::parse_error&) {
    bad(where, "not valid JSON (truncated or corrupt file?)");
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    std::string what = e.what();
    const auto id_end = what.find("] ");  // "[json.exception.out_of_range.406] number ..."
    if (id_end != std::string::npos) what = what.substr(id_end + 2);
    bad(where, "unreadable JSON: " + what);
  }
}

/// Rebuilds the learner of a controller file for task type Task.
template <class Task>
learn::NGnetLearner<Task> controller_from_json(const json& j, const std::string& where) {
  using Plant = typename Task::Plant;
  const std::string task_name = controller_task(j, where);
  if (task_name != Task::kName)
    bad(where, "controller is for task " + task_name + ", not " + Task::kName);
  if (const std::string plant = string(j, "plant", where); plant != Plant::kName)
    bad(where,
        "controller is for plant " + plant + ", not " + Plant::kName + " of task " + Task::kName);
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
  const learn::LearnerSettings settings =
      settings_from_json(member(j, "settings", where), where + ".settings");
  // A seed is an unsigned 64-bit integer: -1 must not wrap to 2^64 - 1 (the parser keeps
  // non-negative integers unsigned, negative ones signed, too large ones as doubles).
  const json& seed_json = member(j, "seed", where);
  if (!seed_json.is_number_unsigned()) bad(where, "\"seed\" must be an integer >= 0");
  auto optional_net = [&](const char* key) -> std::optional<approx::NGnet> {
    const json& v = member(j, key, where);
    if (v.is_null()) return std::nullopt;
    return ngnet_from_json(v, where + "." + key);
  };
  approx::NGnet critic = ngnet_from_json(member(j, "critic", where), where + ".critic");
  auto actor = optional_net("actor");
  auto disturber = optional_net("disturber");
  auto model = optional_net("model");
  // Learner's constructor checks the shapes against the plant and the scheme.
  try {
    return learn::NGnetLearner<Task>(task, settings, std::move(critic), std::move(actor),
                                     std::move(disturber), std::move(model),
                                     seed_json.get<std::uint64_t>());
  } catch (const std::invalid_argument& e) {
    bad(where, e.what());
  }
}

template <class Task>
learn::NGnetLearner<Task> load_controller(const std::string& path) {
  return controller_from_json<Task>(parse_controller_text(read_file(path), path), path);
}

}  // namespace rrl::io
