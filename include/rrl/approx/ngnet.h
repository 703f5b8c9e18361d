#pragma once
/// \file
/// The normalized Gaussian network of appendix D, on a grid of centres, for any input dimension
/// and any number of outputs.
///
///   out(x) = Σ_k W_k b_k(x),  b_k(x) = a_k(x) / Σ_l a_l(x),  a_k(x) = exp(-‖s_k ∘ (x - c_k)‖²)
///                                                                         (D.1, D.2, also 4.1)
///
/// Centres lie on a grid over a box, one Axis per input dimension; every basis has the size
/// s_k = 1/σ_d on axis d, σ_d its grid spacing (docs/DEVIATIONS.md#basis-widths). As the grid is
/// regular and s_k diagonal, a_k is a product of per-axis factors, as is the normaliser, hence
///
///   b_k(x) = Π_d β_{d,i_d(k)}(x_d),   β_{d,i}(x_d) = α_{d,i}(x_d) / Σ_j α_{d,j}(x_d)
///
/// with α_{d,i}(x_d) = exp(-((x_d - c_{d,i})/σ_d)²): the "outer product of the activation vectors
/// for individual input variables" of appendix D, exactly, not as an approximation.
///
/// Periodic axes (angles) place `count` centres over one period [lo, hi) and measure x_d - c
/// modulo the period (the nearest image), so the network is periodic in x_d. A wrapped axis is
/// a plain grid over [lo, hi] fed x_d less whole periods, in [lo, hi) (Axis::input).
///
/// Truncation (docs/DEVIATIONS.md#window_radius): α decays like exp(-(distance/σ)²). With
/// `window_radius` r > 0 only the 2r + 1 centres nearest to x_d on each axis are evaluated (all
/// when the axis has fewer); the neglected factors are below exp(-(r + 1/2)²) relative to the
/// nearest one (r = 4: 1.6e-9). window_radius = 0 evaluates every basis (the exact network).

#include <ceres/jet.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "rrl/approx/axis.h"
#include "rrl/approx/features.h"

namespace rrl::approx {

/// Normalized Gaussian network with grid centres (appendix D).
class NGnet {
 public:
  static constexpr int kDense = 0;

  NGnet() = default;
  /// A network over `axes` with `outputs` outputs, weights zero.
  NGnet(std::vector<Axis> axes, int outputs = 1, int window_radius = kDense)
      : axes_(std::move(axes)), outputs_(outputs), radius_(window_radius) {
    if (axes_.empty()) throw std::invalid_argument("NGnet: needs at least one axis");
    if (outputs_ < 1) throw std::invalid_argument("NGnet: needs at least one output");
    if (radius_ < 0) throw std::invalid_argument("NGnet: window radius must be >= 0");
    if (static_cast<int>(axes_.size()) > kMaxDims)
      throw std::invalid_argument("NGnet: at most " + std::to_string(kMaxDims) +
                                  " input dimensions");
    size_ = 1;
    max_window_ = 0;
    stride_.assign(axes_.size(), 1);
    geometry_.resize(axes_.size());
    for (int d = static_cast<int>(axes_.size()) - 1; d >= 0; --d) {
      axes_[d].validate();
      const Axis& ax = axes_[d];
      Geometry g;
      g.center0 = ax.center(0);
      g.sigma = ax.spacing();
      g.inv_sigma = 1.0 / g.sigma;
      g.period = ax.hi - ax.lo;
      g.inv_period = 1.0 / g.period;
      g.inv_count = 1.0 / ax.count;
      g.len = window_length(d);
      g.image_shift = 0.5 - (g.len - 1) / (2.0 * ax.count);
      geometry_[d] = g;
      stride_[d] = size_;
      size_ *= axes_[d].count;
      max_window_ = std::max(max_window_, g.len);
    }
    weights_ = Eigen::MatrixXd::Zero(outputs_, size_);
  }

  int dims() const { return static_cast<int>(axes_.size()); }
  int size() const { return size_; }  ///< number of bases K
  int outputs() const { return outputs_; }
  int window_radius() const { return radius_; }
  const std::vector<Axis>& axes() const { return axes_; }

  /// Weights, outputs × K; column k holds W_k of (D.1).
  Eigen::MatrixXd& weights() { return weights_; }
  const Eigen::MatrixXd& weights() const { return weights_; }

