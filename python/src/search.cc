// The robustness searches (include/rrl/search/robustness.h): the largest and the smallest
// plant parameter a controller copes with from its nominal value, and the smallest gamma with which
// a scheme still learns the pendulum swing-up; both run in C++ with the GIL released.

#include <algorithm>
#include <cmath>
#include <optional>

#include "learner_binding.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/search/robustness.h"
#include "rrl/study/min_gamma.h"

namespace rrl::python {

namespace {

py::dict result_dict(const search::BoundarySearchResult& r) {
  py::list tried;
  for (const auto& [x, passed] : r.tried) tried.append(py::make_tuple(x, passed));
  py::dict d;
  d["found"] = r.found;
  d["value"] = r.found ? py::object(py::float_(r.value)) : py::object(py::none());
  d["evaluations"] = r.evaluations;
  d["tried"] = tried;
  d["interrupted"] = r.interrupted;
  return d;
}

// The budget of robustness_search's --xtol, --max-evaluations and --global-evaluations, in their
// ranges.
search::BoundarySearchOptions budget(const py::handle& xtol, const py::handle& max_evaluations,
                                     const py::handle& global_evaluations) {
  search::BoundarySearchOptions o;
  o.xtol = number_in(xtol, "xtol", study::limits::kPositive);
  o.max_evaluations = int_in(max_evaluations, "max_evaluations", study::limits::kEvaluations);
  o.global_evaluations =
      int_in(global_evaluations, "global_evaluations", study::limits::kEvaluations);
  return o;
}

py::dict nominal_dict(const search::NominalSearchResult& r) {
  py::list tried, beyond;
  for (const auto& [x, passed] : r.tried) tried.append(py::make_tuple(x, passed));
  for (const auto& [low, high] : r.passing_beyond) beyond.append(py::make_tuple(low, high));
  py::dict d;
  d["status"] = search::status_name(r.status);
  d["found"] = r.found;
  d["value"] = r.found ? py::object(py::float_(r.value)) : py::object(py::none());
  d["first_failure"] = std::isnan(r.first_failure) ? py::object(py::none())
                                                   : py::object(py::float_(r.first_failure));
  d["passing_beyond"] = beyond;
  d["nominal"] = r.nominal;
  d["bound"] = r.bound;
  d["evaluations"] = r.evaluations;
  d["tried"] = tried;
  d["interrupted"] = r.interrupted;
  return d;
}

// robustness_search max-param / min-param: from the controller's nominal value up to `bound`
// (default 10 times it) or down to it (default a tenth), checked as a value of the parameter;
// on a snapshot of the controller, without the GIL, stopped by Ctrl-C between its tests.
template <class Recipe>
py::dict param_search(const PyLearner<Recipe>& self, const std::string& param,
                      const py::object& theta0_arg, search::Direction direction,
                      const py::object& bound_arg, const py::handle& xtol,
                      const py::handle& max_evaluations, const py::handle& global_evaluations) {
  const bool max = direction == search::Direction::kLargest;
  const char* call = max ? "max_param" : "min_param";
  search::BoundarySearchOptions s = budget(xtol, max_evaluations, global_evaluations);
  const double bound = bound_arg.is_none()
                           ? std::nan("")
                           : number_in(bound_arg, max ? "upper" : "lower", study::limits::kFinite);
  const std::optional<double> theta0_given =
      theta0_arg.is_none()
          ? std::nullopt
          : std::optional(number_in(theta0_arg, "theta0", study::limits::kStartAngle));
  query(self, call);
  outside_trial(self, call);
  // A snapshot of the controller (the learner is free for other threads meanwhile); its probes
  // are its const queries on a changed plant (learn/greedy_trial.h), no further copy.
  io::check_memory(learn::learner_memory_bytes(self.learner), std::string(call) + "()");
  const auto controller = self.learner;
  search::set_range_from_nominal(controller.environment(), param, direction, bound,
                                 max ? "upper" : "lower", &s);
  const double theta0 = theta0_given ? *theta0_given : controller.task().test_angle;
  std::atomic<bool> stop{false};
  s.stop = &stop;
  const search::NominalSearchResult r = interruptible(
      stop, [&] { return search::parameter_search(controller, param, theta0, direction, s); });
  py::dict out = nominal_dict(r);
  out["param"] = param;
  out["direction"] = max ? "max" : "min";
  out["lower"] = s.lower;
  out["upper"] = s.upper;
  out["theta0"] = theta0;
  return out;
}

template <class Recipe>
void def_param_searches(py::module_& m) {
  m.def(
      "max_param",
      [](const PyLearner<Recipe>& c, const std::string& param, const py::object& theta0,
         const py::object& upper, const py::object& xtol, const py::object& max_evaluations,
         const py::object& global_evaluations) {
        return param_search(c, param, theta0, search::Direction::kLargest, upper, xtol,
                            max_evaluations, global_evaluations);
      },
      py::arg("controller"), py::arg("param"), py::arg("theta0") = py::none(), py::kw_only(),
      py::arg("upper") = py::none(), py::arg("xtol") = 0.01, py::arg("max_evaluations") = 60,
      py::arg("global_evaluations") = 20,
      "robustness_search max-param: the largest value of plant parameter `param` up to which "
      "the controller swings up from theta0 without a gap, searched from its nominal value up "
      "to `upper` (default 10 times it). The nominal value is tested first: status "
      "'fails_at_nominal' (value None) when it fails there; passing points beyond the first "
      "failure are in 'passing_beyond', not the answer.");
  m.def(
      "min_param",
      [](const PyLearner<Recipe>& c, const std::string& param, const py::object& theta0,
         const py::object& lower, const py::object& xtol, const py::object& max_evaluations,
         const py::object& global_evaluations) {
        return param_search(c, param, theta0, search::Direction::kSmallest, lower, xtol,
                            max_evaluations, global_evaluations);
      },
      py::arg("controller"), py::arg("param"), py::arg("theta0") = py::none(), py::kw_only(),
      py::arg("lower") = py::none(), py::arg("xtol") = 0.01, py::arg("max_evaluations") = 60,
      py::arg("global_evaluations") = 20,
      "robustness_search min-param: the smallest value of plant parameter `param` down to "
      "which the controller swings up from theta0 without a gap, from its nominal value down "
      "to `lower` (default a tenth of it); otherwise as max_param.");
}

using PendulumRecipe = recipes::PendulumSwingUpRecipe;

// robustness_search min-gamma: its flags' rules, its checks before the work (the acquisition
// test with the learners' memory for the threads: study/min_gamma.h), without the GIL,
// stopped by Ctrl-C between learning trials.
py::dict min_gamma(const std::string& scheme, const py::object& trials,
                   const py::object& controllers, const py::object& required,
                   const py::object& seed, const py::object& threads, const py::object& gamma_lo,
                   const py::object& gamma_hi, const std::string& method, const py::object& xtol,
                   const py::object& max_evaluations, const py::object& global_evaluations,
                   const py::object& settings, const py::object& plant) {
  if (scheme != "adc" && scheme != "vg-robust")
    throw std::invalid_argument("min_gamma: scheme must be adc or vg-robust, not '" + scheme + "'");
  if (method != "nlopt" && method != "sweep")
    throw std::invalid_argument("method must be \"nlopt\" or \"sweep\"");
  study::MinGammaRequest o;
  o.scheme = scheme;
  o.method = method;
  o.learn.trials = int_in(trials, "trials", study::limits::kPositiveInt);
  o.learn.controllers = int_in(controllers, "controllers", study::limits::kControllers);
  o.required = int_in(required, "required", study::limits::kPositiveInt);
  o.learn.seed = whole_in(seed, "seed", study::limits::kSeed);
  o.learn.threads = int_in(threads, "threads", study::limits::kThreads);
  o.gamma_lo = number_in(gamma_lo, "gamma_lo", study::limits::kPositive);
  o.gamma_hi = number_in(gamma_hi, "gamma_hi", study::limits::kPositive);
  o.boundary.xtol = number_in(xtol, "xtol", study::limits::kPositive);
  o.boundary.max_evaluations =
      int_in(max_evaluations, "max_evaluations", study::limits::kEvaluations);
  o.boundary.global_evaluations =
      int_in(global_evaluations, "global_evaluations", study::limits::kEvaluations);
  if (o.required > o.learn.controllers)
    throw std::invalid_argument("required must be between 1 and controllers");
  if (method == "nlopt" && !(o.gamma_hi > o.gamma_lo))
    throw std::invalid_argument("need gamma_lo < gamma_hi");
  study::check_seed_range(o.learn.seed, o.learn.controllers);
  o.setting = setting_values(settings, "settings");
  problem::PendulumSwingUp task;
  o.set = plant_values(plant, "plant");
  recipes::apply_plant_values(o.set, "plant", task.plant);
  search::AcquisitionTest a = study::acquisition_test<PendulumRecipe>(o, task);
  std::atomic<bool> stop{false};
  a.stop = &stop;
  int runs = 0;
  const search::BoundarySearchResult r = interruptible(stop, [&] {
    return method == "sweep" ? search::min_gamma_sweep(task, a, 1.0, 0.05, o.gamma_lo, &runs)
                             : search::min_gamma(task, a, o.gamma_lo, o.gamma_hi, o.boundary.xtol,
                                                 o.boundary.global_evaluations,
                                                 o.boundary.max_evaluations, &runs);
  });
  if (r.interrupted) throw Interrupted();  // only a stop interrupts; interruptible raised first
  py::dict out = result_dict(r);
  out["learner_runs"] = runs;
  out["method"] = method;
  return out;
}

}  // namespace

void bind_search(py::module_& m) {
  def_param_searches<PendulumRecipe>(m);
  def_param_searches<recipes::CartPoleSwingUpRecipe>(m);
  m.def("min_gamma", &min_gamma, py::arg("scheme") = "vg-robust", py::kw_only(),
        py::arg("trials") = 1000, py::arg("controllers") = 10, py::arg("required") = 8,
        py::arg("seed") = 1, py::arg("threads") = 0, py::arg("gamma_lo") = 0.05,
        py::arg("gamma_hi") = 1.0, py::arg("method") = "nlopt", py::arg("xtol") = 0.01,
        py::arg("max_evaluations") = 60, py::arg("global_evaluations") = 20,
        py::arg("settings") = py::none(), py::arg("plant") = py::none(),
        "robustness_search min-gamma: the smallest gamma in [gamma_lo, gamma_hi] with which "
        "`required` of `controllers` learners (seeds seed, seed + 1, ...) of the pendulum "
        "swing-up swing up from 5 pi/6 after `trials` trials (method nlopt, or sweep: 1.0, "
        "0.95, ... down to gamma_lo). threads = 0: all cores.");
}

}  // namespace rrl::python
