#pragma once
/// \file
/// Learning K controllers as work units (run/batch.h): unit "seed-S" learns the controller of
/// seed S, over the threads and processes of the study, kept in the run folder's journal as it
/// finishes (docs/CLUSTER.md). A unit's text holds what the learning left: the learning curve,
/// the failures, the divergence message and the controller file (without provenance, which the
/// root adds when it writes the file), so the root rebuilds every controller from it exactly.

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rrl/io/controller.h"
#include "rrl/io/text.h"
#include "rrl/learn/controllers.h"
#include "rrl/run/batch.h"

namespace rrl::study {

/// The unit identity of the controller learned from `seed`.
inline std::string controller_unit(std::uint64_t seed) {
  return run::unit_id({"seed", std::to_string(seed)});
}

/// A finished (complete or diverged) learned controller as a unit's text.
template <class Task>
std::string learned_to_text(const learn::LearnedController<Task>& c) {
  nlohmann::json j = {{"seed", c.seed},
                      {"t_up", c.t_up},
                      {"failed", c.failed},
                      {"complete", c.complete},
                      {"divergence", c.divergence},
                      {"controller", nullptr}};
  if (c.complete) j["controller"] = io::controller_to_json(*c.learner, c.seed);
  return j.dump() + "\n";
}

/// The learned controller of a unit's text (`where` names it in errors: a journal file).
template <class Task>
learn::LearnedController<Task> learned_from_text(const std::string& text,
                                                 const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(where + ": not JSON");
  }
  learn::LearnedController<Task> c;
  try {
    c.seed = j.at("seed").get<std::uint64_t>();
    c.t_up = j.at("t_up").get<std::vector<double>>();
    c.failed = j.at("failed").get<std::vector<bool>>();
    c.complete = j.at("complete").get<bool>();
    c.divergence = j.at("divergence").get<std::string>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(where +
                                ": not a learned controller (seed, t_up, failed, complete and "
                                "divergence of the right types)");
  }
  if (c.complete) c.learner.emplace(io::controller_from_json<Task>(j.at("controller"), where));
  return c;
}

/// Checks a learned controller's unit `id` (result `text`) before a resumed run adopts it: the
/// identity is "seed-S" with S among the run's seeds, the unit says seed S, the learning curve
/// has a t_up in [0, trial_duration] and a failure flag for each trial (all `trials`, or fewer
/// when learning diverged, with its message), and the controller was learned with `settings`
/// (its loader checks the rest). std::invalid_argument saying what does not hold.
template <class Task>
void check_learned_unit(const std::string& id, const std::string& text, const Task& task,
                        const nlohmann::json& settings, std::uint64_t first_seed, int controllers,
                        int trials) {
  const learn::LearnedController<Task> c = learned_from_text<Task>(text, "unit " + id);
  auto bad = [&](const std::string& why) { throw std::invalid_argument(why); };
  if (c.seed < first_seed || c.seed - first_seed >= static_cast<std::uint64_t>(controllers) ||
      controller_unit(c.seed) != id)
    bad("unit " + id + " holds the controller of seed " + std::to_string(c.seed) +
        ", not one of this run's seeds at its place");
  const size_t n = c.t_up.size();
  if (c.failed.size() != n)
    bad("its learning curve has " + std::to_string(n) + " t_up and " +
        std::to_string(c.failed.size()) + " failure flags");
  if (c.complete ? n != static_cast<size_t>(trials)
                 : (c.divergence.empty() || n >= static_cast<size_t>(trials)))
    bad("its learning curve has " + std::to_string(n) + " trials, this run learns " +
        std::to_string(trials) +
        (c.complete || !c.divergence.empty() ? "" : " (and it did not end)"));
  for (double t : c.t_up)
    if (!(t >= 0 && t <= task.trial_duration))
      bad("its learning curve has t_up " + io::shown_number(t) + ", outside [0, " +
          io::shown_number(task.trial_duration) + "] s");
  if (c.complete && io::to_json(c.learner->settings()) != settings)
    bad("its controller was learned with other settings than this run's");
}

/// The units that learn o.controllers controllers (seeds o.seed, o.seed + 1, ...), o.on_trial(k,
/// t) after each trial learned here; a unit a stop cut short leaves nothing.
template <class Task>
run::Batch controller_batch(const Task& task, const learn::NGnetArchitecture& architecture,
                            const learn::LearnerSettings& settings, const learn::LearnOptions& o) {
  run::Batch batch;
  for (int k = 0; k < o.controllers; ++k)
    batch.ids.push_back(controller_unit(o.seed + static_cast<std::uint64_t>(k)));
  batch.compute = [task, architecture, settings, o](int k,
                                                    const std::atomic<bool>&) -> run::Result {
    const auto c = learn::learn_controller(
        task, architecture, settings, o.seed + static_cast<std::uint64_t>(k), o.trials,
        [&](int t) {
          if (o.on_trial) o.on_trial(k, t);
        },
        o.stop);
    if (!c.complete && c.divergence.empty()) return std::nullopt;  // stopped
    return learned_to_text(c);
  };
  return batch;
}

/// The controllers of controller_batch's results on the root, by index (those not finished
/// here, by a stop or in another shard, incomplete and without a learner); each result read is
/// emptied (the controller holds it now; the result still says it finished).
template <class Task>
std::vector<learn::LearnedController<Task>> learned_controllers(run::BatchResult& r,
                                                                const learn::LearnOptions& o) {
  std::vector<learn::LearnedController<Task>> out(o.controllers);
  for (int k = 0; k < o.controllers; ++k) {
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(k);
    if (auto& text = r.results[k]) {
      out[k] = learned_from_text<Task>(*text, "unit " + controller_unit(seed));
      text = "";
    } else {
      out[k].seed = seed;
    }
  }
  return out;
}

}  // namespace rrl::study
