#pragma once
// A three-state plant and problem of the concepts, for the compile-error tests: each test file
// defines MISTAKE_* before including this to make one typical mistake, and the build must fail
// with the concept's one message naming it (tests/CMakeLists.txt, Concepts.*).

#include <array>
#include <cmath>
#include <stdexcept>

#include "rrl/learn/ngnet_learner.h"
#include "rrl/plant/parameters.h"
#include "rrl/problem/problem.h"
#include "rrl/random.h"
#include "rrl/reward/costs.h"

namespace concepts {

struct Motor {
  static constexpr int kStates = 3, kControls = 1, kDisturbances = 1;
#ifndef MISTAKE_NO_NAME
  static constexpr const char* kName = "motor";
#endif
  double k = 1.0;
#ifdef MISTAKE_PERIODIC_SIZE
  static std::array<bool, 2> periodic() { return {true, false}; }  // copied from the pendulum
#else
  static std::array<bool, 3> periodic() { return {true, false, false}; }
#endif
  static std::array<const char*, 3> state_names() { return {"theta", "theta_dot", "i"}; }
  static auto parameters() {
    return std::array<rrl::plant::Parameter<Motor>, 1>{
        {{"k", "N*m/A", "torque constant", &Motor::k, 0.0, false}}};
  }
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    using std::sin;
    xdot[0] = x[1];
    xdot[1] = 9.8 * sin(x[0]) + k * x[2] + w[0];
    xdot[2] = u[0] - x[2] - k * x[1];
  }
};

struct MotorSwingUp {
  using Plant = Motor;
  static constexpr const char* kName = "motor_swing_up";
  Plant plant;
  std::array<rrl::reward::QuadraticCost, 1> control_cost{{{0.05}}}, disturbance_cost{{{1.0}}};
  double trial_duration = 20.0, terminal_reward = -1.0, terminal_duration = 0.5;
  double state_reward(const rrl::plant::StateOf<Motor>& x) const { return std::cos(x[0]) - 1; }
  bool failed(const rrl::plant::StateOf<Motor>& x) const { return std::abs(x[0]) > 20; }
  bool up(const rrl::plant::StateOf<Motor>& x) const { return std::cos(x[0]) > 0.7; }
#ifdef MISTAKE_STATE_TYPE
  template <class Rng>
  Eigen::Vector2d initial_state(Rng& rng) const {  // copied from the pendulum: two states
    return {rrl::uniform(rng, -3.0, 3.0), 0.0};
  }
#else
  template <class Rng>
  rrl::plant::StateOf<Motor> initial_state(Rng& rng) const {
    return {rrl::uniform(rng, -3.0, 3.0), 0.0, 0.0};
  }
#endif
  void validate() const {}
};

inline auto make_learner() {
  rrl::learn::NGnetArchitecture a;
  a.value_grid = {{-3.14, 3.14, 5, true}, {-6, 6, 5, false}, {-2, 2, 3, false}};
  a.model_grid = {{-3.14, 3.14, 2, true}, {-6, 6, 2, false}, {-2, 2, 2, false}, {-5, 5, 2, false}};
  return rrl::learn::make_ngnet_learner(MotorSwingUp{}, a, rrl::learn::LearnerSettings{}, 1);
}

}  // namespace concepts