  /// Storage for features() sized for this network.
  Features make_features() const {
    Features f;
    int most = 1;
    for (int d = 0; d < dims(); ++d) most *= window_length(d);
    f.index.resize(most);
    f.b.resize(most);
    f.db.resize(static_cast<size_t>(most) * dims());
    f.head_b.resize(most / window_length(dims() - 1));
    f.first.resize(dims());
    f.length.resize(dims());
    f.beta.resize(static_cast<size_t>(dims()) * max_window_);
    f.offset.resize(static_cast<size_t>(dims()) * max_window_);
    f.dbeta.resize(static_cast<size_t>(dims()) * max_window_);
    return f;
  }

  /// The double fast path: b_k(x) and ∂b_k/∂x of every basis in the window. No allocation.
  /// `with_gradient = false` skips ∂b/∂x (f->db is left as it was): the model update needs
  /// only the values. With f->factored_gradient (and two or more inputs) ∂b/∂x is stored in the
  /// factored layout of Features, the last axis's factor kept apart. `keep_axes` = a > 0 reuses the
  /// per-axis activations of axes 0..a-1 that f holds from the previous call, which must have been
  /// at a point with the same x_0..x_{a-1}: the dynamics model evaluates (x, 0) for its input gain
  /// and then (x, u) to learn, and only the control axes differ.
  void features(const double* x, Features* f, bool with_gradient = true, int keep_axes = 0) const {
    const int D = dims();
    for (int d = keep_axes; d < D; ++d) {
      double dsum = 0.0;
      double* beta = &f->beta[static_cast<size_t>(d) * max_window_];
      double* dbeta = &f->dbeta[static_cast<size_t>(d) * max_window_];
      const int len = axis_activations(d, x[d], beta, &f->first[d], dbeta, &dsum);
      f->length[d] = len;
      // β' = (α' - β Σα') / Σα, with beta holding β and dbeta holding α'/Σα on return.
      for (int j = 0; j < len; ++j) dbeta[j] -= beta[j] * dsum;
      int* offset = &f->offset[static_cast<size_t>(d) * max_window_];
      for (int j = 0; j < len; ++j) offset[j] = wrap_index(d, f->first[d] + j) * stride_[d];
    }
    const Gradient g = !with_gradient                     ? Gradient::kNone
                       : (f->factored_gradient && D >= 2) ? Gradient::kFactored
                                                          : Gradient::kFull;
    switch (D) {  // the expansion with the dimension known at compile time, when it is small
      case 1:
        expand<1>(f, g);
        break;
      case 2:
        expand<2>(f, g);
        break;
      case 3:
        expand<3>(f, g);
        break;
      case 4:
        expand<4>(f, g);
        break;
      case 5:
        expand<5>(f, g);
        break;
      default:
        expand<0>(f, g);
    }
    f->tail = g == Gradient::kFactored ? f->length[D - 1] : 0;
    f->tail_at = (D - 1) * max_window_;
  }

  /// Output o at the point whose features are `f`. Same arithmetic, in the same order, as
  /// evaluate<double>(), so the two agree exactly.
  double value(const Features& f, int o = 0) const {
    double v = 0.0;
    for (int j = 0; j < f.active; ++j) v += weights_(o, f.index[j]) * f.b[j];
    return v;
  }

  /// ∂out_o/∂x at the point whose features are `f`, into grad[0..dims).
  void gradient(const Features& f, double* grad, int o = 0) const {
    weighted_sums<0>(
        f, dims(), [&](int k) { return weights_(o, k); }, grad);
  }

  /// The network for any scalar type (double or ceres::Jet): out[o] = Σ_k W_ok b_k(x).
  /// Use it with rrl::evaluate_jacobian for exact derivatives with respect to the inputs.
  template <class T>
  void evaluate(const T* x, T* out) const {
    const int D = dims();
    // Per-axis activations on the stack when they fit (the input-gain path runs every step and
    // must not allocate), on the heap for very wide dense grids.
    constexpr int kStack = 64;
    const size_t needed = static_cast<size_t>(D) * max_window_;
    T stack_beta[kStack];
    std::vector<T> heap_beta(needed > kStack ? needed : 0);
    T* beta = needed > kStack ? heap_beta.data() : stack_beta;
    int first[kMaxDims], length[kMaxDims];
    for (int d = 0; d < D; ++d)
      length[d] = axis_activations(d, x[d], &beta[static_cast<size_t>(d) * max_window_], &first[d],
                                   static_cast<T*>(nullptr), static_cast<T*>(nullptr));
    for (int o = 0; o < outputs_; ++o) out[o] = T(0.0);
    const int last = D - 1;
    const T* beta_last = &beta[static_cast<size_t>(last) * max_window_];
    int counter[kMaxDims] = {0};
    while (true) {
      T prefix(1.0);
      int base = 0;
      for (int d = 0; d < last; ++d) {
        prefix = prefix * beta[static_cast<size_t>(d) * max_window_ + counter[d]];
        base += wrap_index(d, first[d] + counter[d]) * stride_[d];
      }
      for (int j = 0; j < length[last]; ++j) {
        const T b = prefix * beta_last[j];
        const int flat = base + wrap_index(last, first[last] + j) * stride_[last];
        for (int o = 0; o < outputs_; ++o) out[o] += weights_(o, flat) * b;
      }
      int d = last - 1;
      while (d >= 0 && ++counter[d] == length[d]) counter[d--] = 0;
      if (d < 0) break;
    }
  }

