#pragma once
/// \file
/// The linear-in-x approximators of the linear-quadratic case (section 4.1): the quadratic value
/// function V(x) = -x'Px (4.2, 4.12) and the linear maps used for the actor and disturber
/// (A_u = v_u'x) and for the linear dynamics model ẋ - B2 w ≈ Â x + B̂1 u (4.5).

#include <Eigen/Core>
#include <stdexcept>

#include "rrl/approx/features.h"

namespace rrl::approx {

/// V(x) = -x'Px (+ c) with P symmetric. Its parameters are the upper triangle of P, row by row
/// (p11, p12, ..., p1n, p22, ...), then c if `with_offset`; the features are φ_ii = -x_i²,
/// φ_ij = -2 x_i x_j (i < j) and φ_c = 1.
///
/// The offset is not in the paper's (4.2) (docs/DEVIATIONS.md#critic_offset). With exploration
/// noise the value of the exploring policy has a state-independent term (the discounted running
/// cost of the noise), which a pure quadratic form can only absorb by distorting P.
class QuadraticForm {
 public:
  explicit QuadraticForm(int dims, bool with_offset = false) : dims_(dims), offset_(with_offset) {
    if (dims < 1) throw std::invalid_argument("QuadraticForm: dimension must be >= 1");
    weights_ = Eigen::MatrixXd::Zero(1, dims * (dims + 1) / 2 + (with_offset ? 1 : 0));
  }
  bool has_offset() const { return offset_; }
  /// The offset c (0 without one).
  double offset() const { return offset_ ? weights_(0, size() - 1) : 0.0; }
  int dims() const { return dims_; }
  int size() const { return static_cast<int>(weights_.cols()); }
  int outputs() const { return 1; }
  Eigen::MatrixXd& weights() { return weights_; }
  const Eigen::MatrixXd& weights() const { return weights_; }

  /// P from the parameters.
  Eigen::MatrixXd P() const {
    Eigen::MatrixXd p(dims_, dims_);
    int k = 0;
    for (int i = 0; i < dims_; ++i)
      for (int j = i; j < dims_; ++j) p(i, j) = p(j, i) = weights_(0, k++);
    return p;
  }
  /// Sets the parameters from a symmetric P.
  void set_P(const Eigen::MatrixXd& p) {
    int k = 0;
    for (int i = 0; i < dims_; ++i)
      for (int j = i; j < dims_; ++j) weights_(0, k++) = p(i, j);
  }

  Features make_features() const {
    Features f;
    f.index.resize(size());
    f.b.resize(size());
    f.db.resize(static_cast<size_t>(size()) * dims_);
    return f;
  }
  void features(const double* x, Features* f, bool = true, int /*keep_axes*/ = 0) const {
    int k = 0;
    for (int i = 0; i < dims_; ++i)
      for (int j = i; j < dims_; ++j, ++k) {
        const double factor = (i == j) ? -1.0 : -2.0;
        f->index[k] = k;
        f->b[k] = factor * x[i] * x[j];
        double* g = &f->db[static_cast<size_t>(k) * dims_];
        for (int d = 0; d < dims_; ++d) g[d] = 0.0;
        g[i] += factor * x[j];
        g[j] += factor * x[i];
      }
    if (offset_) {
      f->index[k] = k;
      f->b[k] = 1.0;
      for (int d = 0; d < dims_; ++d) f->db[static_cast<size_t>(k) * dims_ + d] = 0.0;
      ++k;
    }
    f->active = k;
  }
  double value(const Features& f, int = 0) const {
    double v = 0.0;
    for (int k = 0; k < f.active; ++k) v += weights_(0, k) * f.b[k];
    return v;
  }
  void gradient(const Features& f, double* grad, int = 0) const {
    for (int d = 0; d < dims_; ++d) grad[d] = 0.0;
    for (int k = 0; k < f.active; ++k)
      for (int d = 0; d < dims_; ++d)
        grad[d] += weights_(0, k) * f.db[static_cast<size_t>(k) * dims_ + d];
  }
  template <class T>
  void evaluate(const T* x, T* out) const {
    T v(0.0);
    int k = 0;
    for (int i = 0; i < dims_; ++i)
      for (int j = i; j < dims_; ++j, ++k) {
        const double factor = (i == j) ? -1.0 : -2.0;
        v += weights_(0, k) * (factor * x[i] * x[j]);
      }
    if (offset_) v += weights_(0, k) * 1.0;
    out[0] = v;
  }

 private:
  int dims_;
  bool offset_;
  Eigen::MatrixXd weights_;
};

/// out = W x, W of size outputs × dims: the linear actor/disturber of 4.1 (out = v'x) and the
/// linear model [Â B̂1] of (4.5) over the input (x, u).
class LinearMap {
 public:
  LinearMap(int dims, int outputs) : dims_(dims) {
    if (dims < 1 || outputs < 1) throw std::invalid_argument("LinearMap: sizes must be >= 1");
    weights_ = Eigen::MatrixXd::Zero(outputs, dims);
  }
  int dims() const { return dims_; }
  int size() const { return dims_; }
  int outputs() const { return static_cast<int>(weights_.rows()); }
  Eigen::MatrixXd& weights() { return weights_; }
  const Eigen::MatrixXd& weights() const { return weights_; }

  Features make_features() const {
    Features f;
    f.index.resize(dims_);
    f.b.resize(dims_);
    f.db.assign(static_cast<size_t>(dims_) * dims_, 0.0);
    for (int k = 0; k < dims_; ++k) f.db[static_cast<size_t>(k) * dims_ + k] = 1.0;
    return f;
  }
  void features(const double* x, Features* f, bool = true, int /*keep_axes*/ = 0) const {
    for (int k = 0; k < dims_; ++k) {
      f->index[k] = k;
      f->b[k] = x[k];
    }
    f->active = dims_;
  }
  double value(const Features& f, int o = 0) const {
    double v = 0.0;
    for (int k = 0; k < f.active; ++k) v += weights_(o, k) * f.b[k];
    return v;
  }
  void gradient(const Features&, double* grad, int o = 0) const {
    for (int d = 0; d < dims_; ++d) grad[d] = weights_(o, d);
  }
  template <class T>
  void evaluate(const T* x, T* out) const {
    for (int o = 0; o < outputs(); ++o) {
      T v(0.0);
      for (int k = 0; k < dims_; ++k) v += weights_(o, k) * x[k];
      out[o] = v;
    }
  }

 private:
  int dims_;
  Eigen::MatrixXd weights_;
};

}  // namespace rrl::approx
