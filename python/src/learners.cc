// PendulumLearner and CartPoleLearner: a learner of the paper's swing-up task, which is also a
// learned controller (load_controller reads the programs' controller files into one).

#include <limits>

#include "evaluation.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/paper.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/study/controller_file.h"

namespace rrl::python {

namespace {

template <class Recipe>
using Class = py::class_<PyLearner<Recipe>>;

// The step-level interface, its start: a start state and begin_trial.
template <class Recipe>
void bind_trial_start(Class<Recipe>& c) {
  using Self = PyLearner<Recipe>;
  using Plant = typename Self::Plant;
  c.def(
      "initial_state",
      [](Self& s) {
        mutation(s, "initial_state");
        return s.learner.task().initial_state(s.learner.rng());
      },
      "A start state drawn from the task's distribution with the learner's own random "
      "engine (what learn() draws each trial from).");
  c.def(
      "begin_trial",
      [](Self& s, const py::handle& x0, bool learn, int trial, double stop_after_t_up) {
        mutation(s, "begin_trial");
        outside_trial(s, "begin_trial");
        learn::TrialOptions o{learn ? learn::Mode::kLearn : learn::Mode::kGreedy, trial,
                              stop_after_t_up};
        s.learner.begin_trial(state_of<Plant>(x0), o);
        s.in_trial = true;
        s.acted = false;
      },
      py::arg("x0"), py::arg("learn") = true, py::arg("trial") = 0,
      py::arg("stop_after_t_up") = std::numeric_limits<double>::infinity(),
      "Starts a trial at x0: learning (noise, disturber, updates) or greedy.");
}

// The step-level interface: a Python simulator drives a trial one transition at a time.
template <class Recipe>
void bind_step_api(Class<Recipe>& c) {
  using Self = PyLearner<Recipe>;
  using Plant = typename Self::Plant;
  bind_trial_start(c);
  c.def(
      "act",
      [](Self& s) {
        mutation(s, "act");
        if (!s.in_trial || s.learner.trial_over())
          throw std::runtime_error("act: no trial under way (call begin_trial)");
        if (s.acted) throw std::runtime_error("act: observe the state reached first");
        const auto a = s.learner.act();
        s.acted = true;
        return py::make_tuple(a.u, a.w);
      },
      "The action (u, w) to hold over the next dt.");
  c.def(
      "observe",
      [](Self& s, const py::handle& x) {
        mutation(s, "observe");
        if (!s.acted) throw std::runtime_error("observe: call act() first");
        const auto next = state_of<Plant>(x);
        s.acted = false;
        return s.learner.observe(next);
      },
      py::arg("x"), "Reports the state reached after dt; learns from it. Returns trial_over.");
  c.def(
      "end_trial",
      [](Self& s) {
        mutation(s, "end_trial");
        if (!s.in_trial) throw std::runtime_error("end_trial: no trial under way");
        s.in_trial = s.acted = false;
        return trial_dict(s.learner.end_trial());
      },
      "Ends the trial; returns t_up, duration, failed and mean_abs_td.");
  c.def_property_readonly("trial_over", [](const Self& s) {
    query(s, "trial_over");
    return s.learner.trial_over();
  });
  c.def_property_readonly("state", [](const Self& s) {
    query(s, "state");
    return s.learner.state();
  });
}

// V, its gradient, the greedy action and the closed-loop Jacobian at a state: const queries,
// callable during a trial without changing it.
template <class Recipe>
void bind_learned_functions(Class<Recipe>& c) {
  using Self = PyLearner<Recipe>;
  using Plant = typename Self::Plant;
  c.def(
      "greedy_action",
      [](const Self& s, const py::handle& x) {
        query(s, "greedy_action");
        const auto [u, w] = s.learner.greedy_action(state_of<Plant>(x));
        return py::make_tuple(u, w);
      },
      py::arg("x"), "The greedy control and the scheme's worst disturbance (u, w) at x.");
  c.def(
      "value",
      [](const Self& s, const py::handle& x) {
        query(s, "value");
        return s.learner.value(state_of<Plant>(x));
      },
      py::arg("x"), "V(x).");
  c.def(
      "value_gradient",
      [](const Self& s, const py::handle& x) {
        query(s, "value_gradient");
        return s.learner.value_gradient(state_of<Plant>(x));
      },
      py::arg("x"), "dV/dx at x.");
  c.def(
      "input_gain",
      [](const Self& s, const py::handle& x) {
        query(s, "input_gain");
        return s.learner.input_gain(state_of<Plant>(x));
      },
      py::arg("x"), "df/du the value-gradient policy uses at x (the learned model's or exact).");
  c.def(
      "closed_loop_jacobian",
      [](const Self& s, const py::handle& x, double h) {
        query(s, "closed_loop_jacobian");
        return s.learner.closed_loop_jacobian(state_of<Plant>(x), h);
      },
      py::arg("x"), py::arg("h") = 1e-5,
      "d/dx of the greedy closed loop f(x, u*(x), 0) on the environment (evaluate --linearize).");
}

template <class Recipe>
void bind_evaluation(Class<Recipe>& c) {
  using Self = PyLearner<Recipe>;
  c.def("evaluate", &evaluate_trial<Recipe>, py::arg("theta0") = py::none(),
        py::arg("plant") = py::none(), py::arg("duration") = py::none(), py::arg("trace") = false,
        "One greedy trial from rest at theta0 (default: the task's test angle) on the "
        "environment with the parameters in `plant` changed, as the evaluate program runs it. "
        "Returns theta0, t_up, failed, success, diverged, parameters (and trace: t, x, u).");
  c.def("evaluate_tests", &evaluate_tests<Recipe>, py::arg("tests"), py::arg("seed") = 1,
        py::arg("plant") = py::none(), py::arg("duration") = py::none(),
        "evaluate --tests N: greedy trials from the task's random starts; the success rate.");
  c.def(
      "save",
      [](const Self& s, const py::object& path) {
        io::write_file_atomically(path_of(path), controller_text(s, "save"));
      },
      py::arg("path"), "Writes the controller file (the programs' controller-<k>.json format).");
  c.def(
      "to_json", [](const Self& s) { return controller_text(s, "to_json"); },
      "The controller file's text.");
  c.def(
      "copy", [](const Self& s) { return learner_copy(s, "copy"); },
      "A learner of its own with the same state (for another thread, say).");
  c.def("__copy__", [](const Self& s) { return learner_copy(s, "copy"); });
  c.def("__deepcopy__", [](const Self& s, const py::dict&) { return learner_copy(s, "copy"); });
}

// What the learner was made with, and the plant it is tested on.
template <class Recipe>
void bind_properties(Class<Recipe>& c) {
  using Self = PyLearner<Recipe>;
  using Task = typename Recipe::Problem;
  using Plant = typename Self::Plant;
  c.attr("task") = Task::kName;
  c.def_property_readonly(
      "scheme", [](const Self& s) { return learn::scheme_name(s.learner.settings().scheme); });
  c.def_readonly("seed", &Self::seed);
  c.def_property_readonly(
      "settings", [](const Self& s) { return to_python(io::to_json(s.learner.settings())); },
      "The learner settings (the names of --setting) as a dict.");
  c.def_property_readonly("dt", [](const Self& s) { return s.learner.settings().dt; });
  c.def_property_readonly(
      "plant", [](const Self& s) { return s.learner.task().plant; },
      "The plant learned on (a copy): the controller's own knowledge.");
  c.def_property(
      "environment", [](const Self& s) { return s.learner.environment(); },
      [](Self& s, const Plant& p) {
        mutation(s, "environment");
        outside_trial(s, "environment");
        plant::validate_parameters(p);
        s.learner.environment() = p;
      },
      "The plant learn() and evaluate() simulate (a copy); assign a changed one to test the "
      "controller on it without telling the controller.");
  c.def_property_readonly("trial_duration",
                          [](const Self& s) { return s.learner.task().trial_duration; });
  c.def_property_readonly("success_time",
                          [](const Self& s) { return s.learner.task().success_time; });
  c.def_property_readonly("test_angle", [](const Self& s) { return s.learner.task().test_angle; });
  if constexpr (Task::kHasGamma)
    c.def_property_readonly("gamma", [](const Self& s) { return s.learner.task().gamma(); });
  c.def(
      "start_at", [](const Self& s, double theta0) { return s.learner.task().start_at(theta0); },
      py::arg("theta0"), "The state at rest at angle theta0.");
  c.def(
      "memory_bytes",
      [](const Self& s) {
        query(s, "memory_bytes");
        return learn::learner_memory_bytes(s.learner);
      },
      "About the heap memory the learner holds [bytes] (what the memory checks budget).");
}

template <class Recipe>
void bind_learner(py::module_& m, const char* name, const char* program,
                  const std::vector<std::string>& schemes, const std::string& doc) {
  PyLearner<Recipe>::kind = name;
  Class<Recipe> c(m, name, doc.c_str());
  c.def(py::init([schemes](const std::string& scheme, const py::object& gamma,
                           const py::object& w_max, const py::object& settings,
                           const std::string& input_gain, const py::object& plant,
                           const py::object& seed) {
          return make_learner<Recipe>(schemes, scheme, gamma, w_max, settings, input_gain, plant,
                                      seed);
        }),
        py::arg("scheme") = "vg-robust", py::kw_only(), py::arg("gamma") = py::none(),
        py::arg("w_max") = py::none(), py::arg("settings") = py::none(), py::arg("input_gain") = "",
        py::arg("plant") = py::none(), py::arg("seed") = 1,
        (std::string("A fresh learner, as `") + program +
         " --scheme SCHEME [--gamma G] [--w-max ...] [--setting NAME=VALUE]... "
         "[--input-gain model|exact] [--set NAME=VALUE]... --seed SEED` makes its controller 0.")
            .c_str());
  c.def("learn", &learn_trials<Recipe>, py::arg("trials"), py::arg("progress") = py::none(),
        "Runs `trials` learning trials from the task's random starts, in C++ with the GIL "
        "released; progress(trial, t_up) is called after each. Returns the learning curve "
        "(t_up, failed), complete, and divergence (the message if learning diverged).");
  bind_properties(c);
  bind_step_api(c);
  bind_learned_functions(c);
  bind_evaluation(c);
}

// A controller file of either task into its learner class, through the programs' own reader
// and dispatch (rrl/study/controller_file.h, rrl/recipes/paper.h): the bounded reader, the
// memory of the text and of its JSON checked before it is parsed (a JSON document that cannot
// be built must not be started: freeing a half-built one needs memory too), the programs'
// message for a task none knows.
py::object load_controller(const py::object& path_like) {
  const std::string path = path_of(path_like);
  return study::with_controller_file<recipes::PaperSwingUpRecipes>(
      path, [&](auto recipe, const nlohmann::json& file) {
        return py::cast(load_learner<typename decltype(recipe)::type>(file, path));
      });
}

}  // namespace

void bind_learners(py::module_& m) {
  py::register_exception<rrl::DivergenceError>(m, "DivergenceError", PyExc_RuntimeError);
  bind_learner<recipes::PendulumSwingUpRecipe>(
      m, "PendulumLearner", "pendulum_swingup", {"adc", "ac", "vg-robust", "vg-standard"},
      "A learner (and learned controller) of the pendulum swing-up of section 4.2.");
  bind_learner<recipes::CartPoleSwingUpRecipe>(
      m, "CartPoleLearner", "cartpole_swingup", {"vg-robust", "vg-standard"},
      "A learner (and learned controller) of the cart-pole swing-up of section 4.3.");
  m.def("load_controller", &load_controller, py::arg("path"),
        "Reads a controller file written by the programs (or by save()) into a "
        "PendulumLearner or CartPoleLearner; ValueError for a bad file.");
}

}  // namespace rrl::python
