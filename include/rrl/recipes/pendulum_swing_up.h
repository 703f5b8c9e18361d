#pragma once
/// \file
/// Section 4.2's recipe for the pendulum swing-up: the networks of 4.2, the settings of 4.2.1 and
/// the γ of each scheme.

#include <cmath>
#include <limits>

#include "rrl/learn/ngnet_learner.h"
#include "rrl/problem/pendulum_swing_up.h"
#include "rrl/recipes/recipe.h"

namespace rrl::recipes {

struct PendulumSwingUpRecipe {
  using Problem = problem::PendulumSwingUp;

  /// 21×21 bases over (θ, θ̇) for critic, actor and disturber: θ periodic with 21 centres over
  /// [-π, π), θ̇ over [-2π, 2π] (about the speeds of a swing-up, 2√(g/l)). 4×4×2 bases over
  /// (θ, θ̇, u) for the dynamics model, u over [-10, 10] N·m: with two centres on u the model is
  /// a sigmoid in u, near-linear over the torques the learners use.
  static learn::NGnetArchitecture architecture() {
    learn::NGnetArchitecture a;
    a.value_grid = {{-reward::kPi, reward::kPi, 21, true},
                    {-2 * reward::kPi, 2 * reward::kPi, 21, false}};
    a.model_grid = {{-reward::kPi, reward::kPi, 4, true},
                    {-2 * reward::kPi, 2 * reward::kPi, 4, false},
                    {-10.0, 10.0, 2, false}};
    return a;
  }

  /// 4.2.1: η = 10, η_u = η_w = 5, τ = 1.5, κ = 0.1, τ_n = 0.2 (printed as τ_u), σ_u = 2 and
  /// σ_w = 1.5 modulated between V0 = -2 and V1 = 0, v = 0; η_M = 10 (D.8, "for all
  /// simulations"); Δt = 0.01 s (section 4, "Simulation setup"); u = s_u(z + n) (3.11). Every
  /// learned field is spelled out, so that a change of the library's defaults leaves them as
  /// printed (state_bound, a safety limit of the simulation, is the library's).
  static PrintedSettings printed_settings(learn::Scheme scheme) {
    PrintedSettings p;
    learn::LearnerSettings& s = p.values;
    s.scheme = scheme;
    s.input_gain = learn::InputGain::kLearnedModel;  // D.9: the gain from the learned model
    s.actor_output = learn::ActorOutput::kGreedyInverse;
    s.noise = learn::NoisePlacement::kInsideOutput;
    s.dt = 0.01;
    s.tau = 1.5;
    s.kappa = 0.1;
    s.eta_rule = learn::EtaRule::kFixed;  // η = 10 as printed, on this grid
    s.eta = 10.0;
    s.eta_u = 5.0;
    s.eta_w = 5.0;
    s.eta_model = 10.0;
    s.tau_n = 0.2;
    s.sigma_u = 2.0;
    s.sigma_w = 1.5;
    s.modulate_noise = true;
    s.charge_noise = true;  // q charges the actions taken, noise included (3.3)
    s.v0 = -2.0;
    s.v1 = 0.0;
    s.initial_value = 0.0;
    return p;
  }

  /// What pendulum_swingup learns with: the printed settings with three changes
  /// (docs/DEVIATIONS.md#noise, #sigma_w, #charge_noise).
  static learn::LearnerSettings default_settings(learn::Scheme scheme) {
    learn::LearnerSettings s = printed_settings(scheme).values;
    s.noise = learn::NoisePlacement::kOnAction;
    if (learn::is_robust(scheme)) s.sigma_w = 0.5;
    if (learn::is_value_gradient(scheme)) s.charge_noise = false;
    return s;
  }

  /// γ of 4.2.1: 0.45 for the actor-disturber-critic, 0.25 for the value-gradient policy, ∞ for
  /// the standard schemes.
  static double printed_gamma(learn::Scheme scheme) {
    switch (scheme) {
      case learn::Scheme::kActorDisturberCritic:
        return 0.45;
      case learn::Scheme::kValueGradientRobust:
        return 0.25;
      default:
        return std::numeric_limits<double>::infinity();
    }
  }
};

}  // namespace rrl::recipes
