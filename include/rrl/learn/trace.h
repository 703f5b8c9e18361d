#pragma once
/// \file
/// The TD critic's eligibility trace and weight update (3.9, 3.10) in time proportional to the
/// number of active features per step, instead of the number of weights.
///
/// Euler steps of (3.10) and (3.9) with λ = 1 - Δt/κ and c_r = Δt η δ_r:
///   e_r = λ e_{r-1} + Δt φ_r,    v_r = v_{r-1} + c_r e_r.
/// Every weight with a non-zero trace changes every step, so done literally this is O(K) per
/// step (21,609 weights for the cart-pole). Within an epoch that starts with trace e0 and
/// weights v0 (steps r = 0, 1, ...), unrolling the recursions gives
///   e_r = λ^r Ã_r,   v_r = v0 + S_r Ã_r - B_r,   with
///   Ã_r = λ e0 + Σ_{j≤r} Δt λ^{-j} φ_j,   S_r = Σ_{i≤r} c_i λ^i,   B_r = Σ_{j≤r} Δt λ^{-j} S_{j-1}
///   φ_j,
/// so a step touches Ã and B at the active features only and updates one scalar S. (Check:
/// v_r - v_{r-1} = (S_r - S_{r-1}) Ã_r = c_r λ^r Ã_r = c_r e_r.) Before λ^{-r} grows large the
/// epoch is folded into v0 and e0 (one O(K) pass); the folded weights equal the literal update's
/// to rounding (tests/learn/trace_test.cc).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rrl/approx/features.h"

namespace rrl::learn {

class LazyTdTrace {
 public:
  /// A trace for `size` weights with per-step decay λ = 1 - dt/κ (0 < λ < 1) and step dt.
  /// Throws std::invalid_argument unless 0 < λ < 1, dt > 0 and size >= 0.
  LazyTdTrace(int size, double decay, double dt) : decay_(decay), dt_(dt) {
    if (!(decay > 0.0 && decay < 1.0) || !(dt > 0.0 && std::isfinite(dt)) || size < 0)
      throw std::invalid_argument("LazyTdTrace: needs 0 < decay < 1, finite dt > 0, size >= 0");
    a_ = Eigen::VectorXd::Zero(size);
    b_ = Eigen::VectorXd::Zero(size);
    // Fold before λ^{-r} exceeds 1e4: keeps S Ã - B free of cancellation beyond ~1e-12. The
    // clamp is done in double: for λ near 1 the quotient exceeds every int.
    epoch_ = static_cast<int>(std::clamp(std::log(1e4) / -std::log(decay), 1.0, 1024.0));
  }

  /// Zero trace (start of a trial). `weights` must already hold every earlier update (fold()).
  void reset() {
    a_.setZero();
    b_.setZero();
    s_ = 0.0;
    r_ = 0;
    power_ = 1.0;
  }

  /// Whether steps since the last fold() or reset() are still outside the weights.
  bool pending() const { return r_ != 0; }

  /// The effective weight i given the folded weights `w` (row 0 of the critic's weights).
  double weight(const Eigen::MatrixXd& w, int i) const { return w(0, i) + s_ * a_[i] - b_[i]; }

  /// The effective weight i given the folded weights as a contiguous row.
  double weight_of(const double* folded, int i) const { return folded[i] + s_ * a_[i] - b_[i]; }

  /// Σ_j (effective weight of feature j) · values[j] over the active features of `f`, with
  /// `folded` the critic's weights as stored (a 1 × K row, contiguous) and `values` either
  /// f.b or one column of ∂φ/∂x (stride `stride`).
  double dot(const double* folded, const approx::Features& f, const double* values,
             int stride) const {
    const double* a = a_.data();
    const double* b = b_.data();
    double v = 0.0;
    for (int j = 0; j < f.active; ++j) {
      const int i = f.index[j];
      v += (folded[i] + s_ * a[i] - b[i]) * values[static_cast<size_t>(j) * stride];
    }
    return v;
  }

  /// One step: e ← λe + Δt φ, then v ← v + c e with c = Δt η δ.
  void step(const approx::Features& phi, double c, Eigen::MatrixXd& w) {
    const double inv_power = 1.0 / power_;  // λ^{-r}
    for (int j = 0; j < phi.active; ++j) {
      const double add = dt_ * inv_power * phi.b[j];
      a_[phi.index[j]] += add;
      b_[phi.index[j]] += s_ * add;
    }
    s_ += c * power_;
    power_ *= decay_;
    if (++r_ == epoch_) fold(w);
  }

  /// Folds the epoch into the weights: afterwards w holds v and the trace restarts from e.
  void fold(Eigen::MatrixXd& w) {
    if (r_ == 0) return;
    // e = λ^{r-1} Ã; the next epoch starts from Ã = λ e = λ^r Ã = power_ Ã.
    w.row(0) += (s_ * a_ - b_).transpose();
    a_ *= power_;
    b_.setZero();
    s_ = 0.0;
    r_ = 0;
    power_ = 1.0;
  }

 private:
  double decay_, dt_;
  int epoch_ = 64;
  Eigen::VectorXd a_, b_;
  double s_ = 0.0;
  double power_ = 1.0;  // λ^r
  int r_ = 0;
};

}  // namespace rrl::learn
