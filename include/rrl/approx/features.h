#pragma once
/// \file
/// The function-approximator concept of rrl, and the sparse feature vector all of them share.
///
/// Every approximator in rrl is linear in its parameters, out_o(x) = Σ_k W_ok φ_k(x) (the NGnet
/// of D.1, the quadratic form of 4.2, the linear maps of 4.1 and 4.5), so one TD rule (3.9,
/// 3.10), one actor rule (3.13, 3.14) and one model rule (D.8) serve all of them. An
/// approximator A provides:
///   - `int dims() const;`     the input dimension
///   - `int size() const;`     the number of features K
///   - `int outputs() const;`  the number of outputs
///   - `Eigen::MatrixXd& weights();`  W, outputs × K
///   - `Features make_features() const;`  storage sized for it (allocated once)
///   - `void features(const double* x, Features* f, bool with_gradient = true,
///     int keep_axes = 0) const;`  φ(x) and (unless with_gradient is false) ∂φ/∂x, no
///     allocation. keep_axes = a promises that x_0..x_{a-1} equal those of the previous call on
///     f, so that an approximator may reuse what it computed for them; ignoring it is correct.
///   - `double value(const Features&, int o) const;`, `void gradient(const Features&, double*
///     grad, int o) const;`  out_o and ∂out_o/∂x from the features
///   - `template <class T> void evaluate(const T* x, T* out) const;`  for double and ceres::Jet,
///     whose double value equals value() exactly.

#include <vector>

namespace rrl {

/// Whether two approximators compute the same features at every x (same index and value), so
/// that one's features can serve the other. False unless an overload for the pair says so
/// (NGnet: same axes and window, approx/ngnet.h).
template <class A, class B>
bool shares_features(const A&, const B&) {
  return false;
}

/// The features of an approximator at one point: the active (non-negligible) features, their
/// values φ_k(x) and their gradients ∂φ_k/∂x.
struct Features {
  int active = 0;          ///< number of active features
  std::vector<int> index;  ///< feature index k of each active feature
  std::vector<double> b;   ///< φ_k(x) of each active feature
  std::vector<double> db;  ///< ∂φ_k/∂x_d, active-major: db[j * dims + d]
  // Per-axis scratch of grid approximators: window start, length, flat-index offsets, β and
  // dβ/dx per axis.
  std::vector<int> first, length, offset;
  std::vector<double> beta, dbeta;
};

}  // namespace rrl
