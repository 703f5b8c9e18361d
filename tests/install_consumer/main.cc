// A plant rrl does not ship, defined outside the library: a forced, damped Duffing oscillator
//   ẍ = -δ ẋ - α x - β x³ + b u + w.
// Its Jacobians come from the installed library's adapter and are checked here with the library's
// check against central differences and against the closed forms; exit code 0 only if they agree.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "rrl/plant/jacobian.h"
#include "rrl/plant/jacobian_check.h"
#include "rrl/plant/parameters.h"
#include "rrl/plant/plant.h"

struct Duffing {
  static constexpr int kStates = 2, kControls = 1, kDisturbances = 1;
  static constexpr const char* kName = "duffing";
  double delta = 0.2, alpha = -1.0, beta = 1.0, b = 0.5;
  static std::array<bool, 2> periodic() { return {false, false}; }
  static std::array<const char*, 2> state_names() { return {"x", "x_dot"}; }
  static auto parameters() {
    return std::array<rrl::plant::Parameter<Duffing>, 4>{{
        {"delta", "1/s", "damping", &Duffing::delta, 0.0, true},
        {"alpha", "1/s^2", "linear stiffness", &Duffing::alpha, -1e9, true},
        {"beta", "1/(m^2 s^2)", "cubic stiffness", &Duffing::beta, 0.0, true},
        {"b", "1/(kg)", "input gain", &Duffing::b, 0.0, false},
    }};
  }
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = -delta * x[1] - alpha * x[0] - beta * x[0] * x[0] * x[0] + b * u[0] + w[0];
  }
};

int main() {
  Duffing plant;
  rrl::plant::set_parameter(plant, "beta", 2.0);
  const Eigen::Vector2d x(0.7, -0.3);
  const Eigen::Matrix<double, 1, 1> u(0.4), w(0.1);
  const auto jac = rrl::plant::plant_jacobians(plant, x, u, w);
  // The library's check against central differences, and the closed forms
  // ∂ẍ/∂x = -α - 3βx², ∂ẍ/∂u = b, ∂ẍ/∂w = 1.
  const rrl::plant::JacobianCheck check = rrl::plant::check_jacobians<Duffing>(plant, {{x, u, w}});
  double worst = std::abs(jac.dfdu(1, 0) - plant.b);
  worst = std::max(worst, std::abs(jac.dfdw(1, 0) - 1.0));
  worst = std::max(worst, std::abs(jac.dfdx(1, 0) - (-plant.alpha - 3 * plant.beta * x[0] * x[0])));
  std::printf("duffing: %s; closed forms within %.3g\n", check.summary().c_str(), worst);
  return check.passed() && worst < 1e-12 ? 0 : 1;
}
