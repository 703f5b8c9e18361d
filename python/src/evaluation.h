#pragma once
// What the `evaluate` program does with a controller, for Python: one greedy trial from rest at
// theta0 on a changed plant (optionally with its trace), or N trials from the task's random
// initial states; both on a snapshot of the learner through its const queries (rrl::learn::
// run_greedy_trial, learn/greedy_trial.h), with the limits of evaluate's flags (limits.h), the
// memory checked up front, and Ctrl-C stopping them (safety.h).

#include <limits>

#include "learner_binding.h"
#include "rrl/learn/greedy_tests.h"

namespace rrl::python {

// What a greedy evaluation runs on: a snapshot of the learner (a copy taken at the call, so
// that the learner is free for other threads while it runs without the GIL, and another
// thread's learning never waits for it), the environment with the parameters `plant` changes,
// and the trial length `duration` (the rules and messages of evaluate's --set and --duration).
template <class Recipe>
struct Evaluation {
  typename PyLearner<Recipe>::Learner learner;
  typename PyLearner<Recipe>::Plant environment;
  learn::GreedyOptions options;
  double duration = 0.0;  // the trial's length [s]
};
template <class Recipe>
Evaluation<Recipe> evaluation(const PyLearner<Recipe>& self, const char* call,
                              const py::object& plant, const py::object& duration) {
  using Plant = typename PyLearner<Recipe>::Plant;
  query(self, call);
  outside_trial(self, call);
  io::check_memory(learn::learner_memory_bytes(self.learner), std::string(call) + "()");
  Evaluation<Recipe> e{
      self.learner, self.learner.environment(), {}, self.learner.task().trial_duration};
  set_parameters<Plant>(&e.environment, name_value_dict(plant, "plant"));
  if (!duration.is_none()) {
    const double d = number_in(duration, "duration", study::limits::kPositive);
    learn::check_trial_steps(d, self.learner.settings().dt, "duration");
    e.options.duration = e.duration = d;
  }
  return e;
}

// The trace of a greedy trial: t, the states from the start and the controls of every step.
struct GreedyTrace {
  std::vector<double> t, x, u;
};

template <class Recipe>
py::dict evaluate_trial(const PyLearner<Recipe>& self, const py::object& theta0_arg,
                        const py::object& plant, const py::object& duration, bool with_trace) {
  using Learner = typename PyLearner<Recipe>::Learner;
  const Evaluation<Recipe> e = evaluation(self, "evaluate", plant, duration);
  const Learner& learner = e.learner;
  const auto& task = learner.task();
  const double theta0 = theta0_arg.is_none()
                            ? task.test_angle
                            : number_in(theta0_arg, "theta0", study::limits::kStartAngle);
  const auto x0 = task.start_at(theta0);
  GreedyTrace trace;
  if (with_trace) {  // the vectors here and the arrays they become, reserved at once
    const double steps = std::ceil(e.duration / learner.settings().dt) + 1;
    const double per_step = sizeof(double) * (1 + x0.size() + Learner::m);
    io::check_memory(learn::learner_memory_bytes(learner) + 2 * per_step * steps,
                     "evaluate(trace=True)");
    trace.t.reserve(static_cast<size_t>(steps));
    trace.x.reserve(static_cast<size_t>(steps) * x0.size());
    trace.u.reserve(static_cast<size_t>(steps) * Learner::m);
  }
  trace.t.push_back(0.0);
  trace.x.insert(trace.x.end(), x0.data(), x0.data() + x0.size());
  // Called after every step (which it does not change): Ctrl-C ends the trial there.
  SignalPoll signals;
  const typename Learner::Observer observer = [&](double t, const auto& x, const auto& u,
                                                  const auto&) {
    signals.poll();
    if (!with_trace) return;
    trace.t.push_back(t);
    trace.x.insert(trace.x.end(), x.data(), x.data() + x.size());
    trace.u.insert(trace.u.end(), u.data(), u.data() + u.size());
  };
  learn::GreedyTrial r;
  try {
    py::gil_scoped_release release;
    r = learn::run_greedy_trial(learner, e.environment, x0, observer, e.options);
  } catch (const Interrupted&) {
    signals.raise();
  }
  py::dict out;
  out["theta0"] = theta0;
  out["t_up"] = r.trial.t_up;
  out["failed"] = r.trial.failed;
  out["success"] = learn::test_succeeded(task, r.trial);
  out["diverged"] = r.divergence.empty() ? py::object(py::none()) : py::str(r.divergence);
  out["parameters"] = parameters_dict(e.environment);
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

// evaluate --tests N [--seed S]: the success rate from random starts.
template <class Recipe>
py::dict evaluate_tests(const PyLearner<Recipe>& self, const py::handle& tests_arg,
                        const py::handle& seed_arg, const py::object& plant,
                        const py::object& duration) {
  const int tests = int_in(tests_arg, "tests", study::limits::kTests);
  const std::uint64_t seed = whole_in(seed_arg, "seed", study::limits::kSeed);
  const Evaluation<Recipe> e = evaluation(self, "evaluate_tests", plant, duration);
  // theta0 and t_up of every test, here and in the arrays returned.
  io::check_memory(learn::learner_memory_bytes(e.learner) + 4.0 * sizeof(double) * tests,
                   "evaluate_tests(tests=" + std::to_string(tests) + ")");
  std::atomic<bool> stop{false};
  const learn::GreedyTests g = interruptible(stop, [&] {
    return learn::run_greedy_tests(e.learner, e.environment, tests, seed, &stop, e.options);
  });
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
