#pragma once
/// \file
/// Convex costs of the control and of the disturbance (section 3.2, eq. 3.15), each with the
/// inverse of its derivative, which the greedy policies (3.18-3.21, 4.6-4.11) need:
///   u_i = S_i'^{-1}(∂f/∂u_i' ∂V/∂x')   (3.18),   w_j = Ω_j'^{-1}(-∂f/∂w_j' ∂V/∂x')   (3.19).
/// The same inverse is the output function s_u (s_w) of the actor-disturber-critic (3.11, 3.12,
/// 4.6, 4.7).

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rrl/constants.h"

namespace rrl::reward {

using rrl::kPi;  // rrl/constants.h; the name reward::kPi stays

/// The saturating sigmoid s(x) = (2/π) atan(πx/2): s(0) = 0, s'(0) = 1, range (-1, 1).
/// (The printed C.10 swaps 2/π and π/2: docs/PAPER_NOTES.md#sigmoid.)
inline double sigmoid(double x) { return (2.0 / kPi) * std::atan(0.5 * kPi * x); }
/// s⁻¹(y) = (2/π) tan(πy/2) for |y| < 1.
inline double sigmoid_inverse(double y) { return (2.0 / kPi) * std::tan(0.5 * kPi * y); }

/// S(u) = weight·u² (3.23, A.3, B.2): S'(u) = 2·weight·u, S'⁻¹(z) = z/(2·weight).
/// For a disturbance, weight = γ² (3.4). weight = +∞ is the standard (non-robust) limit γ = ∞:
/// the greedy disturbance is then 0 and cost(0) = 0.
struct QuadraticCost {
  double weight = 1.0;

  double cost(double a) const { return a == 0.0 ? 0.0 : weight * a * a; }
  double derivative(double a) const { return 2.0 * weight * a; }
  /// S'⁻¹(z).
  double greedy(double z) const { return std::isinf(weight) ? 0.0 : z / (2.0 * weight); }
  /// The nearest admissible action (all of them are).
  double admissible(double a) const { return a; }
  /// S''(0): the inverse of the slope of the greedy output S'⁻¹ at 0.
  double curvature() const { return 2.0 * weight; }
  void validate() const {
    if (!(weight > 0.0)) throw std::invalid_argument("quadratic cost: weight must be > 0");
  }
};

/// S(u) = c ∫₀ᵘ s⁻¹(a/u_max) da = -(4 c u_max/π²) ln cos(πu/(2 u_max))   (C.8, C.9)
/// S'(u) = c s⁻¹(u/u_max), S'⁻¹(z) = u_max s(z/c)                          (4.10, 4.11)
struct SaturatingCost {
  double scale = 1.0;    ///< c (control) or d_j (disturbance)
  double maximum = 1.0;  ///< u_max or w_j^max

  double cost(double a) const {
    if (std::abs(a) >= maximum) return std::numeric_limits<double>::infinity();
    return -(4.0 * scale * maximum / (kPi * kPi)) * std::log(std::cos(0.5 * kPi * a / maximum));
  }
  double derivative(double a) const { return scale * sigmoid_inverse(a / maximum); }
  double greedy(double z) const { return maximum * sigmoid(z / scale); }
  /// S''(0) = c/u_max: the inverse of the slope of u_max s(z/c) at 0.
  double curvature() const { return scale / maximum; }
  /// The nearest action of finite cost: |a| is kept below the maximum (exploration noise added
  /// to a saturated action would otherwise leave the domain of S).
  double admissible(double a) const {
    const double edge = maximum * (1.0 - 1e-9);
    return std::clamp(a, -edge, edge);
  }
  void validate() const {
    if (!(scale > 0.0) || !(maximum > 0.0))
      throw std::invalid_argument("saturating cost: scale and maximum must be > 0");
  }
};

}  // namespace rrl::reward
