// examples/zoo: the plants nobody tuned (furuta.h, compliant_pendulum.h, ball_beam.h and the DC
// motor of examples/dc_motor). For each: the library's Jacobian check; the goal is an
// equilibrium with u = w = 0 that the plant cannot keep by itself (its linearisation is
// unstable); the frictionless models conserve their energy under RK4; the actuator's bound is
// what the doc says (below a static hold at 90° where the swing-up must pump); the channel costs
// follow rules.h; the problem validates and the recipe meets the concept.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "../dc_motor/dc_motor.h"
#include "ball_beam.h"
#include "compliant_pendulum.h"
#include "furuta.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/rk4.h"
#include "rrl/problem/linear_game.h"
#include "rrl/recipes/concept.h"
#include "rules.h"

namespace {

using rrl::reward::kPi;
using Vec1 = Eigen::Matrix<double, 1, 1>;
constexpr double kExact = 1e-12;  // identities that hold up to rounding
// RK4 over 2 s of large motions conserves the energy up to its truncation, ~(ω Δt)⁵/120 per
// step: at Δt = 0.01 s below 1e-5 of the energy scale for the slow plants (the measured drifts);
// 1e-4 passes those and catches a missing term, which moves the energy by percents. The Furuta
// is fast (its pendulum falling from upright with the arm free passes the bottom at 32 rad/s,
// ω Δt = 0.3): there RK4 drifts 3.9e-3 at Δt = 0.01 s, 1.5e-4 at Δt/2 and 5.5e-6 at Δt/4, the
// Δt⁴ of the integrator, not the model; it is checked within kFastEnergyDriftTolerance at Δt and
// within kEnergyDriftTolerance at Δt/4.
constexpr double kEnergyDriftTolerance = 1e-4;
constexpr double kFastEnergyDriftTolerance = 1e-2;
constexpr double kEnergyDuration = 2.0;  // [s]

template <class Plant>
double largest_real_eigenvalue_at(const Plant& plant, const rrl::plant::StateOf<Plant>& x) {
  const rrl::plant::ControlOf<Plant> u = rrl::plant::ControlOf<Plant>::Zero();
  const rrl::plant::DisturbanceOf<Plant> w = rrl::plant::DisturbanceOf<Plant>::Zero();
  const auto jac = rrl::plant::plant_jacobians(plant, x, u, w);
  const Eigen::EigenSolver<Eigen::Matrix<double, Plant::kStates, Plant::kStates>> eig(jac.dfdx);
  return eig.eigenvalues().real().maxCoeff();
}

// The goal (what t_up counts, the reward's maximum) of each task: at rest, every coordinate 0.
template <class Problem>
void expect_unstable_equilibrium_at_goal(const Problem& task) {
  using Plant = typename Problem::Plant;
  const rrl::plant::StateOf<Plant> goal = rrl::plant::StateOf<Plant>::Zero();
  EXPECT_TRUE(task.up(goal));
  EXPECT_FALSE(task.failed(goal));
  const auto xdot = rrl::plant::flow(task.plant, goal, rrl::plant::ControlOf<Plant>::Zero(),
                                     rrl::plant::DisturbanceOf<Plant>::Zero());
  EXPECT_LE(xdot.cwiseAbs().maxCoeff(), kExact) << Plant::kName;
  EXPECT_GT(largest_real_eigenvalue_at(task.plant, goal), 0.0) << Plant::kName;
}

// The largest |E(t) - E(0)| over 2 s of RK4 steps dt with u = w = 0, relative to `scale`.
template <class Plant>
double energy_drift(const Plant& plant, Eigen::Vector4d x, double scale,
                    double dt = rrl::plant::kPaperTimeStep) {
  const Vec1 zero(0.0);
  const double e0 = plant.energy(x);
  double worst = 0.0;
  for (int k = 0; k < static_cast<int>(std::lround(kEnergyDuration / dt)); ++k) {
    x = rrl::plant::rk4_step(plant, x, zero, zero, dt);
    worst = std::max(worst, std::abs(plant.energy(x) - e0) / scale);
  }
  return worst;
}

template <class Problem>
void expect_channels_follow_the_rules(const Problem& task, double authority) {
  const rrl::reward::ChannelCost& c = task.control_cost[0];
  EXPECT_TRUE(c.saturating());
  EXPECT_EQ(c.maximum, Problem::kTorqueBound);
  EXPECT_NEAR(c.cost(zoo::kUsefulFraction * c.maximum), zoo::kCostShare * Problem::kRewardSpan,
              kExact);
  const rrl::reward::ChannelCost& d = task.disturbance_cost[0];
  EXPECT_TRUE(d.saturating());
  EXPECT_EQ(d.maximum, zoo::disturbance_bound(authority));
  EXPECT_NEAR(d.maximum, 0.2 * authority, kExact * authority);
  EXPECT_EQ(task.gamma(), 1.0);
}

template <class Recipe>
void expect_recipe_and_problem_valid() {
  static_assert(rrl::recipes::check_recipe<Recipe>());
  static_assert(!rrl::recipes::has_printed_gamma<Recipe>);  // the rule's γ: linear_game.h
  const typename Recipe::Problem task;
  EXPECT_NO_THROW(task.validate());
  const auto a = Recipe::architecture();
  ASSERT_EQ(a.value_grid.size(), static_cast<size_t>(Recipe::Problem::Plant::kStates));
  ASSERT_EQ(a.model_grid.size(), a.value_grid.size() + 1);
  double bases = 1.0;
  for (const auto& axis : a.value_grid) bases *= axis.count;
  EXPECT_LE(bases, 25000.0);
  const auto periodic = Recipe::Problem::Plant::periodic();
  for (size_t i = 0; i < a.value_grid.size(); ++i) EXPECT_EQ(a.value_grid[i].periodic, periodic[i]);
  const auto s = Recipe::default_settings(rrl::learn::Scheme::kValueGradientStandard);
  EXPECT_EQ(s.scheme, rrl::learn::Scheme::kValueGradientStandard);
  EXPECT_EQ(s.eta, rrl::learn::LearnerSettings{}.eta);
  const auto rule = rrl::problem::robust_rule(task, s.tau);
  EXPECT_GE(rule.gamma, rrl::problem::kGammaMargin * rule.gamma_star);
  EXPECT_GE(rule.gamma, rule.gamma_price);
}

// The hold rule of problem/linear_game.h bounds w only where a bounded control holds a finite
// constant push: the compliant link's torque (the motor holds it through the spring); not the
// Furuta's push on its unactuated joint (held only by moving the arm: w_hold 0) nor the force
// on the ball (held by tilting the beam, no torque needed: w_hold +∞). The zoo bounds those by
// rules.h's authority instead, and robust-rule prints no bound for them.
TEST(Zoo, HoldRuleBoundsOnlyWhatABoundedControlHolds) {
  const auto compliant = rrl::problem::robust_rule(zoo::CompliantSwingUp{}, 1.5);
  EXPECT_GT(compliant.w_hold[0], 0.0);
  EXPECT_TRUE(std::isfinite(compliant.w_hold[0]));
  EXPECT_NEAR(compliant.w_max[0], rrl::problem::kHoldFraction * compliant.w_hold[0], kExact);
  const auto furuta = rrl::problem::robust_rule(zoo::FurutaSwingUp{}, 1.5);
  EXPECT_EQ(furuta.w_hold[0], 0.0);
  EXPECT_TRUE(std::isnan(furuta.w_max[0]));
  EXPECT_TRUE(std::isnan(furuta.push_over_hold[0]));
  const auto ball = rrl::problem::robust_rule(zoo::BallBeamRegulation{}, 1.5);
  EXPECT_TRUE(std::isinf(ball.w_hold[0]));
  EXPECT_TRUE(std::isnan(ball.w_max[0]));
  EXPECT_EQ(ball.push_over_hold[0], 0.0);
}

TEST(Zoo, JacobiansThroughJetsMatchCentralDifferences) {
  for (const rrl::plant::JacobianCheck& check :
       {zoo::check_plant(zoo::FurutaPendulum{}), zoo::check_plant(zoo::CompliantPendulum{}),
        zoo::check_plant(zoo::BallBeam{}), dc::check_plant(dc::DcMotorPendulum{})}) {
    EXPECT_TRUE(check.passed()) << check.summary();
    EXPECT_EQ(check.points, 4);
  }
}

TEST(Zoo, TheGoalIsAnUnstableEquilibrium) {
  expect_unstable_equilibrium_at_goal(zoo::FurutaSwingUp{});
  expect_unstable_equilibrium_at_goal(zoo::CompliantSwingUp{});
  expect_unstable_equilibrium_at_goal(zoo::BallBeamRegulation{});
  expect_unstable_equilibrium_at_goal(dc::DcMotorSwingUp{});
}

TEST(Zoo, FurutaConservesEnergyWithoutDamping) {
  zoo::FurutaPendulum p;
  p.D_r = p.D_p = 0.0;
  const double scale = p.m_p * p.g * 0.5 * p.L_p;  // the pendulum's potential energy upright
  const Eigen::Vector4d swinging(0.2, 3.0, 2.5, -4.0), falling(0.0, 0.0, 0.05, 0.0);
  EXPECT_LT(energy_drift(p, swinging, scale), kEnergyDriftTolerance);
  EXPECT_LT(energy_drift(p, falling, scale), kFastEnergyDriftTolerance);
  EXPECT_LT(energy_drift(p, falling, scale, 0.25 * rrl::plant::kPaperTimeStep),
            kEnergyDriftTolerance);
}

// The largest swing from the bottom [rad] over one trial (20 s) from hanging (α = π - 0.01, at
// rest) under the energy pump u = -u_max sign(α̇ cos α) - k_arm θ, clipped to ±u_max (k_arm
// centres the arm).
double furuta_pumped_swing(double u_max, double k_arm, double* arm_reach,
                           const zoo::FurutaPendulum& p = {}) {
  const long steps = std::lround(zoo::FurutaSwingUp{}.trial_duration / rrl::plant::kPaperTimeStep);
  Eigen::Vector4d x(0.0, 0.0, kPi - 0.01, 0.0);
  double swing = 0.0, arm = 0.0;
  for (long k = 0; k < steps; ++k) {
    const double pump = -u_max * std::copysign(1.0, x[3] * std::cos(x[2])) - k_arm * x[0];
    x = rrl::plant::rk4_step(p, x, Vec1(std::clamp(pump, -u_max, u_max)), Vec1(0.0),
                             rrl::plant::kPaperTimeStep);
    swing = std::max(swing, kPi - std::abs(rrl::problem::wrap_angle(x[2])));
    arm = std::max(arm, std::abs(x[0]));
  }
  *arm_reach = arm;
  return swing;
}

// Why the Furuta takes its damping from the simulator (furuta.h, docs/ZOO.md): with the
// workbook's D_r = 0.0015 and D_p = 0.0005 N·m·s/rad a bang-bang energy pump at the bound,
// 0.05 N·m, levels off below the top within 20 s, centred or not, where the energy it feeds in
// per swing meets what the arm's damping D_r θ̇ takes; at twice the torque it goes over. With the
// plant's own damping (the simulator's, back-EMF included) the centred pump goes over the top at
// the bound with the arm inside its range: the swing-up is possible, the learners' miss is theirs.
TEST(Zoo, FurutaPumpGoesOverTheTopOnlyWithTheSimulatorsDamping) {
  constexpr double kBelowTop = 3 * kPi / 4;  // 135 degrees from the bottom
  const double u_max = zoo::FurutaSwingUp::kTorqueBound;
  zoo::FurutaPendulum workbook;
  workbook.D_r = 0.0015;
  workbook.D_p = 0.0005;
  double arm = 0.0;
  for (double k_arm : {0.0, 0.005, 0.02}) {
    EXPECT_LT(furuta_pumped_swing(u_max, k_arm, &arm, workbook), kBelowTop) << "k_arm " << k_arm;
  }
  EXPECT_GT(furuta_pumped_swing(2 * u_max, 0.0, &arm, workbook), kPi - 0.05) << "twice: over";
  EXPECT_GT(furuta_pumped_swing(u_max, 0.02, &arm), kPi - 0.05) << "the plant's damping: over";
  EXPECT_LT(arm, zoo::FurutaSwingUp{}.arm_range) << "the arm stays in its range";
}

TEST(Zoo, CompliantPendulumConservesEnergyWithoutFriction) {
  zoo::CompliantPendulum p;
  p.mu = p.b = 0.0;
  const double scale = p.m * p.g * p.l;
  EXPECT_LT(energy_drift(p, Eigen::Vector4d(2.5, 0.0, 2.2, 1.0), scale), kEnergyDriftTolerance);
  EXPECT_LT(energy_drift(p, Eigen::Vector4d(0.1, -2.0, -0.2, 3.0), scale), kEnergyDriftTolerance);
}

TEST(Zoo, BallBeamConservesEnergy) {
  const zoo::BallBeam p;
  const double scale = p.M * p.g * 0.5 * p.L;  // the ball at the beam's end, the beam at 90°
  EXPECT_LT(energy_drift(p, Eigen::Vector4d(0.3, -0.5, 0.2, 1.0), scale), kEnergyDriftTolerance);
  EXPECT_LT(energy_drift(p, Eigen::Vector4d(-0.1, 0.8, -0.1, -2.0), scale), kEnergyDriftTolerance);
}

// The compliant pendulum's swing-up must pump (its doc): holding the link at rest at 90° takes
// the spring torque m g l, which the motor must supply at rest, above its bound.
TEST(Zoo, CompliantMotorCannotHoldTheLinkAt90Degrees) {
  const zoo::CompliantSwingUp task;
  const zoo::CompliantPendulum& p = task.plant;
  const double theta = kPi / 2, hold = -p.m * p.g * p.l * std::sin(theta);
  const Eigen::Vector4d x(theta, 0.0, theta + hold / p.k, 0.0);
  EXPECT_LE(rrl::plant::flow(p, x, Vec1(hold), Vec1(0.0)).cwiseAbs().maxCoeff(), kExact);
  EXPECT_LT(task.control_cost[0].maximum, std::abs(hold));
  EXPECT_LT(task.control_cost[0].maximum, 0.6 * p.m * p.g * p.l);
}

// The DC motor's stall torque at the supply's 10 V, below the m g l of a hold at 90°.
TEST(Zoo, DcMotorCannotHoldThePendulumAt90Degrees) {
  const dc::DcMotorSwingUp task;
  const dc::DcMotorPendulum& p = task.plant;
  EXPECT_LT(p.k * task.control_cost[0].maximum / p.R, p.m * p.g * p.l);
}

// The ball-beam's motor holds the ball at rest at the beam's end with the beam level (its
// doc: about twice the ball's gravity torque there), and the beam's stops are inside ±90°.
TEST(Zoo, BallBeamMotorHoldsTheBallAtTheBeamsEnd) {
  const zoo::BallBeamRegulation task;
  const zoo::BallBeam& p = task.plant;
  const double r = 0.5 * p.L, hold = p.M * p.g * r;
  const Eigen::Vector4d xdot =
      rrl::plant::flow(p, Eigen::Vector4d(r, 0.0, 0.0, 0.0), Vec1(hold), Vec1(0.0));
  EXPECT_LE(xdot.cwiseAbs().maxCoeff(), kExact);
  EXPECT_GT(task.control_cost[0].maximum, 1.5 * hold);
  EXPECT_LT(task.stop, kPi / 2);
}

TEST(Zoo, ChannelCostsFollowTheZooRules) {
  const zoo::FurutaSwingUp furuta;
  expect_channels_follow_the_rules(furuta,
                                   furuta.plant.pendulum_torque_of(furuta.control_cost[0].maximum));
  const zoo::CompliantSwingUp compliant;
  expect_channels_follow_the_rules(compliant, compliant.control_cost[0].maximum);
  const zoo::BallBeamRegulation ball;
  expect_channels_follow_the_rules(ball, ball.plant.ball_force_at(ball.stop));
  // γ is the disturbance channel's √weight, and set_gamma sets it.
  zoo::FurutaSwingUp g;
  g.set_gamma(0.5);
  EXPECT_EQ(g.disturbance_cost[0].weight, 0.25);
  EXPECT_EQ(g.gamma(), 0.5);
}

// The Furuta's authority on the pendulum's joint is the torque on the joint that gives the
// pendulum the acceleration the arm's torque gives it (upright): checked on the flow itself.
TEST(Zoo, FurutaAuthorityIsThePendulumTorqueOfTheArmTorque) {
  const zoo::FurutaPendulum p;
  const double u = 0.05, w = p.pendulum_torque_of(u);
  const Eigen::Vector4d x = Eigen::Vector4d::Zero();
  const double by_u = rrl::plant::flow(p, x, Vec1(u), Vec1(0.0))[3];
  const double by_w = rrl::plant::flow(p, x, Vec1(0.0), Vec1(w))[3];
  EXPECT_NEAR(std::abs(by_u), std::abs(by_w), 1e-9 * std::abs(by_w));
}

TEST(Zoo, ProblemsValidateAndRecipesMeetTheConcept) {
  expect_recipe_and_problem_valid<zoo::FurutaRecipe>();
  expect_recipe_and_problem_valid<zoo::CompliantRecipe>();
  expect_recipe_and_problem_valid<zoo::BallBeamRecipe>();
  static_assert(rrl::recipes::check_recipe<dc::DcMotorRecipe>());
  EXPECT_NO_THROW(dc::DcMotorSwingUp{}.validate());
}

TEST(Zoo, StartsAreAtRestInsideTheTask) {
  rrl::RandomEngine rng(7);
  const zoo::FurutaSwingUp furuta;
  const zoo::CompliantSwingUp compliant;
  const zoo::BallBeamRegulation ball;
  for (int k = 0; k < 100; ++k) {
    EXPECT_FALSE(furuta.failed(furuta.initial_state(rng)));
    const Eigen::Vector4d c = compliant.initial_state(rng);
    EXPECT_EQ(c[0], c[2]);  // the spring unloaded
    EXPECT_FALSE(ball.failed(ball.initial_state(rng)));
  }
  EXPECT_EQ(furuta.start_at(furuta.test_angle)[zoo::FurutaSwingUp::kAngle], kPi);
  EXPECT_FALSE(ball.up(ball.start_at(ball.test_angle)));
  EXPECT_FALSE(compliant.up(compliant.start_at(compliant.test_angle)));
}

}  // namespace
