#pragma once
/// \file
/// One input dimension of a grid network (approx/ngnet.h): its range, its centres, and whether
/// it is an angle, periodic or wrapped.

#include <ceres/jet.h>

#include <cmath>
#include <stdexcept>

namespace rrl::approx {

/// The value part of a double or a ceres::Jet (what a comparison sees).
inline double scalar_value(double x) { return x; }
template <typename T, int N>
inline double scalar_value(const ceres::Jet<T, N>& x) {
  return scalar_value(x.a);
}

/// One input dimension of a grid network.
struct Axis {
  double lo = 0.0;        ///< lower end of the box
  double hi = 1.0;        ///< upper end of the box (for periodic axes: lo + period)
  int count = 1;          ///< number of centres, >= 1
  bool periodic = false;  ///< an angle with period hi - lo
  /// Not periodic, but fed the input less whole periods hi - lo, in [lo, hi): an angle on a
  /// plain grid whose two ends are different points (learn/angle_grid.h, "wrapped").
  bool wrap = false;

  /// Grid spacing σ: the period / count on a periodic axis, (hi - lo)/(count - 1) otherwise
  /// (hi - lo for a single centre).
  double spacing() const {
    if (periodic) return (hi - lo) / count;
    return count > 1 ? (hi - lo) / (count - 1) : (hi - lo);
  }
  /// Centre i: lo + i σ (a single centre on a non-periodic axis sits in the middle).
  double center(int i) const {
    if (!periodic && count == 1) return 0.5 * (lo + hi);
    return lo + i * spacing();
  }
  /// What the grid sees of x: x itself, or on a wrapped axis x - k (hi - lo) in [lo, hi) (k from
  /// the value only, so the derivative stays 1; rounding may leave it an ulp outside).
  template <class T>
  T input(const T& x) const {
    if (!wrap) return x;
    return x - (hi - lo) * std::floor((scalar_value(x) - lo) / (hi - lo));
  }
  /// Throws std::invalid_argument if the axis is unusable.
  void validate() const {
    if (count < 1) throw std::invalid_argument("NGnet axis: grid size must be >= 1");
    if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo))
      throw std::invalid_argument("NGnet axis: needs finite lo < hi");
    if (periodic && wrap) throw std::invalid_argument("NGnet axis: periodic or wrapped, not both");
  }
};

}  // namespace rrl::approx
