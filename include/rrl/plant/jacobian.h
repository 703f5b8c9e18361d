#pragma once
/// \file
/// The plant Jacobian adapter: ∂f/∂x, ∂f/∂u (the input gain of eqs. 3.16-3.21) and ∂f/∂w (the
/// disturbance gain) of any plant at (x, u, w), through ceres::Jet (autodiff.h).

#include "rrl/autodiff.h"
#include "rrl/plant/concept.h"
#include "rrl/plant/plant.h"

namespace rrl::plant {

/// The flow and its three Jacobians at one point.
template <class Plant>
struct PlantJacobians {
  static_assert(check_flow<Plant>());  // one message naming what the plant lacks
  static constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;
  Eigen::Matrix<double, n, 1> f;     ///< f(x, u, w)
  Eigen::Matrix<double, n, n> dfdx;  ///< ∂f/∂x
  Eigen::Matrix<double, n, m> dfdu;  ///< ∂f/∂u, the input gain
  Eigen::Matrix<double, n, l> dfdw;  ///< ∂f/∂w, the disturbance gain
};

namespace internal {
// The plant seen as one map (x, u, w) -> xdot, for evaluate_jacobian.
template <class Plant>
struct StackedFlow {
  const Plant& plant;
  template <class T>
  void operator()(const T* in, T* out) const {
    plant(in, in + Plant::kStates, in + Plant::kStates + Plant::kControls, out);
  }
};
}  // namespace internal

/// f and its Jacobians with respect to x, u and w at (x, u, w).
template <class Plant>
PlantJacobians<Plant> plant_jacobians(const Plant& plant, const StateOf<Plant>& x,
                                      const ControlOf<Plant>& u, const DisturbanceOf<Plant>& w) {
  constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;
  Eigen::Matrix<double, n + m + l, 1> in;
  in << x, u, w;
  Eigen::Matrix<double, n, n + m + l> jac;
  PlantJacobians<Plant> out;
  evaluate_jacobian<n + m + l, n>(internal::StackedFlow<Plant>{plant}, in.data(), out.f.data(),
                                  &jac);
  out.dfdx = jac.template leftCols<n>();
  out.dfdu = jac.template middleCols<m>(n);
  out.dfdw = jac.template rightCols<l>();
  return out;
}

}  // namespace rrl::plant
