#pragma once
/// \file
/// The cart-pole of appendix C (Barto, Sutton & Anderson 1983, with friction).

#include <array>
#include <cmath>

#include "rrl/plant/parameters.h"
#include "rrl/plant/plant.h"

namespace rrl::plant {

/// Cart-pole swing-up plant (appendix C). State x = (x, v, θ, θ̇): cart position [m] and
/// velocity [m/s], pole angle from upright [rad] and its rate [rad/s]. Control u = F, the force
/// on the cart [N]. Disturbance w = (w1, w2): w1 adds to the cart acceleration, w2 to the pole's
/// angular acceleration (B2 of eq. C.6; docs/PAPER_NOTES.md#cart-pole-disturbance).
///
///   θ̈ = [g sinθ + cosθ (μc sgn(ẋ) - F - mp l θ̇² sinθ)/(mc+mp) - μp θ̇/(mp l)]
///        / [l (4/3 - mp cos²θ/(mc+mp))]                                           (C.1)
///   ẍ = [F + mp l (θ̇² sinθ - θ̈ cosθ) - μc sgn(ẋ)] / (mc+mp)                      (C.2)
///
/// The system is input-affine in F and w (C.3). The input gain printed in (C.5) is garbled
/// (docs/PAPER_NOTES.md#cart-pole-input-gain): take it from plant_jacobians() instead. The track
/// (±`track`) is enforced by the swing-up task, not by the dynamics.
struct CartPole {
  static constexpr int kStates = 4;
  static constexpr int kControls = 1;
  static constexpr int kDisturbances = 2;
  static constexpr const char* kName = "cart_pole";

  double mc = 1.0;     ///< cart mass [kg], > 0
  double mp = 0.1;     ///< pole mass [kg], > 0
  double l = 0.5;      ///< pole half-length [m], > 0
  double g = 9.8;      ///< gravity [m/s²], >= 0
  double mu_c = 5e-4;  ///< friction of cart on track [N], >= 0 (Coulomb)
  double mu_p = 2e-6;  ///< friction of pole on cart [N·m·s/rad], >= 0 (viscous)
  double track = 3.6;  ///< half-length of the track [m], > 0

  static std::array<bool, kStates> periodic() { return {false, false, true, false}; }
  static std::array<const char*, kStates> state_names() { return {"x", "v", "theta", "theta_dot"}; }
  static auto parameters() {
    return std::array<Parameter<CartPole>, 7>{{
        {"mc", "kg", "cart mass", &CartPole::mc, 0.0, false},
        {"mp", "kg", "pole mass", &CartPole::mp, 0.0, false},
        {"l", "m", "pole half-length", &CartPole::l, 0.0, false},
        {"g", "m/s^2", "gravity", &CartPole::g, 0.0, true},
        {"mu_c", "N", "friction of cart on track", &CartPole::mu_c, 0.0, true},
        {"mu_p", "N*m*s/rad", "friction of pole on cart", &CartPole::mu_p, 0.0, true},
        {"track", "m", "half-length of the track", &CartPole::track, 0.0, false},
    }};
  }

  /// Eqs. C.1, C.2 and C.6 for any scalar type.
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    using std::cos;
    using std::sin;
    const double inv_total = 1.0 / (mc + mp);
    // sgn(ẋ) compares the value only: its derivative is zero on both sides of ẋ = 0, where the
    // flow has a kink (Coulomb friction).
    const double sgn = x[1] > 0.0 ? 1.0 : (x[1] < 0.0 ? -1.0 : 0.0);
    const T s = sin(x[2]);
    const T c = cos(x[2]);
    const T rate2 = x[3] * x[3];
    const T num = g * s + c * ((mu_c * sgn - u[0] - (mp * l) * rate2 * s) * inv_total) -
                  (mu_p / (mp * l)) * x[3];
    const T den = l * (4.0 / 3.0 - (mp * inv_total) * (c * c));
    const T theta_acc = num * reciprocal(den);  // (C.1)
    const T cart_acc =
        (u[0] + (mp * l) * (rate2 * s - theta_acc * c) - mu_c * sgn) * inv_total;  // (C.2)
    xdot[0] = x[1];
    xdot[1] = cart_acc + w[0];  // B2 of (C.6)
    xdot[2] = x[3];
    xdot[3] = theta_acc + w[1];
  }
};

}  // namespace rrl::plant
