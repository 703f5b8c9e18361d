// The paper's recipes print what the paper prints, whatever the library's defaults are: each
// recipe's printed settings are compared, every field, with the numbers of its section, copied
// here from the paper's text (4.1, 4.2.1, 4.3, D.8; docs/PAPER_NOTES.md). A field a recipe took
// from LearnerSettings{} would follow a change of the defaults and fail here.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rrl/io/settings.h"
#include "rrl/learn/settings.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/linear_case.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace {

using nlohmann::json;
using rrl::learn::Scheme;

// The settings as files hold them, the scheme left out (each test loops over the schemes).
json printed(const rrl::recipes::PrintedSettings& p) {
  json j = rrl::io::printed_to_json(p.values, p.not_printed);
  j.erase("scheme");
  return j;
}

// 4.2.1: "η = 10.0, η^u = 5.0, η^w = 5.0, τ = 1.5, κ = 0.1, and τ_u = 0.2", σ_u = 2.0 and
// σ_w = 1.5 modulated between V0 = -2.0 and V1 = 0.0; D.8: η_M = 10.0 "for all simulations";
// section 4: Δt = 0.01 s; 3.11: the noise inside the output function; v = 0.
TEST(Recipes, PendulumPrintedSettingsAreSection421s) {
  const json expected = {{"input_gain", "model"},
                         {"actor_output", "greedy_inverse"},
                         {"noise", "inside_output"},
                         {"dt", 0.01},
                         {"tau", 1.5},
                         {"kappa", 0.1},
                         {"eta_rule", "fixed"},
                         {"eta", 10.0},
                         {"eta_u", 5.0},
                         {"eta_w", 5.0},
                         {"eta_model", 10.0},
                         {"tau_n", 0.2},
                         {"sigma_u", 2.0},
                         {"sigma_w", 1.5},
                         {"modulate_noise", true},
                         {"charge_noise", true},
                         {"v0", -2.0},
                         {"v1", 0.0},
                         {"initial_value", 0.0}};
  for (Scheme scheme : {Scheme::kActorDisturberCritic, Scheme::kActorCritic,
                        Scheme::kValueGradientRobust, Scheme::kValueGradientStandard}) {
    EXPECT_EQ(printed(rrl::recipes::PendulumSwingUpRecipe::printed_settings(scheme)), expected)
        << rrl::learn::scheme_name(scheme);
  }
}

// 4.3: "η = 20.0, τ = 1.0, κ = 0.3, η_M = 10.0, τ_n = 0.2", σ_u = 2.0 and σ_w = 2.0 modulated
// between V0 = -1.0 and V1 = 0.0; not printed (null): the initial V and η_u, η_w.
TEST(Recipes, CartPolePrintedSettingsAreSection43s) {
  const json expected = {{"input_gain", "model"},
                         {"actor_output", "greedy_inverse"},
                         {"noise", "inside_output"},
                         {"dt", 0.01},
                         {"tau", 1.0},
                         {"kappa", 0.3},
                         {"eta_rule", "fixed"},
                         {"eta", 20.0},
                         {"eta_u", nullptr},
                         {"eta_w", nullptr},
                         {"eta_model", 10.0},
                         {"tau_n", 0.2},
                         {"sigma_u", 2.0},
                         {"sigma_w", 2.0},
                         {"modulate_noise", true},
                         {"charge_noise", true},
                         {"v0", -1.0},
                         {"v1", 0.0},
                         {"initial_value", nullptr}};
  for (Scheme scheme : {Scheme::kValueGradientRobust, Scheme::kValueGradientStandard}) {
    EXPECT_EQ(printed(rrl::recipes::CartPoleSwingUpRecipe::printed_settings(scheme)), expected)
        << rrl::learn::scheme_name(scheme);
  }
}

// 4.1: "η = 1.0, η_u = 0.1, η_w = 0.1, τ = 1.0, κ = 0.1, ... τ_n = 0.02, σ_u = 3.0, and σ_w =
// 2.0", no modulation, identity output functions; not printed (null): V0, V1, the initial V.
TEST(Recipes, LinearPrintedSettingsAreSection41s) {
  const json expected = {{"input_gain", "model"},
                         {"actor_output", "identity"},
                         {"noise", "inside_output"},
                         {"dt", 0.01},
                         {"tau", 1.0},
                         {"kappa", 0.1},
                         {"eta_rule", "fixed"},
                         {"eta", 1.0},
                         {"eta_u", 0.1},
                         {"eta_w", 0.1},
                         {"eta_model", 10.0},
                         {"tau_n", 0.02},
                         {"sigma_u", 3.0},
                         {"sigma_w", 2.0},
                         {"modulate_noise", false},
                         {"charge_noise", true},
                         {"v0", nullptr},
                         {"v1", nullptr},
                         {"initial_value", nullptr}};
  for (Scheme scheme : {Scheme::kActorDisturberCritic, Scheme::kActorCritic,
                        Scheme::kValueGradientRobust, Scheme::kValueGradientStandard}) {
    EXPECT_EQ(printed(rrl::recipes::linear_case_printed_settings(scheme)), expected)
        << rrl::learn::scheme_name(scheme);
  }
}

}  // namespace
