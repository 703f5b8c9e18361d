#pragma once
// A learner of one swing-up recipe for Python, which is also what a controller file holds
// (io::controller_from_json rebuilds it): made from the request the swing-up programs make of
// their flags (recipes/request.h builds the task, the settings and the networks, so a learner
// made here is the program's controller k = 0 of the same seed), learning trials in C++ with the
// GIL released, the step-level interface for a Python simulator, and the learned functions.

#include <atomic>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "common.h"
#include "limits.h"
#include "plant_binding.h"
#include "rrl/io/controller.h"
#include "rrl/learn/controllers.h"
#include "rrl/recipes/request.h"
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

// The dict of NAME: VALUE argument `what` (None: an empty one).
inline py::dict name_value_dict(const py::object& values, const std::string& what) {
  if (values.is_none()) return py::dict();
  if (!py::isinstance<py::dict>(values))
    throw std::invalid_argument(what + " must be a dict of NAME: VALUE");
  return values.cast<py::dict>();
}

// A dict of NAME: number as a request's plant values (recipes::ParameterValue).
inline std::vector<recipes::ParameterValue> plant_values(const py::object& values,
                                                         const std::string& what) {
  std::vector<recipes::ParameterValue> out;
  for (const auto& [key, value] : name_value_dict(values, what)) {
    const std::string name = py::str(key);
    out.push_back({name, to_number(value, name)});
  }
  return out;
}

// A dict of NAME: value as a request's learner settings (recipes::SettingValue): a bool, a
// str (a choice's name) or a number, as given.
inline std::vector<recipes::SettingValue> setting_values(const py::object& values,
                                                         const std::string& what) {
  std::vector<recipes::SettingValue> out;
  for (const auto& [key, value] : name_value_dict(values, what)) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value))
      out.push_back({name, value.cast<bool>()});
    else if (py::isinstance<py::str>(value))
      out.push_back({name, value.cast<std::string>()});
    else
      out.push_back({name, to_number(value, name)});
  }
  return out;
}

// The request of a swing-up learner with these arguments, its messages naming them.
inline recipes::LearningRequest learning_request(const std::string& scheme, const py::object& gamma,
                                                 const py::object& w_max,
                                                 const py::object& settings,
                                                 const std::string& input_gain,
                                                 const py::object& plant) {
  recipes::LearningRequest r;
  r.names = {"plant", "settings", "gamma", "w_max", "input_gain"};
  r.scheme = learn::parse_scheme(scheme);
  if (!gamma.is_none()) r.gamma = number_in(gamma, "gamma", study::limits::kPositive);
  if (!w_max.is_none()) r.w_max = numbers_in(w_max, "w_max", study::limits::kDisturbanceBound);
  if (!input_gain.empty() && input_gain != "model" && input_gain != "exact")
    throw std::invalid_argument("input_gain must be \"model\" or \"exact\"");
  if (!input_gain.empty())
    r.input_gain = learn::parse_choice<learn::InputGain>(input_gain, "input_gain");
  r.settings = setting_values(settings, "settings");
  r.plant = plant_values(plant, "plant");
  return r;
}

// The learner of `request` with `seed_arg`, as the program's controller of that seed.
template <class Recipe>
PyLearner<Recipe> make_learner(const std::vector<std::string>& schemes, const std::string& scheme,
                               const py::object& gamma, const py::object& w_max,
                               const py::object& settings, const std::string& input_gain,
                               const py::object& plant, const py::handle& seed_arg) {
  using Task = typename Recipe::Problem;
  bool known = false;
  std::string names;
  for (const std::string& s : schemes) {
    known = known || s == scheme;
    names += (names.empty() ? "" : ", ") + s;
  }
  if (!known)
    throw std::invalid_argument(std::string(Task::kName) + ": unknown scheme '" + scheme +
                                "' (known: " + names + ")");
  const recipes::LearningRequest request =
      learning_request(scheme, gamma, w_max, settings, input_gain, plant);
  const std::uint64_t seed = whole_in(seed_arg, "seed", study::limits::kSeed);
  const Task task = recipes::make_task<Recipe>(request);
  const learn::LearnerSettings learner_settings = recipes::make_settings<Recipe>(request, task);
  return {learn::make_ngnet_learner(task, recipes::make_architecture<Recipe>(request),
                                    learner_settings, seed),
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

// A copy of the learner (copy()), its memory checked first.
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
  const int trials = int_in(trials_arg, "trials", study::limits::kPositiveInt);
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
