#pragma once
/// \file
/// Learners on normalized Gaussian networks for any problem (the nonlinear experiments of
/// sections 4.2 and 4.3, and a user's own plant), built from an NGnetArchitecture, and the
/// memory they hold.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "rrl/approx/ngnet.h"
#include "rrl/learn/learner.h"

namespace rrl::learn {

template <class Task>
using NGnetLearner = Learner<Task, approx::NGnet, approx::NGnet, approx::NGnet>;

/// Truncation window of the state networks: 4 grid cells on each side (per-axis neglected mass
/// below exp(-4.5²) = 1.6e-9 of the nearest basis; tests/approx/ngnet_test.cc).
inline constexpr int kDefaultWindowRadius = 4;

/// The networks of an NGnet learner: critic, actor and disturber share the state grid; the
/// dynamics model (D.7) has its own grid over (x, u) and is dense.
struct NGnetArchitecture {
  std::vector<approx::Axis> value_grid;  ///< over the state
  std::vector<approx::Axis> model_grid;  ///< over (x, u)
  int window_radius = kDefaultWindowRadius;
};

/// A fresh learner: the critic's weights settings.initial_value (4.2.1: v = 0), the others zero
/// (v^u = 0, v^w = 0, v^M = 0).
template <class Task>
NGnetLearner<Task> make_ngnet_learner(const Task& task, const NGnetArchitecture& architecture,
                                      const LearnerSettings& settings, std::uint64_t seed) {
  using Plant = typename Task::Plant;
  task.validate();
  if (architecture.value_grid.empty())
    throw std::invalid_argument("the NGnet architecture has no value grid");
  if (is_value_gradient(settings.scheme) && settings.input_gain == InputGain::kLearnedModel &&
      architecture.model_grid.empty())
    throw std::invalid_argument("the NGnet architecture has no model grid");
  const int radius = architecture.window_radius;
  approx::NGnet critic(architecture.value_grid, 1, radius);
  critic.weights().setConstant(settings.initial_value);
  std::optional<approx::NGnet> actor, disturber, model;
  if (!is_value_gradient(settings.scheme)) {
    actor = approx::NGnet(architecture.value_grid, Plant::kControls, radius);
    if (settings.scheme == Scheme::kActorDisturberCritic)
      disturber = approx::NGnet(architecture.value_grid, Plant::kDisturbances, radius);
  } else if (settings.input_gain == InputGain::kLearnedModel) {
    model = approx::NGnet(architecture.model_grid, Plant::kStates, approx::NGnet::kDense);
  }
  return NGnetLearner<Task>(task, settings, std::move(critic), std::move(actor),
                            std::move(disturber), std::move(model), seed);
}

/// The heap memory of a feature buffer [bytes].
inline double features_bytes(const approx::Features& f) {
  return sizeof(int) *
             (f.index.capacity() + f.first.capacity() + f.length.capacity() + f.offset.capacity()) +
         sizeof(double) * (f.b.capacity() + f.db.capacity() + f.head_b.capacity() +
                           f.beta.capacity() + f.dbeta.capacity());
}

/// About the heap memory a learner holds [bytes]: every network's weights and feature buffers
/// and the critic's eligibility trace (two values per weight). What a run of many learners
/// budgets for before it starts (io/memory.h); tests/io/output_test.cc compares it with the
/// allocator's count.
template <class Task>
double learner_memory_bytes(const NGnetLearner<Task>& learner) {
  auto net = [](const approx::NGnet& g, int buffers) {
    double bytes = sizeof(double) * static_cast<double>(g.weights().size());
    if (buffers > 0) bytes += buffers * features_bytes(g.make_features());
    return bytes;
  };
  const approx::NGnet& critic = learner.critic();
  double bytes = net(critic, 2) + 2.0 * sizeof(double) * critic.size();  // φ(x), φ(x'); trace
  if (learner.actor()) bytes += net(*learner.actor(), 1);
  if (learner.disturber()) bytes += net(*learner.disturber(), 1);
  if (learner.model()) bytes += net(*learner.model(), 1);
  return bytes;
}

}  // namespace rrl::learn
