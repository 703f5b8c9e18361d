#pragma once
/// \file
/// The check every plant should pass (plant.h's rules): at each of a set of points (x, u, w),
///   - the value part of the Jet evaluation is the double evaluation of f, bit for bit (the flow
///     is written once for any scalar, with no branch that sees only one of them);
///   - the Jacobians through Jets equal central differences of the double flow,
///       ∂f/∂z_k ≈ (f(z + h e_k) - f(z - h e_k)) / 2h,  z = (x, u, w),
///     to within truncation (~h² f''') and rounding (~ε |f| / h): with h = 1e-6 and f of order 1,
///     about 1e-9, so that 1e-7 separates those from a real mistake (kJacobianTolerance).
/// rrl's plant tests, the examples and the tutorial use it on their plants.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "rrl/plant/jacobian.h"

namespace rrl::plant {

/// The default step h of the central differences and the tolerance that goes with it (above).
inline constexpr double kJacobianStep = 1e-6;
inline constexpr double kJacobianTolerance = 1e-7;

/// What check_jacobians found over all its points.
struct JacobianCheck {
  int points = 0;
  /// The largest |J_jet - J_fd| / max(1, |J_fd|) over every entry of [∂f/∂x ∂f/∂u ∂f/∂w].
  double worst_difference = 0.0;
  int worst_point = -1;                   ///< index of the point where it occurred
  int worst_row = -1, worst_column = -1;  ///< its entry: row of f, column of z = (x, u, w)
  /// The points where the Jets' value of f is not the double f bit for bit.
  std::vector<int> value_mismatches;

  /// Every value identical and worst_difference within `tolerance`.
  bool passed(double tolerance = kJacobianTolerance) const {
    return value_mismatches.empty() && worst_difference <= tolerance;
  }
  /// One line: "3 points: largest Jacobian difference 2.1e-10 (point 1, ∂f_2/∂z_0); values of
  /// f identical", or what went wrong.
  std::string summary() const;
};

/// Central differences [∂f/∂x ∂f/∂u ∂f/∂w] of the double flow at (x, u, w) with step h.
template <class Plant>
Eigen::Matrix<double, Plant::kStates, Plant::kStates + Plant::kControls + Plant::kDisturbances>
central_difference_jacobian(const Plant& plant, const StateOf<Plant>& x, const ControlOf<Plant>& u,
                            const DisturbanceOf<Plant>& w, double h = kJacobianStep) {
  constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;
  Eigen::Matrix<double, n + m + l, 1> z;
  z << x, u, w;
  auto f = [&](const Eigen::Matrix<double, n + m + l, 1>& v) {
    return flow(plant, StateOf<Plant>(v.template head<n>()),
                ControlOf<Plant>(v.template segment<m>(n)),
                DisturbanceOf<Plant>(v.template tail<l>()));
  };
  Eigen::Matrix<double, n, n + m + l> J;
  for (int k = 0; k < n + m + l; ++k) {
    auto zp = z, zm = z;
    zp[k] += h;
    zm[k] -= h;
    J.col(k) = (f(zp) - f(zm)) / (2.0 * h);
  }
  return J;
}

/// One point of check_jacobians.
template <class Plant>
struct JacobianPoint {
  StateOf<Plant> x;
  ControlOf<Plant> u;
  DisturbanceOf<Plant> w;
};

/// The check of the file comment at every point, with central-difference step h.
template <class Plant>
JacobianCheck check_jacobians(const Plant& plant, const std::vector<JacobianPoint<Plant>>& points,
                              double h = kJacobianStep) {
  constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;
  JacobianCheck check;
  for (const JacobianPoint<Plant>& p : points) {
    const int index = check.points++;
    const PlantJacobians<Plant> jet = plant_jacobians(plant, p.x, p.u, p.w);
    const StateOf<Plant> f = flow(plant, p.x, p.u, p.w);
    bool same = true;
    for (int i = 0; i < n; ++i) same = same && jet.f[i] == f[i];
    if (!same) check.value_mismatches.push_back(index);
    Eigen::Matrix<double, n, n + m + l> J;
    J << jet.dfdx, jet.dfdu, jet.dfdw;
    const auto fd = central_difference_jacobian(plant, p.x, p.u, p.w, h);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n + m + l; ++k) {
        const double d = std::abs(J(i, k) - fd(i, k)) / std::max(1.0, std::abs(fd(i, k)));
        if (!(d <= check.worst_difference)) {  // also catches NaN
          check.worst_difference = std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
          check.worst_point = index, check.worst_row = i, check.worst_column = k;
        }
      }
  }
  return check;
}

inline std::string JacobianCheck::summary() const {
  std::string s = std::to_string(points) + (points == 1 ? " point" : " points") +
                  ": largest Jacobian difference ";
  char number[32];
  std::snprintf(number, sizeof number, "%.2g", worst_difference);
  s += number;
  if (worst_point >= 0)
    s += " (point " + std::to_string(worst_point) + ", df_" + std::to_string(worst_row) + "/dz_" +
         std::to_string(worst_column) + ")";
  if (value_mismatches.empty()) return s + "; values of f identical";
  return s + "; the Jets' f differs from the double f at " +
         std::to_string(value_mismatches.size()) +
         " points (first: " + std::to_string(value_mismatches.front()) + ")";
}

}  // namespace rrl::plant
