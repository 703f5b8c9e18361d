#pragma once
// What the `evaluate` program does with a controller, for Python: one greedy trial from rest at
// theta0 on a changed plant (optionally with its trace), or N trials from the task's random
// initial states; both on a copy of the learner through rrl::learn::run_greedy_trial.

#include <limits>

#include "learner_binding.h"
#include "rrl/learn/greedy_tests.h"

namespace rrl::python {

// The copy a greedy evaluation runs on: the environment's parameters changed by `plant`, the
// trial length by `duration` (the messages of evaluate's --set and --duration).
template <class Recipe>
typename PyLearner<Recipe>::Learner evaluation_copy(const PyLearner<Recipe>& self,
                                                    const py::object& plant,
                                                    const py::object& duration) {
  using Plant = typename PyLearner<Recipe>::Plant;
  outside_trial(self, "evaluate");
  auto learner = self.learner;
  if (!plant.is_none()) {
    if (!py::isinstance<py::dict>(plant))
      throw std::invalid_argument("plant must be a dict of NAME: VALUE");
    set_parameters<Plant>(&learner.environment(), plant.cast<py::dict>());
  }
  if (!duration.is_none()) {
    const double d = to_finite(duration, "duration");
    if (!(d > 0)) throw std::invalid_argument("duration must be > 0");
    learn::check_trial_steps(d, learner.settings().dt, "duration");
    learner.task().trial_duration = d;
  }
  return learner;
}

// The trace of a greedy trial: t, the states from the start and the controls of every step.
struct GreedyTrace {
  std::vector<double> t, x, u;
};

template <class Recipe>
py::dict evaluate_trial(const PyLearner<Recipe>& self, const py::object& theta0_arg,
                        const py::object& plant, const py::object& duration, bool with_trace) {
  using Learner = typename PyLearner<Recipe>::Learner;
  Learner learner = evaluation_copy(self, plant, duration);
  const auto& task = learner.task();
  const double theta0 = theta0_arg.is_none() ? task.test_angle : to_finite(theta0_arg, "theta0");
  const auto x0 = task.start_at(theta0);
  GreedyTrace trace;
  trace.t.push_back(0.0);
  trace.x.insert(trace.x.end(), x0.data(), x0.data() + x0.size());
  typename Learner::Observer observer;
  if (with_trace)
    observer = [&](double t, const auto& x, const auto& u, const auto&) {
      trace.t.push_back(t);
      trace.x.insert(trace.x.end(), x.data(), x.data() + x.size());
      trace.u.insert(trace.u.end(), u.data(), u.data() + u.size());
    };
  learn::GreedyTrial r;
  {
    py::gil_scoped_release release;
    r = learn::run_greedy_trial(learner, x0, observer);
  }
  py::dict out;
  out["theta0"] = theta0;
  out["t_up"] = r.trial.t_up;
  out["failed"] = r.trial.failed;
  out["success"] = r.trial.t_up > task.success_time;
  out["diverged"] = r.divergence.empty() ? py::object(py::none()) : py::str(r.divergence);
  out["parameters"] = parameters_dict(learner.environment());
  if (with_trace) {
    const py::ssize_t steps = trace.t.size(), n = x0.size(), m = Learner::m;
    py::dict tr;
    tr["t"] = py::array_t<double>(steps, trace.t.data());
    tr["x"] = py::array_t<double>({steps, n}, trace.x.data());
    tr["u"] = py::array_t<double>({steps - 1, m}, trace.u.data());
    out["trace"] = tr;
  }
  return out;
}

// evaluate --tests N [--seed S] [--stop-at-success]: the success rate from random starts.
template <class Recipe>
py::dict evaluate_tests(const PyLearner<Recipe>& self, int tests, std::uint64_t seed,
                        bool stop_at_success, const py::object& plant,
                        const py::object& duration) {
  if (tests < 1) throw std::invalid_argument("tests must be >= 1");
  auto learner = evaluation_copy(self, plant, duration);
  learn::GreedyTests g;
  {
    py::gil_scoped_release release;
    g = learn::run_greedy_tests(learner, tests, seed, stop_at_success);
  }
  py::dict out;
  out["tests"] = tests;
  out["seed"] = seed;
  out["successes"] = g.successes;
  out["success_rate"] = static_cast<double>(g.successes) / tests;
  out["failures"] = g.failures;
  out["diverged"] = g.diverged;
  out["theta0"] = py::array_t<double>(g.theta0.size(), g.theta0.data());
  out["t_up"] = py::array_t<double>(g.t_up.size(), g.t_up.data());
  return out;
}

}  // namespace rrl::python