  /// Convenience: output 0 at x (double).
  double operator()(const double* x) const {
    double out[kMaxOutputs];
    if (outputs_ > kMaxOutputs) throw std::logic_error("NGnet: too many outputs for operator()");
    evaluate(x, out);
    return out[0];
  }

  static constexpr int kMaxDims = 8;
  static constexpr int kMaxOutputs = 16;

 private:
  // b_k = (((β_0 β_1) β_2) ...) β_{D-1} over the window, built as the Kronecker product of the
  // per-axis windows, axis by axis (the first axis slowest, as in evaluate(), and with the same
  // association of the products, so that value() equals evaluate<double>() exactly). Each level
  // expands the previous one in place, from the back, so no scratch storage is needed; the
  // gradient ∂b_k/∂x_e = (β_0 ... β'_e ... ) β_{D-1} is carried along the same way. kD is the
  // dimension when known at compile time, 0 otherwise.
  // kFactored: the gradient of every axis but the last, whose expansion then carries the values
  // only (the factored layout of Features).
  enum class Gradient { kNone, kFull, kFactored };
  template <int kD>
  void expand(Features* f, Gradient g) const {
    if (g == Gradient::kFull)
      expand_axes<kD, true, false>(f);
    else if (g == Gradient::kFactored)
      expand_axes<kD, true, true>(f);
    else
      expand_axes<kD, false, false>(f);
  }
  template <int kD, bool kGradient, bool kFactored>
  void expand_axes(Features* f) const {
    const int D = kD > 0 ? kD : dims();
    int count = f->length[0];
    for (int i = 0; i < count; ++i) {
      f->index[i] = f->offset[i];
      f->b[i] = f->beta[i];
      if (kGradient) f->db[static_cast<size_t>(i) * D] = f->dbeta[i];
    }
    constexpr int kEnd = kFactored ? kD - 1 : kD;  // the levels expanded with kGradient
    if constexpr (kD > 0) {
      count = expand_levels<kD, kGradient, 1, kEnd>(f, count);
    } else {
      for (int d = 1; d < (kFactored ? D - 1 : D); ++d)
        count = expand_level<0, kGradient, 0>(f, d, count);
    }
    if constexpr (kFactored) {
      std::copy(f->b.begin(), f->b.begin() + count, f->head_b.begin());
      count = expand_level<kD, false, (kD > 0 ? kD - 1 : 0)>(f, D - 1, count);
    }
    f->active = count;
  }
  template <int kD, bool kGradient, int kLevel, int kEnd>
  int expand_levels(Features* f, int count) const {
    if constexpr (kLevel < kEnd) {
      count = expand_level<kD, kGradient, kLevel>(f, kLevel, count);
      return expand_levels<kD, kGradient, kLevel + 1, kEnd>(f, count);
    } else {
      return count;
    }
  }
  // Expands the first `count` entries by axis d (= kLevel when kLevel > 0); returns the count.
  template <int kD, bool kGradient, int kLevel>
  int expand_level(Features* f, int level, int count) const {
    const int D = kD > 0 ? kD : dims();
    const int d = kLevel > 0 ? kLevel : level;
    const size_t w = static_cast<size_t>(max_window_);
    int* index = f->index.data();
    double* b = f->b.data();
    double* db = f->db.data();
    const int len = f->length[d];
    const double* beta = &f->beta[d * w];
    const double* dbeta = &f->dbeta[d * w];
    const int* offset = &f->offset[d * w];
    for (int j = count - 1; j >= 0; --j) {
      const int base = index[j];
      const double p = b[j];
      double g[kD > 0 ? kD : kMaxDims];
      if (kGradient)
        for (int e = 0; e < d; ++e) g[e] = db[static_cast<size_t>(j) * D + e];
      for (int i = len - 1; i >= 0; --i) {
        const size_t at = static_cast<size_t>(j) * len + i;
        index[at] = base + offset[i];
        b[at] = p * beta[i];
        if (kGradient) {
          double* out = &db[at * D];
          for (int e = 0; e < d; ++e) out[e] = g[e] * beta[i];
          out[d] = p * dbeta[i];
        }
      }
    }
    return count * len;
  }

