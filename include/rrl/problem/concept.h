#pragma once
/// \file
/// The problem concept of problem/problem.h, checked in two parts, each called where it is
/// needed, so that a problem need only have what its use asks for:
///   - check_problem<T>(): what learning needs (the learners: learn/learner.h);
///   - check_swing_up<T>(): what greedy tests from rest need besides (evaluate, the robustness
///     searches: search/robustness.h, and the programs of rrl/cli).
/// Each stops a compilation at the first member missing or of the wrong type, with one message
/// that names it. States are `rrl::plant::StateOf<Plant>` exactly: a copied `Eigen::Vector2d`
/// in a three-state problem is named here instead of deep inside Eigen.

#include <array>
#include <type_traits>
#include <utility>

#include "rrl/detect.h"
#include "rrl/plant/concept.h"
#include "rrl/plant/plant.h"
#include "rrl/random.h"

namespace rrl::problem {

namespace concept_ops {
template <class T>
using PlantType = typename T::Plant;
template <class T>
using PlantMember = decltype(std::declval<T&>().plant);
template <class T>
using Name = decltype(T::kName);
template <class T>
using State = plant::StateOf<typename T::Plant>;
template <class T>
using StateReward = decltype(std::declval<const T&>().state_reward(std::declval<State<T>>()));
template <class T>
using Failed = decltype(std::declval<const T&>().failed(std::declval<State<T>>()));
template <class T>
using Up = decltype(std::declval<const T&>().up(std::declval<State<T>>()));
template <class T>
using InitialState =
    decltype(std::declval<const T&>().initial_state(std::declval<RandomEngine&>()));
template <class T>
using Validate = decltype(std::declval<const T&>().validate());
template <class T>
using ControlCost = decltype(std::declval<T&>().control_cost);
template <class T>
using DisturbanceCost = decltype(std::declval<T&>().disturbance_cost);
template <class T>
using TrialDuration = decltype(std::declval<T&>().trial_duration);
template <class T>
using TerminalReward = decltype(std::declval<T&>().terminal_reward);
template <class T>
using TerminalDuration = decltype(std::declval<T&>().terminal_duration);
template <class T>
using HasGamma = decltype(T::kHasGamma);
template <class T>
using Gamma = decltype(std::declval<const T&>().gamma());
template <class T>
using SetGamma = decltype(std::declval<T&>().set_gamma(1.0));
template <class T>
using StartAt = decltype(std::declval<const T&>().start_at(1.0));
template <class T>
using SuccessTime = decltype(std::declval<T&>().success_time);
template <class T>
using TestAngle = decltype(std::declval<T&>().test_angle);
template <class T>
using Angle = decltype(T::kAngle);

template <class A>
constexpr int array_size() {
  return static_cast<int>(std::tuple_size<A>::value);
}
template <class A, class = void>
struct IsArray : std::false_type {};
template <class A>
struct IsArray<A, std::void_t<decltype(std::tuple_size<A>::value)>> : std::true_type {};
}  // namespace concept_ops

template <class>
inline constexpr bool kProblemConceptFailed = false;

/// The reward and the protocol's predicates of check_problem (below), for a problem whose Plant
/// is of the concept.
template <class T>
constexpr bool check_reward() {
  using namespace concept_ops;
  if constexpr (!std::is_convertible_v<detected_t<StateReward, T>, double>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): `double state_reward(const "
                  "rrl::plant::StateOf<Plant>&) const;` is missing or takes another state type");
    return false;
  } else if constexpr (!detected_as<bool, Failed, T> || !detected_as<bool, Up, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): `bool failed(const "
                  "rrl::plant::StateOf<Plant>&) const;` and `bool up(...) const;` are needed");
    return false;
  } else if constexpr (!IsArray<detected_t<ControlCost, T>>::value ||
                       !IsArray<detected_t<DisturbanceCost, T>>::value) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): the problem needs `std::array<C, "
                  "kControls> control_cost;` and `std::array<D, kDisturbances> "
                  "disturbance_cost;` (reward/costs.h)");
    return false;
  } else if constexpr (array_size<ControlCost<T>>() != T::Plant::kControls ||
                       array_size<DisturbanceCost<T>>() != T::Plant::kDisturbances) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): control_cost needs one cost per "
                  "control (kControls) and disturbance_cost one per disturbance (kDisturbances)");
    return false;
  } else {
    return true;
  }
}

/// True for a problem learners can learn; otherwise a static_assert names the first member
/// missing or wrong (problem/problem.h lists them).
template <class T>
constexpr bool check_problem() {
  using namespace concept_ops;
  if constexpr (!detected<PlantType, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): the problem needs `using Plant = "
                  "...;`");
    return false;
  } else if constexpr (!plant::check_plant<typename T::Plant>()) {
    return false;  // check_plant has said what
  } else if constexpr (!detected_as<typename T::Plant, PlantMember, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): the problem needs a member "
                  "`Plant plant;`");
    return false;
  } else if constexpr (!std::is_convertible_v<detected_t<Name, T>, const char*>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): the problem needs `static "
                  "constexpr const char* kName;`");
    return false;
  } else if constexpr (!detected_as<State<T>, InitialState, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): `template <class Rng> "
                  "rrl::plant::StateOf<Plant> initial_state(Rng&) const;` is missing or returns "
                  "another type (a vector of another size?)");
    return false;
  } else if constexpr (!check_reward<T>()) {
    return false;  // check_reward has said what
  } else if constexpr (!detected_as<double, TrialDuration, T> ||
                       !detected_as<double, TerminalReward, T> ||
                       !detected_as<double, TerminalDuration, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): the problem needs `double "
                  "trial_duration, terminal_reward, terminal_duration;`");
    return false;
  } else if constexpr (!detected<Validate, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl problem concept (rrl/problem/problem.h): the problem needs `void "
                  "validate() const;` (throwing std::invalid_argument)");
    return false;
  } else {
    return true;
  }
}

/// True for a problem the greedy tests from rest can run (evaluate, the robustness searches,
/// the programs): check_problem and the swing-up members; otherwise a static_assert names the
/// first missing.
template <class T>
constexpr bool check_swing_up() {
  using namespace concept_ops;
  if constexpr (!check_problem<T>()) {
    return false;
  } else if constexpr (!detected_as<State<T>, StartAt, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl swing-up concept (rrl/problem/problem.h): `rrl::plant::StateOf<Plant> "
                  "start_at(double theta0) const;` is missing or returns another type");
    return false;
  } else if constexpr (!detected_as<double, SuccessTime, T> || !detected_as<double, TestAngle, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl swing-up concept (rrl/problem/problem.h): the problem needs `double "
                  "success_time, test_angle;`");
    return false;
  } else if constexpr (!detected_as<const int, Angle, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl swing-up concept (rrl/problem/problem.h): the problem needs `static "
                  "constexpr int kAngle;` (the angle's index in the state)");
    return false;
  } else if constexpr (!detected_as<const bool, HasGamma, T>) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl swing-up concept (rrl/problem/problem.h): the problem needs `static "
                  "constexpr bool kHasGamma;` (whether Ω(w) = γ² w²)");
    return false;
  } else if constexpr (T::kHasGamma && (!detected<Gamma, T> || !detected<SetGamma, T>)) {
    static_assert(kProblemConceptFailed<T>,
                  "rrl swing-up concept (rrl/problem/problem.h): kHasGamma = true needs `double "
                  "gamma() const;` and `void set_gamma(double);`");
    return false;
  } else {
    return true;
  }
}

}  // namespace rrl::problem
