// examples/dc_motor/dc_motor.h, the 3-state plant of docs/TUTORIAL.md#11-the-dc-motor-example: its
// Jacobians through Jets, the physical properties its parameters were chosen for, its --set
// names, and that its recipe's critic rate is the library's default rule on its grid.

#include "dc_motor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rrl/approx/feature_energy.h"
#include "rrl/plant/plant.h"
#include "rrl/recipes/concept.h"
#include "rrl/recipes/request.h"

namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;
constexpr double kExact = 1e-12;    // identities that hold up to rounding
constexpr double kRelative = 1e-9;  // a rate computed two ways

TEST(DcMotor, JacobiansThroughJetsMatchCentralDifferences) {
  const rrl::plant::JacobianCheck check = dc::check_plant(dc::DcMotorPendulum{});
  EXPECT_TRUE(check.passed()) << check.summary();
  EXPECT_EQ(check.points, 4);
}

TEST(DcMotor, HangingAtRestWithNoVoltageIsAnEquilibrium) {
  const dc::DcMotorPendulum p;
  const Eigen::Vector3d xdot =
      rrl::plant::flow(p, Eigen::Vector3d(rrl::reward::kPi, 0, 0), Vec1(0), Vec1(0));
  EXPECT_NEAR(xdot.norm(), 0.0, kExact);
}

// The swing-up must pump: the largest torque the supply can drive, k u_max / R at stall, is at
// most 60 % of the gravity torque m g l it has to lift.
TEST(DcMotor, StallTorqueIsWellBelowGravityTorque) {
  const dc::DcMotorSwingUp task;
  const dc::DcMotorPendulum& p = task.plant;
  const double u_max = task.control_cost[0].maximum;
  // At stall (θ̇ = 0) the current settles at u/R, so di/dt vanishes there.
  const Eigen::Vector3d xdot =
      rrl::plant::flow(p, Eigen::Vector3d(0.3, 0, u_max / p.R), Vec1(u_max), Vec1(0));
  EXPECT_NEAR(xdot[2], 0.0, kExact);
  EXPECT_LT(p.k * u_max / p.R, 0.6 * p.m * p.g * p.l);
}

// The electrical time constant is resolved by the learners' Δt = 0.01 s RK4: at least 5 steps.
TEST(DcMotor, ElectricalTimeConstantSpansSeveralSteps) {
  const dc::DcMotorPendulum p;
  EXPECT_GE(p.L / p.R, 5 * rrl::learn::LearnerSettings{}.dt);
}

TEST(DcMotor, ParametersAreSetByName) {
  dc::DcMotorPendulum p;
  rrl::plant::set_parameter(p, "L", 0.2);
  EXPECT_EQ(p.L, 0.2);
  EXPECT_THROW(rrl::plant::set_parameter(p, "R", 0.0), std::invalid_argument);
  EXPECT_THROW(rrl::plant::set_parameter(p, "inductance", 1.0), std::invalid_argument);
}

// The recipe leaves η to LearnerSettings' rule: η = kDefaultNormalizedEta / E|φ|² of its grid.
TEST(DcMotor, RecipeLearnsWithTheDefaultRateRule) {
  const auto architecture = dc::DcMotorRecipe::architecture();
  const auto settings =
      dc::DcMotorRecipe::default_settings(rrl::learn::Scheme::kValueGradientRobust);
  EXPECT_EQ(settings.eta_rule, rrl::learn::EtaRule::kFeatureEnergy);
  EXPECT_EQ(settings.eta, rrl::learn::kDefaultNormalizedEta);
  const auto learner =
      rrl::learn::make_ngnet_learner(dc::DcMotorSwingUp{}, architecture, settings, 1);
  const double energy =
      rrl::approx::mean_feature_energy(architecture.value_grid, architecture.window_radius);
  EXPECT_NEAR(learner.critic_rate() * energy, rrl::learn::kDefaultNormalizedEta,
              kRelative * rrl::learn::kDefaultNormalizedEta);
}

}  // namespace

// Without printed_gamma and --gamma a robust scheme learns with the rule's γ (problem/
// linear_game.h): max(kGammaMargin γ*, the price), γ* = 0.1848 of the linearised game and the
// price at which a push of 0.8 w_max = 0.8 N·m costs the disturber half the 1 + √3/2 the state
// reward loses at 5π/6: Ω₁(0.8) = (8/π²)(-ln cos 0.4π) = 0.951900, γ = √(0.5 · 1.86603 / 0.951900).
TEST(DcMotor, ARobustSchemeWithoutAGammaTakesTheRule) {
  static_assert(rrl::recipes::check_recipe<dc::DcMotorRecipe>());
  static_assert(!rrl::recipes::has_printed_gamma<dc::DcMotorRecipe>);
  rrl::recipes::LearningRequest r;  // vg-robust, no γ given
  const double rule =
      rrl::problem::robust_rule(
          dc::DcMotorSwingUp{},
          dc::DcMotorRecipe::default_settings(rrl::learn::Scheme::kValueGradientRobust).tau)
          .gamma;
  EXPECT_EQ(rrl::recipes::robust_gamma<dc::DcMotorRecipe>(r), rule);
  EXPECT_NEAR(rule, std::sqrt(0.5 * (1 + std::sqrt(3.0) / 2) / 0.951900), 1e-5);
  EXPECT_GT(rule, rrl::problem::kGammaMargin * 0.184823);
  r.gamma = 0.3;
  EXPECT_EQ(rrl::recipes::robust_gamma<dc::DcMotorRecipe>(r), 0.3);
  r.gamma = 0.0;
  r.scheme = rrl::learn::Scheme::kValueGradientStandard;
  EXPECT_TRUE(std::isinf(rrl::recipes::robust_gamma<dc::DcMotorRecipe>(r)));
}

// The disturber's bound in the header is the rule's: a fifth of the 5 N·m (k u_max / R) the motor
// holds at the goal, and the hint list of the rule is then empty.
TEST(DcMotor, DisturberBoundIsTheRules) {
  const dc::DcMotorSwingUp task;
  const auto r = rrl::problem::robust_rule(task, 1.5);
  const dc::DcMotorPendulum& p = task.plant;
  EXPECT_NEAR(r.w_hold[0], p.k * task.control_cost[0].maximum / p.R, kRelative * 5);
  EXPECT_NEAR(task.disturbance_cost[0].maximum, r.w_max[0], kRelative);
  EXPECT_LT(r.push_over_hold[0], 1.0);
}
