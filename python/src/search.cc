// The robustness searches (include/rrl/search/robustness.h): the largest plant parameter a
// controller copes with, and the smallest gamma with which a scheme still learns the
// pendulum swing-up; both run in C++ with the GIL released.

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

// robustness_search max-param: [lower, upper] defaults to [nominal, 10 nominal], both checked
// as values of the parameter.
template <class Recipe>
py::dict max_param(const PyLearner<Recipe>& self, const std::string& param,
                   const py::object& theta0_arg, const py::object& lower,
                   const py::object& upper, double xtol, int max_evaluations,
                   int global_evaluations) {
  outside_trial(self, "max_param");
  auto controller = self.learner;
  const double nominal = plant::get_parameter(controller.environment(), param);
  search::BoundarySearchOptions s = budget(xtol, max_evaluations, global_evaluations);
  s.lower = lower.is_none() ? nominal : to_finite(lower, "lower");
  s.upper = upper.is_none() ? 10 * nominal : to_finite(upper, "upper");
  if (!(s.upper > s.lower)) throw std::invalid_argument("upper must be > lower");
  plant::set_parameter(controller.environment(), param, s.lower);
  plant::set_parameter(controller.environment(), param, s.upper);
  plant::set_parameter(controller.environment(), param, nominal);
  const double theta0 =
      theta0_arg.is_none() ? controller.task().test_angle : to_finite(theta0_arg, "theta0");
  search::BoundarySearchResult r;
  {
    py::gil_scoped_release release;
    r = search::max_parameter(controller, param, theta0, s);
  }
  py::dict out = result_dict(r);
  out["param"] = param;
  out["lower"] = s.lower;
  out["upper"] = s.upper;
  out["theta0"] = theta0;
  return out;
}

template <class Recipe>
void def_max_param(py::module_& m) {
  m.def("max_param", &max_param<Recipe>, py::arg("controller"), py::arg("param"),
        py::arg("theta0") = py::none(), py::arg("lower") = py::none(),
        py::arg("upper") = py::none(), py::arg("xtol") = 0.01, py::arg("max_evaluations") = 60,
        py::arg("global_evaluations") = 20,
        "robustness_search max-param: the largest value of plant parameter `param` in "
        "[lower, upper] (default: the controller's value to 10 times it) at which the "
        "controller still swings up from theta0 (NLopt DIRECT-L, then bisection).");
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
  def_max_param<PendulumRecipe>(m);
  def_max_param<recipes::CartPoleSwingUpRecipe>(m);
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
