// The swing-up tasks (include/rrl/problem/): the paper's reward, trial length and termination,
// for the Python environments (python/rrl/envs.py), which simulate with transition().

#include "common.h"
#include "plant_binding.h"
#include "rrl/problem/cart_pole_swing_up.h"
#include "rrl/problem/pendulum_swing_up.h"

namespace rrl::python {

namespace {

template <class Task>
using StateOf = plant::StateOf<typename Task::Plant>;

// q = L(x) - sum_i S_i(u_i) + sum_j Omega_j(w_j), the augmented reward of (3.15) the
// learners use for the transition from x under (u, w).
template <class Task>
double reward(const Task& task, const StateOf<Task>& x,
              const plant::ControlOf<typename Task::Plant>& u,
              const plant::DisturbanceOf<typename Task::Plant>& w) {
  double q = task.state_reward(x);
  for (size_t i = 0; i < task.control_cost.size(); ++i) q -= task.control_cost[i].cost(u[i]);
  for (size_t j = 0; j < task.disturbance_cost.size(); ++j)
    q += task.disturbance_cost[j].cost(w[j]);
  return q;
}

// One step of dt from x under (u, w) made admissible (finite cost): the next state, q at x, and
// whether the next state failed or is up.
template <class Task>
py::tuple transition(const Task& task, const py::handle& xs, const py::handle& us,
                     const py::handle& ws, double dt) {
  using Plant = typename Task::Plant;
  if (!(dt > 0 && std::isfinite(dt))) throw std::invalid_argument("dt must be finite and > 0");
  const auto x = state_of<Plant>(xs);
  auto u = control_of<Plant>(us);
  auto w = disturbance_of<Plant>(ws);
  for (int i = 0; i < u.size(); ++i) u[i] = task.control_cost[i].admissible(u[i]);
  for (int j = 0; j < w.size(); ++j) w[j] = task.disturbance_cost[j].admissible(w[j]);
  const auto next = plant::rk4_step(task.plant, x, u, w, dt);
  return py::make_tuple(next, reward(task, x, u, w), task.failed(next), task.up(next));
}

template <class Task>
py::class_<Task> bind_task(py::module_& m, const char* name, const char* doc) {
  using Plant = typename Task::Plant;
  py::class_<Task> c(m, name, doc);
  c.def(py::init([](const py::object& plant) {
          Task t;
          if (!plant.is_none()) set_parameters<Plant>(&t.plant, plant.cast<py::dict>());
          return t;
        }),
        py::arg("plant") = py::none())
      .def_property(
          "plant", [](const Task& t) { return t.plant; },
          [](Task& t, const Plant& p) {
            plant::validate_parameters(p);
            t.plant = p;
          })
      .def_readonly("trial_duration", &Task::trial_duration)
      .def_readonly("up_angle", &Task::up_angle)
      .def_readonly("over_rotation", &Task::over_rotation)
      .def_readonly("terminal_reward", &Task::terminal_reward)
      .def_readonly("terminal_duration", &Task::terminal_duration)
      .def_readonly("success_time", &Task::success_time)
      .def_readonly("test_angle", &Task::test_angle)
      .def(
          "state_reward",
          [](const Task& t, const py::handle& x) { return t.state_reward(state_of<Plant>(x)); },
          py::arg("x"), "L(x)")
      .def(
          "reward",
          [](const Task& t, const py::handle& x, const py::handle& u, const py::handle& w) {
            return reward(t, state_of<Plant>(x), control_of<Plant>(u), disturbance_of<Plant>(w));
          },
          py::arg("x"), py::arg("u"), py::arg("w"), "q = L(x) - S(u) + Omega(w) (3.15)")
      .def("failed",
           [](const Task& t, const py::handle& x) { return t.failed(state_of<Plant>(x)); })
      .def("up", [](const Task& t, const py::handle& x) { return t.up(state_of<Plant>(x)); })
      .def("start_at", &Task::start_at, py::arg("theta0"))
      .def("transition", &transition<Task>, py::arg("x"), py::arg("u"), py::arg("w"),
           py::arg("dt") = plant::kPaperTimeStep,
           "(next state by RK4, q at x, failed(next), up(next)); u and w kept at finite cost.");
  c.attr("angle_index") = Task::kAngle;
  c.attr("name") = Task::kName;
  return c;
}

}  // namespace

void bind_tasks(py::module_& m) {
  auto pendulum = bind_task<problem::PendulumSwingUp>(
      m, "PendulumSwingUpTask",
      "The pendulum swing-up of section 4.2: q = cos(theta) - 1 "
      "- 0.05 u^2 + gamma^2 w^2, 20 s trials, |theta| > 5 pi fails.");
  pendulum.def_property("gamma", &problem::PendulumSwingUp::gamma,
                        [](problem::PendulumSwingUp& t, double g) {
                          if (!(g > 0))
                            throw std::invalid_argument("gamma must be > 0 (inf: no disturbance)");
                          t.set_gamma(g);
                        });
  auto cart_pole = bind_task<problem::CartPoleSwingUp>(
      m, "CartPoleSwingUpTask",
      "The cart-pole swing-up of section 4.3: saturating costs, "
      "u_max = 20 N, w_max = (1, 10), the track ends fail.");
  cart_pole
      .def_property_readonly(
          "u_max", [](const problem::CartPoleSwingUp& t) { return t.control_cost[0].maximum; })
      .def_property_readonly("w_max", [](const problem::CartPoleSwingUp& t) {
        return std::vector<double>{t.disturbance_cost[0].maximum, t.disturbance_cost[1].maximum};
      });
}

}  // namespace rrl::python
