#pragma once
/// \file
/// The mean feature energy of an NGnet, E|φ|² = the mean of Σ_k b_k(x)² over its box: the factor
/// by which a TD step of the critic moves V at a visited state (ΔV ≈ η κ δ |φ(x)|², 3.9, 3.10).
/// It depends on the grid (0.162 for the pendulum's 21×21 critic, 0.029 for the cart-pole's
/// 7×7×21×21), which is why a fixed η does not transfer between grids
/// (docs/TUTORIAL.md#the-critics-learning-rate, learn/settings.h's eta_rule).
///
/// As b_k(x) = Π_d β_{d,i_d}(x_d) (approx/ngnet.h), |φ(x)|² = Π_d Σ_i β_{d,i}(x_d)², and for x
/// uniform over the box the mean is the product of the per-axis means, each a one-dimensional
/// integral. Each is computed by the midpoint rule with kEnergyPointsPerCell points per grid
/// cell; Σ_i β² is smooth on the scale of a cell, so the rule is accurate to far below the
/// percent that matters for a learning rate (tests/approx/ngnet_test.cc checks it against a
/// sample of the full network).

#include <vector>

#include "rrl/approx/ngnet.h"

namespace rrl::approx {

/// Midpoint-rule points per grid cell of each axis.
inline constexpr int kEnergyPointsPerCell = 64;

/// The mean of Σ_i β_i(x)² over the axis' range [lo, hi] (one period for a periodic axis), for
/// the network's window radius.
inline double mean_axis_energy(const Axis& axis, int window_radius) {
  const NGnet line({axis}, 1, window_radius);
  Features f = line.make_features();
  const int cells = axis.periodic ? axis.count : std::max(axis.count - 1, 1);
  const int points = cells * kEnergyPointsPerCell;
  const double width = (axis.hi - axis.lo) / points;
  double sum = 0.0;
  for (int p = 0; p < points; ++p) {
    const double x = axis.lo + (p + 0.5) * width;
    line.features(&x, &f, false);
    double energy = 0.0;
    for (int j = 0; j < f.active; ++j) energy += f.b[j] * f.b[j];
    sum += energy;
  }
  return sum / points;
}

/// E|φ|² over the box of `axes` (x uniform), for a network with `window_radius`.
inline double mean_feature_energy(const std::vector<Axis>& axes, int window_radius) {
  double energy = 1.0;
  for (const Axis& axis : axes) energy *= mean_axis_energy(axis, window_radius);
  return energy;
}

/// E|φ|² of a network (its axes and window).
inline double mean_feature_energy(const NGnet& net) {
  return mean_feature_energy(net.axes(), net.window_radius());
}

}  // namespace rrl::approx
