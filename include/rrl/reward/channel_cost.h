#pragma once
/// \file
/// The cost of one control or disturbance channel with a bound, its form chosen at run time: what
/// a task of one's own declares for each channel (a recipe chooses; controller files record it).
/// Both forms are priced by the same `weight` near zero, S(a) ≈ weight·a² (S''(0) = 2·weight),
/// so a disturbance channel's γ = √weight means the same local H∞ price whatever the form, and
/// `maximum` bounds the action:
///   quadratic:  S(a) = weight·a² for |a| ≤ maximum; the greedy action S'⁻¹ clipped to ±maximum
///               (the minimiser of a convex cost over an interval); maximum = +∞ is the paper's
///               pendulum (A.3);
///   saturating: S(a) = d ∫₀ᵃ s⁻¹(b/maximum) db with d = 2·weight·maximum (C.8, C.9), greedy
///               maximum·s(z/d) (4.10, 4.11): the cart-pole's form, with the same small-signal
///               price as the quadratic one.
/// weight = +∞ is the standard limit γ = ∞: the greedy action is 0 and cost(0) = 0.
/// docs/TUTORIAL.md#12-choosing-the-disturbance-model-and-γ says how to choose.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rrl/reward/costs.h"

namespace rrl::reward {

enum class CostForm { kQuadratic, kSaturating };

struct ChannelCost {
  CostForm form = CostForm::kQuadratic;
  double weight = 1.0;  ///< S''(0)/2: R, or γ² for a disturbance
  double maximum = std::numeric_limits<double>::infinity();  ///< the bound on |a|

  static ChannelCost quadratic(double weight,
                               double maximum = std::numeric_limits<double>::infinity()) {
    return {CostForm::kQuadratic, weight, maximum};
  }
  static ChannelCost saturating(double weight, double maximum) {
    return {CostForm::kSaturating, weight, maximum};
  }

  bool saturating() const { return form == CostForm::kSaturating; }
  /// d of (C.9): the saturating form's scale.
  double scale() const { return 2.0 * weight * maximum; }

  double cost(double a) const {
    if (a == 0.0) return 0.0;
    if (std::abs(a) > maximum || (saturating() && std::abs(a) >= maximum))
      return std::numeric_limits<double>::infinity();
    if (!saturating()) return weight * a * a;
    return -(4.0 * scale() * maximum / (kPi * kPi)) * std::log(std::cos(0.5 * kPi * a / maximum));
  }
  double derivative(double a) const {
    return saturating() ? scale() * sigmoid_inverse(a / maximum) : 2.0 * weight * a;
  }
  /// S'⁻¹(z), within the bound.
  double greedy(double z) const {
    if (std::isinf(weight)) return 0.0;
    if (saturating()) return maximum * sigmoid(z / scale());
    return std::clamp(z / (2.0 * weight), -maximum, maximum);
  }
  /// The nearest action of finite cost (noise added to a bounded action stays in the bound).
  double admissible(double a) const {
    const double edge = saturating() ? maximum * (1.0 - 1e-9) : maximum;
    return std::clamp(a, -edge, edge);
  }
  /// S''(0) = 2·weight: the inverse of the greedy output's slope at 0.
  double curvature() const { return 2.0 * weight; }
  void validate() const {
    if (!(weight > 0.0)) throw std::invalid_argument("channel cost: weight must be > 0");
    if (!(maximum > 0.0)) throw std::invalid_argument("channel cost: maximum must be > 0");
    if (saturating() && !std::isfinite(maximum))
      throw std::invalid_argument("channel cost: a saturating cost needs a finite maximum");
  }
};

}  // namespace rrl::reward
