// The robustness searches (include/rrl/search/robustness.h): the largest and the smallest
// plant parameter a controller copes with from its nominal value, and the smallest gamma with which a scheme still learns the
// pendulum swing-up; both run in C++ with the GIL released.

#include <algorithm>
#include <cmath>

#include "learner_binding.h"
#include "rrl/cli/assignments.h"
#include "rrl/cli/learn_flags.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/search/robustness.h"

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

search::BoundarySearchOptions budget(double xtol, int max_evaluations, int global_evaluations) {
  search::BoundarySearchOptions o;
  o.xtol = xtol;
  o.max_evaluations = max_evaluations;
  o.global_evaluations = global_evaluations;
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
// (default 10 times it) or down to it (default a tenth), checked as a value of the parameter.
template <class Recipe>
py::dict param_search(const PyLearner<Recipe>& self, const std::string& param,
                      const py::object& theta0_arg, search::Direction direction,
                      const py::object& bound_arg, double xtol, int max_evaluations,
                      int global_evaluations) {
  const bool max = direction == search::Direction::kLargest;
  outside_trial(self, max ? "max_param" : "min_param");
  auto controller = self.learner;
  const double bound = bound_arg.is_none() ? std::nan("")
                                            : to_finite(bound_arg, max ? "upper" : "lower");
  search::BoundarySearchOptions s = budget(xtol, max_evaluations, global_evaluations);
  search::set_range_from_nominal(controller.environment(), param, direction, bound,
                                 max ? "upper" : "lower", &s);
  const double theta0 =
      theta0_arg.is_none() ? controller.task().test_angle : to_finite(theta0_arg, "theta0");
  search::NominalSearchResult r;
  {
    py::gil_scoped_release release;
    r = search::parameter_search(controller, param, theta0, direction, s);
  }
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
         const py::object& upper, double xtol, int max_evaluations, int global_evaluations) {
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
         const py::object& lower, double xtol, int max_evaluations, int global_evaluations) {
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

search::AcquisitionTest acquisition(const std::string& scheme, const py::object& settings,
                                    const problem::PendulumSwingUp& task, int threads) {
  if (scheme != "adc" && scheme != "vg-robust")
    throw std::invalid_argument("min_gamma: scheme must be adc or vg-robust, not '" + scheme +
                                "'");
  search::AcquisitionTest a;
  a.scheme = learn::parse_scheme(scheme);
  a.architecture = PendulumRecipe::architecture();
  a.settings = cli::apply_settings(PendulumRecipe::default_settings(a.scheme),
                                   assignments(settings, true, "settings"));
  learn::check_step_counts(task, a.settings, "--setting");
  a.threads = cli::thread_count(threads);
  a.theta0 = task.test_angle;
  return a;
}

py::dict min_gamma(const std::string& scheme, int trials, int controllers, int required,
                   std::uint64_t seed, int threads, double gamma_lo, double gamma_hi,
                   const std::string& method, double xtol, int max_evaluations,
                   int global_evaluations, const py::object& settings, const py::object& plant) {
  if (trials < 1 || controllers < 1) throw std::invalid_argument("trials and controllers must be >= 1");
  if (required < 1 || required > controllers)
    throw std::invalid_argument("required must be between 1 and controllers");
  if (!(gamma_lo > 0 && gamma_hi > gamma_lo && std::isfinite(gamma_hi)))
    throw std::invalid_argument("need 0 < gamma_lo < gamma_hi < inf");
  if (method != "nlopt" && method != "sweep")
    throw std::invalid_argument("method must be \"nlopt\" or \"sweep\"");
  problem::PendulumSwingUp task;
  cli::apply_sets(task.plant, assignments(plant, false, "plant"));
  search::AcquisitionTest a = acquisition(scheme, settings, task, threads);
  a.trials = trials;
  a.controllers = controllers;
  a.required = required;
  a.seed = seed;
  int runs = 0;
  search::BoundarySearchResult r;
  {
    py::gil_scoped_release release;
    r = method == "sweep" ? search::min_gamma_sweep(task, a, 1.0, 0.05, gamma_lo, &runs)
                          : search::min_gamma(task, a, gamma_lo, gamma_hi, xtol,
                                              global_evaluations, max_evaluations, &runs);
  }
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
