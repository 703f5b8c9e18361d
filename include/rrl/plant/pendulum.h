#pragma once
/// \file
/// The single pendulum of appendix A, and its linearisation about the upright position
/// (appendix B).

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "rrl/plant/parameters.h"
#include "rrl/plant/plant.h"

namespace rrl::plant {

/// Pendulum swing-up plant (appendix A). State x = (θ, θ̇) with θ measured from upright [rad],
/// control u = T, the torque [N·m], disturbance w on the angular acceleration [rad/s²].
///
///   m l² θ̈ = -μ θ̇ + m g l sin θ + T                                          (A.1)
///   ẋ = (θ̇, (g/l) sin θ - μ/(m l²) θ̇)' + (0, 1/(m l²))' u + (0, 1)' w          (A.2)
///
/// θ is not wrapped: a trial ends when |θ| > 5π (4.2.1; docs/PAPER_NOTES.md#pendulum-task).
struct Pendulum {
  static constexpr int kStates = 2;
  static constexpr int kControls = 1;
  static constexpr int kDisturbances = 1;
  static constexpr const char* kName = "pendulum";

  double m = 1.0;    ///< mass [kg], > 0
  double l = 1.0;    ///< length [m], > 0
  double g = 9.8;    ///< gravity [m/s²], >= 0
  double mu = 0.01;  ///< viscous friction [N·m·s/rad], >= 0

  static std::array<bool, kStates> periodic() { return {true, false}; }
  static std::array<const char*, kStates> state_names() { return {"theta", "theta_dot"}; }
  static auto parameters() {
    return std::array<Parameter<Pendulum>, 4>{{
        {"m", "kg", "pendulum mass", &Pendulum::m, 0.0, false},
        {"l", "m", "pendulum length", &Pendulum::l, 0.0, false},
        {"g", "m/s^2", "gravity", &Pendulum::g, 0.0, true},
        {"mu", "N*m*s/rad", "viscous friction", &Pendulum::mu, 0.0, true},
    }};
  }

  /// Eq. A.2 for any scalar type.
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    using std::sin;
    const double inv_ml2 = 1.0 / (m * l * l);
    xdot[0] = x[1];
    xdot[1] = (g / l) * sin(x[0]) - (mu * inv_ml2) * x[1] + inv_ml2 * u[0] + w[0];
  }
};

/// The linearisation of the pendulum about x = 0 (appendix B, eq. B.1):
///   ẋ = A x + B1 u + B2 w,  A = [[0, 1], [g/l, -μ/(m l²)]],  B1 = (0, 1/(m l²))',  B2 = (0, 1)'.
struct LinearPendulum {
  static constexpr int kStates = 2;
  static constexpr int kControls = 1;
  static constexpr int kDisturbances = 1;
  static constexpr const char* kName = "linear_pendulum";

  double m = 1.0;    ///< mass [kg], > 0
  double l = 1.0;    ///< length [m], > 0
  double g = 9.8;    ///< gravity [m/s²], >= 0
  double mu = 0.01;  ///< viscous friction [N·m·s/rad], >= 0

  // The linear problem is posed on a small neighbourhood of upright: nothing is wrapped.
  static std::array<bool, kStates> periodic() { return {false, false}; }
  static std::array<const char*, kStates> state_names() { return {"theta", "theta_dot"}; }
  static auto parameters() {
    return std::array<Parameter<LinearPendulum>, 4>{{
        {"m", "kg", "pendulum mass", &LinearPendulum::m, 0.0, false},
        {"l", "m", "pendulum length", &LinearPendulum::l, 0.0, false},
        {"g", "m/s^2", "gravity", &LinearPendulum::g, 0.0, true},
        {"mu", "N*m*s/rad", "viscous friction", &LinearPendulum::mu, 0.0, true},
    }};
  }

  Eigen::Matrix2d A() const {
    Eigen::Matrix2d a;
    a << 0.0, 1.0, g / l, -mu / (m * l * l);
    return a;
  }
  Eigen::Vector2d B1() const { return Eigen::Vector2d(0.0, 1.0 / (m * l * l)); }
  Eigen::Vector2d B2() const { return Eigen::Vector2d(0.0, 1.0); }

  /// Eq. B.1 for any scalar type.
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    const double inv_ml2 = 1.0 / (m * l * l);
    xdot[0] = x[1];
    xdot[1] = (g / l) * x[0] - (mu * inv_ml2) * x[1] + inv_ml2 * u[0] + w[0];
  }
};

}  // namespace rrl::plant
