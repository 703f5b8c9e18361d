// examples/dc_motor/dc_motor.h, the 3-state plant of docs/TUTORIAL.md#11-the-dc-motor-example: its
// Jacobians through Jets, the physical properties its parameters were chosen for, its --set
// names, and that its recipe's critic rate is the library's default rule on its grid.

#include "dc_motor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rrl/approx/feature_energy.h"
#include "rrl/cli/swing_up_options.h"
#include "rrl/recipes/concept.h"
#include "rrl/plant/plant.h"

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

// A recipe of one's own without printed_gamma: the programs' pieces refuse a robust scheme
// without --gamma (γ is chosen with the scheme, never left at the task's default), take
// --gamma when given, and give a standard scheme γ = ∞.
struct NoGammaRecipe {
  using Problem = dc::DcMotorSwingUp;
  static rrl::learn::NGnetArchitecture architecture() { return dc::DcMotorRecipe::architecture(); }
  static rrl::learn::LearnerSettings default_settings(rrl::learn::Scheme scheme) {
    return dc::DcMotorRecipe::default_settings(scheme);
  }
};

TEST(DcMotor, ARobustSchemeWithoutAGammaIsRefused) {
  static_assert(rrl::recipes::check_recipe<NoGammaRecipe>());
  static_assert(!rrl::recipes::has_printed_gamma<NoGammaRecipe>);
  static_assert(rrl::recipes::has_printed_gamma<dc::DcMotorRecipe>);
  rrl::cli::SwingUpOptions o;
  o.scheme = "vg-robust";
  try {
    rrl::cli::swing_up_gamma<NoGammaRecipe>(o, rrl::learn::Scheme::kValueGradientRobust);
    ADD_FAILURE() << "a robust scheme without --gamma was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--gamma is required"), std::string::npos) << e.what();
  }
  o.gamma = 0.3;
  EXPECT_EQ(rrl::cli::swing_up_gamma<NoGammaRecipe>(o, rrl::learn::Scheme::kValueGradientRobust),
            0.3);
  o.gamma = 0.0;
  EXPECT_TRUE(std::isinf(
      rrl::cli::swing_up_gamma<NoGammaRecipe>(o, rrl::learn::Scheme::kValueGradientStandard)));
}
