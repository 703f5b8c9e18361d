#pragma once
// Pendulum learners on the recipe's networks, shared by the tests of learn/ and io/.

#include <cstdint>

#include "rrl/learn/ngnet_learner.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace rrl::testing {

// The pendulum recipe's settings for `scheme` with the plant's exact input gain ∂f/∂u.
inline learn::LearnerSettings ExactGainSettings(learn::Scheme scheme) {
  learn::LearnerSettings s = recipes::PendulumSwingUpRecipe::default_settings(scheme);
  s.input_gain = learn::InputGain::kExact;
  return s;
}

// A pendulum learner on the recipe's networks.
inline learn::NGnetLearner<problem::PendulumSwingUp> PendulumLearner(
    const problem::PendulumSwingUp& task, const learn::LearnerSettings& s, std::uint64_t seed) {
  return learn::make_ngnet_learner(task, recipes::PendulumSwingUpRecipe::architecture(), s, seed);
}

}  // namespace rrl::testing