  // Number of centres evaluated on axis d.
  int window_length(int d) const {
    const int c = axes_[d].count;
    return (radius_ == kDense || radius_ >= (c - 1) / 2) ? c : 2 * radius_ + 1;  // no overflow
  }
  // Centre index i of axis d wrapped into [0, count) on a periodic axis. Window indices lie in
  // [-count, 2 count): first ∈ [-count/2, count) and a window is at most count long.
  int wrap_index(int d, int i) const {
    if (!axes_[d].periodic) return i;
    const int c = axes_[d].count;
    return i < 0 ? i + c : (i >= c ? i - c : i);
  }

  // Normalised per-axis activations β of the window on axis d at x_d (written to beta), the
  // window's first centre index (may be negative or past the end on a periodic axis: wrap it),
  // and, when dalpha is non-null, α'/Σα into dalpha and Σα'/Σα into *dsum. Returns the length.
  template <class T>
  int axis_activations(int d, const T& x_in, T* beta, int* first, T* dalpha, T* dsum) const {
    const int len = geometry_[d].len;
    const T x = axes_[d].input(x_in);
    *first = window_start(d, scalar_value(x));
    const T z0 = window_distance(d, x, *first);
    unnormalised_activations(z0, len, beta);
    normalise(z0, len, geometry_[d].inv_sigma, beta, dalpha, dsum);
    return len;
  }

  // The first centre of axis d's window at x_d. Window placement compares values only
  // (piecewise-constant in x: no derivative). A dense periodic axis is centred on the nearest
  // centre too, so that on every axis the window's distances are consecutive: z_j = z_0 - j (in
  // units of σ). The grid position is reduced (periodic) or clamped (otherwise) in double before
  // the cast, so that a huge x cannot overflow the int.
  int window_start(int d, double x) const {
    const Axis& ax = axes_[d];
    const Geometry& geo = geometry_[d];  // the axis's constants, divisions done once
    double position = std::floor((x - ax.lo) * geo.inv_sigma + 0.5);
    if (ax.periodic)
      position = std::clamp(position - ax.count * std::floor(position * geo.inv_count), 0.0,
                            ax.count - 1.0);  // [0, count), also when rounding is coarse
    else
      position = std::clamp(position, -1.0, static_cast<double>(ax.count));
    const int nearest = static_cast<int>(position);
    if (geo.len < ax.count) {
      const int start = nearest - radius_;
      return ax.periodic ? start : std::clamp(start, 0, ax.count - geo.len);
    }
    return ax.periodic ? nearest - ax.count / 2 : 0;
  }

  // z_0 = (x - c_start)/σ, the distance (in σ) from the window's first centre, for a periodic
  // axis to the nearest image, clamped to ±1e6 spacings.
  template <class T>
  T window_distance(int d, const T& x, int start) const {
    const Geometry& geo = geometry_[d];
    T diff0 = x - (geo.center0 + wrap_index(d, start) * geo.sigma);
    if (axes_[d].periodic) {
      // Nearest image of x - c: subtract whole periods (value-only comparison; the shift is a
      // constant, so the derivative is 1 everywhere but at the antipode, where α ≈ 0).
      // The window runs from diff0 down to diff0 - (len - 1)σ: centre that run on 0.
      diff0 =
          diff0 - geo.period * std::floor(scalar_value(diff0) * geo.inv_period + geo.image_shift);
    }
    T z0 = diff0 * geo.inv_sigma;
    // More than 1e6 spacings from the window β is one-hot to double precision and its derivative
    // 0; clamping there keeps z² finite for any finite x (it overflows beyond |z| ≈ 1e154).
    constexpr double kFar = 1e6;
    if (!(std::abs(scalar_value(z0)) <= kFar)) z0 = T(std::copysign(kFar, scalar_value(z0)));
    return z0;
  }

