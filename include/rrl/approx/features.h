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

#include <stdexcept>
#include <vector>

namespace rrl::approx {

/// Whether two approximators compute the same features at every x (same index and value), so
/// that one's features can serve the other. False unless an overload for the pair says so
/// (NGnet: same axes and window, approx/ngnet.h).
template <class A, class B>
bool shares_features(const A&, const B&) {
  return false;
}

/// The features of an approximator at one point: the active (non-negligible) features, their
/// values φ_k(x) and their gradients ∂φ_k/∂x.
///
/// The gradients come in one of two layouts, which weighted_sums() reads alike:
///  - full (tail == 0): db[j * dims + d] = ∂φ_j/∂x_d;
///  - factored (tail > 0), which a grid approximator may use when the owner sets
///    `factored_gradient`: the active features are j = p * tail + i, φ_j = head_b[p] β_i, and
///    ∂φ_j/∂x_d = db[p * dims + d] β_i for d < dims - 1 and head_b[p] β'_i for the last input,
///    with β_i = beta[tail_at + i] and β'_i = dbeta[tail_at + i]. This stores dims values per head
///    entry instead of per feature (the cart-pole critic: 441 instead of 3969).
struct Features {
  int active = 0;          ///< number of active features
  std::vector<int> index;  ///< feature index k of each active feature
  std::vector<double> b;   ///< φ_k(x) of each active feature
  std::vector<double> db;  ///< ∂φ/∂x in the layout above
  /// Set by the owner: the gradient is read only through weighted_sums(), so the approximator
  /// may store it factored.
  bool factored_gradient = false;
  int tail = 0;                ///< 0: full layout; else the length of the last input's window
  std::vector<double> head_b;  ///< factored layout: φ of the head entries
  int tail_at = 0;  ///< factored layout: where the last input's β, β' start in beta, dbeta
  // Per-axis scratch of grid approximators: window start, length, flat-index offsets, β and
  // dβ/dx per axis.
  std::vector<int> first, length, offset;
  std::vector<double> beta, dbeta;
};

/// Σ_j w_j φ_j, returned, and Σ_j w_j ∂φ_j/∂x into grad[0..dims), with w_j = weight(index[j]),
/// for either gradient layout of f. The products and the order of the sums are those of the full
/// layout in both, so the two layouts give identical results. kDims: dims if known at compile
/// time, else 0.
template <int kDims, class Weight>
double weighted_sums(const Features& f, int dims, const Weight& weight, double* grad) {
  constexpr int kMax = 8;
  const int D = kDims > 0 ? kDims : dims;
  if (kDims == 0 && D > kMax) throw std::logic_error("weighted_sums: at most 8 inputs");
  double g[kDims > 0 ? kDims : kMax];
  for (int d = 0; d < D; ++d) g[d] = 0.0;
  double v = 0.0;
  if (f.tail == 0) {
    for (int j = 0; j < f.active; ++j) {
      const double wk = weight(f.index[j]);
      v += wk * f.b[j];
      const double* db = &f.db[static_cast<size_t>(j) * D];
      for (int d = 0; d < D; ++d) g[d] += wk * db[d];
    }
  } else {
    const int last = D - 1;
    const int heads = f.active / f.tail;
    const double* tail_beta = &f.beta[f.tail_at];
    const double* tail_dbeta = &f.dbeta[f.tail_at];
    int j = 0;
    for (int p = 0; p < heads; ++p) {
      const double* head = &f.db[static_cast<size_t>(p) * D];
      const double hb = f.head_b[p];
      for (int i = 0; i < f.tail; ++i, ++j) {
        const double wk = weight(f.index[j]);
        v += wk * f.b[j];
        for (int d = 0; d < last; ++d) g[d] += wk * (head[d] * tail_beta[i]);
        g[last] += wk * (hb * tail_dbeta[i]);
      }
    }
  }
  for (int d = 0; d < D; ++d) grad[d] = g[d];
  return v;
}

}  // namespace rrl::approx
