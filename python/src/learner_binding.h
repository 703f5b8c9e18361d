#pragma once
// A learner of one swing-up recipe for Python, which is also what a controller file holds
// (io::controller_from_json rebuilds it): made from the options the swing-up programs take
// (rrl/cli/swing_up_options.h builds the task and the settings, so a learner made here is
// the program's controller k = 0 of the same seed), learning trials in C++ with the GIL
// released, the step-level interface for a Python simulator, and the learned functions.

#include <atomic>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "common.h"
#include "limits.h"
#include "plant_binding.h"
#include "rrl/cli/swing_up_options.h"
#include "rrl/io/controller.h"
#include "rrl/learn/controllers.h"
#include "safety.h"

namespace rrl::python {

template <class Recipe>
struct PyLearner {
  using Task = typename Recipe::Problem;
  using Plant = typename Task::Plant;
  using Learner = learn::NGnetLearner<Task>;
  Learner learner;
  std::uint64_t seed = 0;
  bool in_trial = false;           // begin_trial called, end_trial not yet
  bool acted = false;              // act() called, observe() not yet
  CallGuard guard;                 // refuses calls while learn() runs (safety.h)
  static inline std::string kind;  // the Python class: "PendulumLearner", "CartPoleLearner"
};

// Every call on a learner asks its guard first: a query reads it (and may run from learn()'s
// progress callback), a mutation changes it.
template <class Recipe>
void query(const PyLearner<Recipe>& self, const char* call) {
  self.guard.check(PyLearner<Recipe>::kind, call, false);
}
template <class Recipe>
void mutation(const PyLearner<Recipe>& self, const char* call) {
  self.guard.check(PyLearner<Recipe>::kind, call, true);
}

// "name=value" as the programs' --set and --setting read it: numbers with 17 digits (exact),
// true/false, or a word.
inline std::string assignment_text(const std::string& name, const py::handle& value, bool words) {
  if (py::isinstance<py::bool_>(value) && words)
    return name + "=" + (value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::str>(value) && words) return name + "=" + value.cast<std::string>();
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", to_number(value, name));
  return name + "=" + text;
}

inline std::vector<std::string> assignments(const py::object& values, bool words,
                                            const std::string& what) {
  std::vector<std::string> out;
  if (values.is_none()) return out;
  if (!py::isinstance<py::dict>(values))
    throw std::invalid_argument(what + " must be a dict of NAME: VALUE");
  for (const auto& [key, value] : values.cast<py::dict>())
    out.push_back(assignment_text(py::str(key), value, words));
  return out;
}

// The options of `pendulum_swingup` / `cartpole_swingup` with these values.
inline cli::SwingUpOptions swing_up_options(const std::string& scheme, const py::object& gamma,
                                            const py::object& w_max, const py::object& settings,
                                            const std::string& input_gain,
                                            const py::object& plant) {
  cli::SwingUpOptions o;
  o.scheme = scheme;
  if (!gamma.is_none()) o.gamma = flag_number(gamma, "gamma", "swing_up", "--gamma");
  if (!w_max.is_none()) o.w_max = flag_numbers(w_max, "w_max", "swing_up", "--w-max");
  if (!input_gain.empty() && input_gain != "model" && input_gain != "exact")
    throw std::invalid_argument("input_gain must be \"model\" or \"exact\"");
  o.input_gain = input_gain;
  o.setting = assignments(settings, true, "settings");
  o.set = assignments(plant, false, "plant");
  return o;
}

template <class Recipe>
PyLearner<Recipe> make_learner(const std::vector<std::string>& schemes,
                               const cli::SwingUpOptions& o, const py::handle& seed_arg) {
  using Task = typename Recipe::Problem;
  bool known = false;
  std::string names;
  for (const std::string& s : schemes) {
    known = known || s == o.scheme;
    names += (names.empty() ? "" : ", ") + s;
  }
  if (!known)
    throw std::invalid_argument(std::string(Task::kName) + ": unknown scheme '" + o.scheme +
                                "' (known: " + names + ")");
  const std::uint64_t seed = flag_whole(seed_arg, "seed", "swing_up", "--seed");
  const learn::Scheme scheme = learn::parse_scheme(o.scheme);
  const Task task = cli::swing_up_task<Recipe>(o, scheme);
  const learn::LearnerSettings settings = cli::swing_up_settings<Recipe>(o, scheme, task);
  return {learn::make_ngnet_learner(task, Recipe::architecture(), settings, seed),
          seed,
          false,
          false,
          {}};
}

template <class Recipe>
PyLearner<Recipe> load_learner(const nlohmann::json& file, const std::string& path) {
  auto learner = io::controller_from_json<typename Recipe::Problem>(file, path);
  return {std::move(learner), file["seed"].get<std::uint64_t>(), false, false, {}};
}

template <class Recipe>
void outside_trial(const PyLearner<Recipe>& self, const char* what) {
  if (self.in_trial)
    throw std::runtime_error(std::string(what) + ": a trial is under way (call end_trial first)");
}

// The controller file's text, its memory checked first: a JSON document that cannot be built
// must not be started (freeing a half-built one needs memory too).
template <class Recipe>
std::string controller_text(const PyLearner<Recipe>& self, const char* call) {
  query(self, call);
  io::check_memory(serialised_memory_bytes(learn::learner_memory_bytes(self.learner)),
                   std::string(call) + "()");
  return io::controller_to_json(self.learner, self.seed).dump() + "\n";
}

// A copy of the learner (copy(), and the start of every evaluation), its memory checked first.
template <class Recipe>
PyLearner<Recipe> learner_copy(const PyLearner<Recipe>& self, const char* call) {
  query(self, call);
  io::check_memory(learn::learner_memory_bytes(self.learner), std::string(call) + "()");
  return self;
}

// The learning trials of the program's learn_controllers for this learner, in C++ with the GIL
// released and the learner's guard held; progress(trial, t_up) after each one; Ctrl-C stops
// after the trial under way (KeyboardInterrupt: the learner keeps the trials done).
template <class Recipe>
py::dict learn_trials(PyLearner<Recipe>& self, const py::handle& trials_arg,
                      const py::object& progress) {
  mutation(self, "learn");
  outside_trial(self, "learn");
  const int trials = flag_int(trials_arg, "trials", "swing_up", "--trials");
  io::check_memory(learning_memory_bytes(learn::learner_memory_bytes(self.learner), trials),
                   "learn(trials=" + std::to_string(trials) + ")");
  CallGuard::Hold hold(self.guard, PyLearner<Recipe>::kind, "learn");
  learn::LearnedController<typename Recipe::Problem> record;
  record.t_up.reserve(trials);
  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> error;
  {
    py::gil_scoped_release release;
    learn::learn_trials(
        self.learner, trials, &record,
        [&](int t) {
          py::gil_scoped_acquire acquire;
          try {
            if (!progress.is_none()) progress(t, record.t_up.back());
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          } catch (py::error_already_set& e) {
            error.emplace(std::move(e));
            stop = true;
          }
        },
        &stop);
  }
  if (error) throw std::move(*error);
  py::dict out;
  out["t_up"] = py::array_t<double>(record.t_up.size(), record.t_up.data());
  std::vector<bool> failed = record.failed;
  out["failed"] = py::array(py::cast(failed)).attr("astype")("bool");
  out["complete"] = record.complete;
  out["divergence"] =
      record.divergence.empty() ? py::object(py::none()) : py::str(record.divergence);
  return out;
}

inline py::dict trial_dict(const learn::TrialResult& r) {
  py::dict d;
  d["t_up"] = r.t_up;
  d["duration"] = r.duration;
  d["failed"] = r.failed;
  d["mean_abs_td"] = r.mean_abs_td;
  return d;
}

}  // namespace rrl::python