  // α_j for j < len, scaled so that the nearest is 1. β is unchanged when every α on the axis is
  // multiplied by one constant: scale them by exp(z_near²), z_near the distance (in σ) to the
  // nearest centre, so that nothing underflows far outside the box (exp(-z²) is 0 in double
  // beyond z ≈ 27). The constant is a double: it carries no derivative, and needs none.
  // α_j = exp(z_near² - z_j²) by recurrences that start at the nearest centre n, where
  // α_n = exp(0) = 1 (for Jets it carries the derivative, so there it is computed):
  // forward α_{j+1} = α_j ρ_j with ρ_j = exp(2 z_j - 1), ρ_{j+1} = ρ_j e^{-2}, and backward
  // α_{j-1} = α_j ρ'_j with ρ'_j = exp(-2 z_j - 1), ρ'_{j-1} = ρ'_j e^{-2}. Every ratio is at
  // most 1 (forward only runs when z_n <= 1/2, backward when z_n >= -1/2), so nothing
  // overflows for any x, and one exponential per axis serves the whole window: when both
  // directions run, |z_n| <= 1/2 and ρ'_n = e^{-2} / ρ_n.
  template <class T>
  static void unnormalised_activations(const T& z0, int len, T* alpha) {
    const double near = std::clamp(std::floor(scalar_value(z0) + 0.5), 0.0, len - 1.0);
    const double z_near2 = (scalar_value(z0) - near) * (scalar_value(z0) - near);
    constexpr double kExpMinus2 = 0.1353352832366127;  // e^{-2}
    const int n_near = static_cast<int>(near);
    const T zn = z0 - near;
    T a_near;
    if constexpr (std::is_same_v<T, double>)
      a_near = 1.0;  // = exp(z_near2 - zn * zn) exactly: the two are the same double
    else
      a_near = exp(z_near2 - zn * zn);
    alpha[n_near] = a_near;
    const bool forward = n_near < len - 1;
    const bool backward = n_near > 0;
    T rho = forward ? exp(2.0 * zn - 1.0) : T(0.0);
    T rho_back =
        backward ? (forward ? kExpMinus2 * reciprocal_of(rho) : exp(-2.0 * zn - 1.0)) : T(0.0);
    T a = a_near;
    for (int j = n_near + 1; j < len; ++j) {
      a = a * rho;
      rho = rho * kExpMinus2;
      alpha[j] = a;
    }
    a = a_near;
    for (int j = n_near - 1; j >= 0; --j) {
      a = a * rho_back;
      rho_back = rho_back * kExpMinus2;
      alpha[j] = a;
    }
  }

  // β_j = α_j / Σα in place, and when dalpha is non-null α'_j/Σα into dalpha and Σα'/Σα into
  // *dsum, with α'_j = -2 (z_j/σ) α_j.
  template <class T>
  static void normalise(const T& z0, int len, double inv_sigma, T* beta, T* dalpha, T* dsum) {
    T sum(0.0);
    T dsum_raw(0.0);
    for (int j = 0; j < len; ++j) {
      sum = sum + beta[j];
      if (dalpha) {
        dalpha[j] = (-2.0 * inv_sigma) * (z0 - static_cast<double>(j)) * beta[j];  // dα/dx
        dsum_raw = dsum_raw + dalpha[j];
      }
    }
    const T inv_sum = reciprocal_of(sum);
    for (int j = 0; j < len; ++j) beta[j] = beta[j] * inv_sum;
    if (dalpha) {
      for (int j = 0; j < len; ++j) dalpha[j] = dalpha[j] * inv_sum;
      *dsum = dsum_raw * inv_sum;
    }
  }
  template <class T>
  static T reciprocal_of(const T& y) {
    return T(1.0) / y;
  }
  static double exp(double v) { return std::exp(v); }
  template <typename T, int N>
  static ceres::Jet<T, N> exp(const ceres::Jet<T, N>& v) {
    return ceres::exp(v);
  }

  std::vector<Axis> axes_;
  // Per-axis constants of axis_activations.
  struct Geometry {
    double center0, sigma, inv_sigma, period, inv_period, inv_count, image_shift;
    int len;
  };
  std::vector<Geometry> geometry_;
  std::vector<int> stride_;
  int outputs_ = 1;
  int radius_ = kDense;
  int size_ = 0;
  int max_window_ = 0;
  Eigen::MatrixXd weights_;
};

/// Two networks with the same axes and window compute the same features.
inline bool shares_features(const NGnet& a, const NGnet& b) {
  if (a.window_radius() != b.window_radius() || a.dims() != b.dims()) return false;
  for (int d = 0; d < a.dims(); ++d) {
    const Axis &p = a.axes()[d], &q = b.axes()[d];
    if (p.lo != q.lo || p.hi != q.hi || p.count != q.count || p.periodic != q.periodic ||
        p.wrap != q.wrap)
      return false;
  }
  return true;
}

}  // namespace rrl::approx
