// The linear H-infinity pieces (src/hinf/game_riccati.cc): the game Riccati solution, gamma*,
// the H-infinity norm and the closed-loop certificate, on numpy matrices.

#include <limits>

#include "common.h"
#include "rrl/hinf/game_riccati.h"
#include "rrl/recipes/linear_case.h"

namespace rrl::python {

namespace {

// A 2-D array (a 1-D one is a column, a number 1x1) of numbers as an Eigen matrix.
Eigen::MatrixXd to_matrix(const py::handle& value, const std::string& what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || py::isinstance<py::str>(value)) {
    PyErr_Clear();
    throw std::invalid_argument(what + " must be a matrix of numbers");
  }
  if (a.ndim() > 2) throw std::invalid_argument(what + " must be a matrix (at most 2-D)");
  const py::ssize_t rows = a.ndim() == 0 ? 1 : a.shape(0);
  const py::ssize_t cols = a.ndim() == 2 ? a.shape(1) : 1;
  Eigen::MatrixXd m(rows, cols);
  for (py::ssize_t i = 0; i < rows; ++i)
    for (py::ssize_t j = 0; j < cols; ++j) m(i, j) = a.data()[i * cols + j];
  return m;
}

hinf::GameProblem make_problem(const py::handle& A, const py::handle& B1, const py::handle& B2,
                               const py::handle& Q, const py::handle& R, double gamma, double tau) {
  hinf::GameProblem p;
  p.A = to_matrix(A, "A");
  p.B1 = to_matrix(B1, "B1");
  p.B2 = to_matrix(B2, "B2");
  p.Q = to_matrix(Q, "Q");
  p.R = to_matrix(R, "R");
  p.gamma = gamma;
  p.tau = tau;
  p.validate();
  return p;
}

void bind_game_problem(py::module_& m) {
  const double inf = std::numeric_limits<double>::infinity();
  py::class_<hinf::GameProblem>(
      m, "GameProblem",
      "The linear-quadratic game: dx/dt = A x + B1 u + B2 w, reward -x'Qx - u'Ru + gamma^2 "
      "w'w discounted with time constant tau (inf: none). Validated on construction.")
      .def(py::init(&make_problem), py::arg("A"), py::arg("B1"), py::arg("B2"), py::arg("Q"),
           py::arg("R"), py::arg("gamma") = 1.0, py::arg("tau") = inf)
      .def_readonly("A", &hinf::GameProblem::A)
      .def_readonly("B1", &hinf::GameProblem::B1)
      .def_readonly("B2", &hinf::GameProblem::B2)
      .def_readonly("Q", &hinf::GameProblem::Q)
      .def_readonly("R", &hinf::GameProblem::R)
      .def_readonly("gamma", &hinf::GameProblem::gamma)
      .def_readonly("tau", &hinf::GameProblem::tau)
      .def(
          "with_gamma",
          [](const hinf::GameProblem& p, double g) {
            hinf::GameProblem q = p.with_gamma(g);
            q.validate();
            return q;
          },
          py::arg("gamma"))
      .def("S", &hinf::GameProblem::S, "S = B1 R^-1 B1' - gamma^-2 B2 B2'.")
      .def("shifted_A", &hinf::GameProblem::shifted_A, "A - I / (2 tau).");
}

void bind_game_solution(py::module_& m) {
  using S = hinf::GameSolution;
  py::class_<S>(m, "GameSolution", "P of the game Riccati equation, the gains, diagnostics.")
      .def_readonly("P", &S::P, "V(x) = -x'Px")
      .def_readonly("K_u", &S::K_u, "u = K_u x")
      .def_readonly("K_w", &S::K_w, "w = K_w x")
      .def_readonly("residual", &S::residual)
      .def_readonly("symmetry_error", &S::symmetry_error)
      .def_readonly("min_eig_P", &S::min_eig_P)
      .def_readonly("max_re_game", &S::max_re_game)
      .def_readonly("max_re_game_shifted", &S::max_re_game_shifted)
      .def_readonly("max_re_control", &S::max_re_control)
      .def_readonly("game_hurwitz", &S::game_hurwitz)
      .def_readonly("game_shifted_hurwitz", &S::game_shifted_hurwitz)
      .def_readonly("control_hurwitz", &S::control_hurwitz);
}

}  // namespace

void bind_hinf(py::module_& m) {
  py::register_exception<hinf::NoStabilisingSolution>(m, "NoStabilisingSolution",
                                                      PyExc_RuntimeError);
  bind_game_problem(m);
  bind_game_solution(m);
  m.def("solve_game_riccati", &hinf::solve_game_riccati, py::arg("problem"),
        "The stabilising PSD solution of A'P + PA - PSP + Q = P/tau (Hamiltonian method, "
        "Newton polish); NoStabilisingSolution (a RuntimeError) when gamma <= gamma*.");
  m.def("solve_game_riccati_sign", &hinf::solve_game_riccati_sign, py::arg("problem"),
        "The same P by the matrix sign function (an independent method).");
  m.def("game_riccati_residual", &hinf::game_riccati_residual, py::arg("problem"), py::arg("P"));
  m.def("critical_gamma", &hinf::critical_gamma, py::arg("problem"), py::arg("lo") = 0.0,
        py::arg("hi") = 1.0, py::arg("tol") = 1e-9,
        "gamma*, the smallest gamma with a stabilising solution (bisection, relative tol).");
  m.def(
      "hinf_norm",
      [](const py::handle& A, const py::handle& B, const py::handle& C, const py::handle& D,
         double tol) {
        const Eigen::MatrixXd d = D.is_none() ? Eigen::MatrixXd() : to_matrix(D, "D");
        return hinf::hinf_norm(to_matrix(A, "A"), to_matrix(B, "B"), to_matrix(C, "C"), d, tol);
      },
      py::arg("A"), py::arg("B"), py::arg("C"), py::arg("D") = py::none(), py::arg("tol") = 1e-10,
      "sup_w sigma_max(C (jwI - A)^-1 B + D) of a stable system.");
  m.def(
      "closed_loop_hinf_norm",
      [](const hinf::GameProblem& p, const py::handle& K_u, double tol) {
        return hinf::closed_loop_hinf_norm(p, to_matrix(K_u, "K_u"), tol);
      },
      py::arg("problem"), py::arg("K_u"), py::arg("tol") = 1e-10,
      "The H-infinity norm from w to (Q^1/2 x, R^1/2 u) of the shifted closed loop with "
      "u = K_u x: the certificate, <= gamma for the game's K_u.");
  m.def(
      "linear_pendulum_game",
      [](double gamma, double tau) {
        problem::LinearBalance task;
        task.set_gamma(gamma);
        hinf::GameProblem p = recipes::linear_game(task, tau);
        p.validate();
        return p;
      },
      py::arg("gamma"), py::arg("tau") = std::numeric_limits<double>::infinity(),
      "The game of section 4.1: the linearised pendulum (B.1) with its Q and R.");
}

}  // namespace rrl::python
