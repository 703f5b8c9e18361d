// The plants: constructed with named, validated parameters (rrl::plant::set_parameter), the
// flow f(x, u, w), one RK4 step (rrl::plant::rk4_step) and the exact Jacobians through Jets
// (rrl::plant::plant_jacobians).

#include <sstream>

#include "common.h"
#include "plant_binding.h"
#include "rrl/plant/cart_pole.h"
#include "rrl/plant/pendulum.h"

namespace rrl::python {

namespace {

// f and its Jacobians at one point, as numpy arrays.
struct Jacobians {
  Eigen::VectorXd f;
  Eigen::MatrixXd dfdx, dfdu, dfdw;
};

template <class Plant>
Jacobians jacobians(const Plant& plant, const py::handle& x, const py::handle& u,
                    const py::handle& w) {
  const auto j = plant::plant_jacobians(plant, state_of<Plant>(x), control_of<Plant>(u),
                                        disturbance_of<Plant>(w));
  return {j.f, j.dfdx, j.dfdu, j.dfdw};
}

// The methods every plant has.
template <class Plant>
void plant_methods(py::class_<Plant>& c) {
  c.def(
      "f",
      [](const Plant& p, const py::handle& x, const py::handle& u, const py::handle& w) {
        return plant::flow(p, state_of<Plant>(x), control_of<Plant>(u), disturbance_of<Plant>(w));
      },
      py::arg("x"), py::arg("u"), py::arg("w"), "The flow dx/dt = f(x, u, w).");
  c.def(
      "rk4_step",
      [](const Plant& p, const py::handle& x, const py::handle& u, const py::handle& w,
         const py::handle& dt) {
        const double h = to_finite(dt, "dt");
        if (!(h > 0)) throw std::invalid_argument("dt must be > 0");
        return plant::rk4_step(p, state_of<Plant>(x), control_of<Plant>(u),
                               disturbance_of<Plant>(w), h);
      },
      py::arg("x"), py::arg("u"), py::arg("w"), py::arg("dt") = plant::kPaperTimeStep,
      "One classical Runge-Kutta step of length dt from x, u and w held (what the learners "
      "simulate with).");
  c.def("jacobians", &jacobians<Plant>, py::arg("x"), py::arg("u"), py::arg("w"),
        "f and the exact Jacobians df/dx, df/du, df/dw at (x, u, w), through ceres::Jet.");
}

}  // namespace

void bind_plants(py::module_& m) {
  py::class_<Jacobians>(m, "Jacobians", "f(x, u, w) and its Jacobians at one point.")
      .def_readonly("f", &Jacobians::f, "f(x, u, w), shape (n,)")
      .def_readonly("dfdx", &Jacobians::dfdx, "df/dx, shape (n, n)")
      .def_readonly("dfdu", &Jacobians::dfdu, "df/du, the input gain, shape (n, m)")
      .def_readonly("dfdw", &Jacobians::dfdw, "df/dw, the disturbance gain, shape (n, l)");

  auto pendulum = bind_plant<plant::Pendulum>(
      m, "Pendulum",
      "The single pendulum of appendix A: x = (theta, theta_dot), theta from upright.");
  plant_methods(pendulum);
  auto linear = bind_plant<plant::LinearPendulum>(
      m, "LinearPendulum", "The pendulum linearised about upright (appendix B).");
  plant_methods(linear);
  linear.def("A", &plant::LinearPendulum::A, "The drift matrix A of (B.1).")
      .def("B1", &plant::LinearPendulum::B1, "The control input matrix B1.")
      .def("B2", &plant::LinearPendulum::B2, "The disturbance input matrix B2.");
  auto cart_pole = bind_plant<plant::CartPole>(
      m, "CartPole", "The cart-pole of appendix C: x = (x, v, theta, theta_dot), w = (w1, w2).");
  plant_methods(cart_pole);
}

}  // namespace rrl::python
