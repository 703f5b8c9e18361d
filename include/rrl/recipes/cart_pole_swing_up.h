#pragma once
/// \file
/// Section 4.3's recipe for the cart-pole swing-up: the networks and the settings of 4.3.

#include "rrl/learn/ngnet_learner.h"
#include "rrl/problem/cart_pole_swing_up.h"
#include "rrl/recipes/recipe.h"

namespace rrl::recipes {

struct CartPoleSwingUpRecipe {
  using Problem = problem::CartPoleSwingUp;

  /// 7×7×21×21 = 21,609 bases over (x, v, θ, θ̇): x over the track [-3.6, 3.6] m, v over
  /// [-3, 3] m/s, θ periodic with 21 centres over [-π, π), θ̇ over [-3π, 3π] rad/s; the model's
  /// 2×2×4×2×4 bases over (x, v, θ, θ̇, u), u over ±u_max.
  static learn::NGnetArchitecture architecture() {
    learn::NGnetArchitecture a;
    a.value_grid = {{-3.6, 3.6, 7, false},
                    {-3.0, 3.0, 7, false},
                    {-reward::kPi, reward::kPi, 21, true},
                    {-3 * reward::kPi, 3 * reward::kPi, 21, false}};
    a.model_grid = {{-3.6, 3.6, 2, false},
                    {-3.0, 3.0, 2, false},
                    {-reward::kPi, reward::kPi, 4, true},
                    {-3 * reward::kPi, 3 * reward::kPi, 2, false},
                    {-20.0, 20.0, 4, false}};
    return a;
  }

  /// 4.3 (value-gradient schemes only): η = 20, τ = 1, κ = 0.3, η_M = 10, τ_n = 0.2, σ_u = 2 and
  /// σ_w = 2 modulated between V0 = -1 and V1 = 0; Δt = 0.01 s; u = s(z + n) (D.5). Not printed:
  /// the initial V (rrl: 0 as in 4.2.1) and the model-free schemes' η_u, η_w (rrl: 5, 4.2.1's).
  /// Every learned field is spelled out, so that a change of the library's defaults leaves them
  /// (state_bound, a safety limit of the simulation, is the library's).
  static PrintedSettings printed_settings(learn::Scheme scheme) {
    PrintedSettings p;
    learn::LearnerSettings& s = p.values;
    s.scheme = scheme;
    s.input_gain = learn::InputGain::kLearnedModel;  // D.9: the gain from the learned model
    s.actor_output = learn::ActorOutput::kGreedyInverse;
    s.noise = learn::NoisePlacement::kInsideOutput;
    s.dt = 0.01;
    s.eta_rule = learn::EtaRule::kFixed;  // η = 20 as printed, on this grid
    s.eta = 20.0;
    s.tau = 1.0;
    s.kappa = 0.3;
    s.eta_model = 10.0;
    s.tau_n = 0.2;
    s.sigma_u = 2.0;
    s.sigma_w = 2.0;
    s.modulate_noise = true;
    s.charge_noise = true;  // q charges the actions taken, noise included (3.3)
    s.v0 = -1.0;
    s.v1 = 0.0;
    s.initial_value = 0.0;  // not printed: rrl's choice, 4.2.1's
    s.eta_u = 5.0;          // not printed: rrl's choice, 4.2.1's
    s.eta_w = 5.0;
    p.not_printed = {"initial_value", "eta_u", "eta_w"};
    return p;
  }

  /// What cartpole_swingup learns with: the printed settings with four changes
  /// (docs/DEVIATIONS.md#noise, #eta, #sigma_w, #charge_noise).
  static learn::LearnerSettings default_settings(learn::Scheme scheme) {
    learn::LearnerSettings s = printed_settings(scheme).values;
    s.noise = learn::NoisePlacement::kOnAction;
    s.eta = 100.0;
    if (learn::is_robust(scheme)) s.sigma_w = 0.5;
    if (learn::is_value_gradient(scheme)) s.charge_noise = false;
    return s;
  }
};

}  // namespace rrl::recipes
