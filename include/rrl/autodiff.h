#pragma once
/// \file
/// The one Jacobian mechanism of rrl: forward-mode automatic differentiation with ceres::Jet over
/// any functor written for a generic scalar type,
///   `template <class T> void operator()(const T* in, T* out) const;`  (in ∈ R^N, out ∈ R^M).
/// Derivatives are exact to rounding; there is no step size to tune.

#include <ceres/jet.h>

#include <Eigen/Core>

namespace rrl {

/// Evaluates `f` at `in` and its M×N Jacobian ∂out/∂in through Jets.
/// `value` may be nullptr.
template <int N, int M, class F>
void evaluate_jacobian(const F& f, const double* in, double* value,
                       Eigen::Matrix<double, M, N>* jacobian) {
  using J = ceres::Jet<double, N>;
  J jin[N];
  J jout[M];
  for (int i = 0; i < N; ++i) jin[i] = J(in[i], i);
  f(static_cast<const J*>(jin), static_cast<J*>(jout));
  for (int r = 0; r < M; ++r) {
    if (value) value[r] = jout[r].a;
    jacobian->row(r) = jout[r].v.transpose();
  }
}

}  // namespace rrl
