#pragma once
/// \file
/// The plant concept of plant/plant.h, checked: `static_assert(rrl::plant::check_plant<P>())`
/// stops a compilation at the first member P lacks or has with the wrong type, with one message
/// that names it. The problem check (problem/concept.h), and so the learners, call it; the
/// Jacobians call the part they need, check_flow.

#include <ceres/jet.h>

#include <array>
#include <type_traits>
#include <utility>

#include "rrl/detect.h"

namespace rrl::plant {

namespace concept_ops {
template <class P>
using States = decltype(P::kStates);
template <class P>
using Controls = decltype(P::kControls);
template <class P>
using Disturbances = decltype(P::kDisturbances);
template <class P>
using Name = decltype(P::kName);
template <class P>
using Periodic = decltype(P::periodic());
template <class P>
using StateNames = decltype(P::state_names());
template <class P>
using Parameters = decltype(P::parameters());
template <class P, class T>
using Flow = decltype(std::declval<const P&>()(std::declval<const T*>(), std::declval<const T*>(),
                                               std::declval<const T*>(), std::declval<T*>()));
template <class P>
using DoubleFlow = Flow<P, double>;
template <class P>
using JetFlow = Flow<P, ceres::Jet<double, 2>>;
}  // namespace concept_ops

template <class>
inline constexpr bool kConceptFailed = false;

/// True for a flow of the concept (the sizes and the templated operator(), all that the
/// Jacobians need: plant/jacobian.h); otherwise a static_assert names what is missing.
template <class P>
constexpr bool check_flow() {
  using namespace concept_ops;
  if constexpr (!detected_as<const int, States, P> || !detected_as<const int, Controls, P> ||
                !detected_as<const int, Disturbances, P>) {
    static_assert(kConceptFailed<P>,
                  "rrl plant concept (rrl/plant/plant.h): the plant needs `static constexpr int "
                  "kStates, kControls, kDisturbances;`");
    return false;
  } else if constexpr (!(P::kStates >= 1 && P::kControls >= 1 && P::kDisturbances >= 0)) {
    static_assert(kConceptFailed<P>,
                  "rrl plant concept (rrl/plant/plant.h): kStates and kControls must be >= 1, "
                  "kDisturbances >= 0");
    return false;
  } else if constexpr (!detected<DoubleFlow, P> || !detected<JetFlow, P>) {
    static_assert(kConceptFailed<P>,
                  "rrl plant concept (rrl/plant/plant.h): the flow must be `template <class T> "
                  "void operator()(const T* x, const T* u, const T* w, T* xdot) const;` for "
                  "T = double and ceres::Jet");
    return false;
  } else {
    return true;
  }
}

/// True for a plant of the concept (what the learners and the programs take); otherwise a
/// static_assert names the first member missing or wrong (plant/plant.h lists them).
template <class P>
constexpr bool check_plant() {
  using namespace concept_ops;
  if constexpr (!check_flow<P>()) {
    return false;  // check_flow has said what
  } else if constexpr (!std::is_convertible_v<detected_t<Name, P>, const char*>) {
    static_assert(kConceptFailed<P>,
                  "rrl plant concept (rrl/plant/plant.h): the plant needs `static constexpr const "
                  "char* kName;`");
    return false;
  } else if constexpr (!detected_as<std::array<bool, P::kStates>, Periodic, P>) {
    static_assert(kConceptFailed<P>,
                  "rrl plant concept (rrl/plant/plant.h): `static std::array<bool, kStates> "
                  "periodic();` is missing or not of kStates entries");
    return false;
  } else if constexpr (!detected_as<std::array<const char*, P::kStates>, StateNames, P>) {
    static_assert(kConceptFailed<P>,
                  "rrl plant concept (rrl/plant/plant.h): `static std::array<const char*, "
                  "kStates> state_names();` is missing or not of kStates entries");
    return false;
  } else if constexpr (!detected<Parameters, P>) {
    static_assert(kConceptFailed<P>,
                  "rrl plant concept (rrl/plant/plant.h): the plant needs `static auto "
                  "parameters();` (an array of rrl::plant::Parameter<Plant>, parameters.h)");
    return false;
  } else {
    return true;
  }
}

}  // namespace rrl::plant
