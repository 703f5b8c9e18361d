#pragma once
/// \file
/// The plant concept, and the fixed-size Eigen types that go with it.
///
/// A plant is a struct with
///   - `static constexpr int kStates, kControls, kDisturbances;` (n, m, l of eq. 2.2);
///   - `static constexpr const char* kName;` (used in files and error messages);
///   - `static std::array<bool, kStates> periodic();` the state dimensions that are angles with
///     period 2π (the function approximators wrap them; the dynamics do not);
///   - `static std::array<const char*, kStates> state_names();`
///   - `static auto parameters();` a `std::array<rrl::plant::Parameter<Plant>, N>` (parameters.h)
///   naming
///     its `double` members with units and bounds, so that `rrl::plant::set_parameter` and
///     `rrl::plant::validate_parameters` work on it;
///   - the flow of eq. 2.2/3.1, written once for any scalar type T (double or ceres::Jet):
///       `template <class T> void operator()(const T* x, const T* u, const T* w, T* xdot) const;`
///
/// The paper's learners assume the flow is input-affine in u and w (section 3.2).
///
/// Rules for the flow, so that the double and Jet evaluations agree to the last bit:
///   - constants are doubles that meet a T through `*`, `+`, `-`; never write `T / T` or
///     `T / double`: ceres::Jet divides by multiplying with the reciprocal, double does not.
///     Multiply by `rrl::plant::reciprocal(y)` (below) or by a precomputed double reciprocal
///     instead.
///   - every comparison (sign, clip) sees only the value of a Jet: comment each one.

#include <Eigen/Core>

namespace rrl::plant {

/// 1/y written so that double and ceres::Jet round identically (see the rules above).
template <class T>
inline T reciprocal(const T& y) {
  return T(1.0) / y;
}

template <class Plant>
using StateOf = Eigen::Matrix<double, Plant::kStates, 1>;
template <class Plant>
using ControlOf = Eigen::Matrix<double, Plant::kControls, 1>;
template <class Plant>
using DisturbanceOf = Eigen::Matrix<double, Plant::kDisturbances, 1>;

/// The flow evaluated on double Eigen vectors.
template <class Plant>
StateOf<Plant> flow(const Plant& plant, const StateOf<Plant>& x, const ControlOf<Plant>& u,
                    const DisturbanceOf<Plant>& w) {
  StateOf<Plant> xdot;
  plant(x.data(), u.data(), w.data(), xdot.data());
  return xdot;
}

}  // namespace rrl::plant
