// The paper's plants linearised at their goals as the game of section 3.3 and the rules that
// follow (problem/linear_game.h): Q from the state reward, γ* against the matched-channel
// closed form, the rule's γ against the paper's hand-picked ones, and the solver's verdict on
// either side of γ*.

#include "rrl/problem/linear_game.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rrl/problem/cart_pole_swing_up.h"
#include "rrl/problem/pendulum_swing_up.h"

namespace rrl {
namespace {

constexpr double kTau = 1.5;  // the pendulum's τ (4.2.1)

TEST(LinearGame, PendulumWeightsFromTheRewardAndCosts) {
  const problem::PendulumSwingUp task;
  const hinf::GameProblem g = problem::linear_game(task, kTau);
  constexpr double kHessian = 1e-6;       // central second differences of cos θ - 1, h = 1e-4
  EXPECT_NEAR(g.Q(0, 0), 0.5, kHessian);  // cos θ - 1 ≈ -θ²/2
  EXPECT_EQ(g.Q(1, 1), 0.0);
  EXPECT_EQ(g.R(0, 0), 0.05);  // R of (A.3)
  EXPECT_DOUBLE_EQ(g.A(1, 0), task.plant.g / task.plant.l);
  // B2 is ∂f/∂w / γ with γ = 0.25: the game at "gamma" = 1 is the task as it is.
  EXPECT_DOUBLE_EQ(g.B2(1, 0), 1.0 / 0.25);
}

// Control and disturbance enter through the same column b (w on θ̈ as u): S = (1/R - 1/γ²) b b',
// so the game ARE has a stabilising solution exactly when γ > √R, whatever A, Q and τ.
TEST(LinearGame, MatchedChannelsGiveTheClosedFormGammaStar) {
  const problem::RobustRule r = problem::robust_rule(problem::PendulumSwingUp{}, kTau);
  constexpr double kBisection = 1e-7;  // critical_gamma's tol 1e-9 relative, plus rounding
  EXPECT_NEAR(r.gamma_star, std::sqrt(0.05), kBisection);
  EXPECT_NEAR(r.gamma, problem::kGammaMargin * std::sqrt(0.05), kBisection);
  // The paper's choices (4.2.1) sit either side of the rule: 0.25 = 1.12 γ*, 0.45 = 2.01 γ*.
  EXPECT_LT(0.25, r.gamma);
  EXPECT_GT(0.45, r.gamma);
  // The torque is unbounded: any constant push is held, and the disturbance is unbounded too.
  EXPECT_TRUE(std::isinf(r.w_hold[0]));
  EXPECT_EQ(r.push_over_hold[0], 0.0);
  EXPECT_TRUE(std::isnan(r.w_max[0]));
}

TEST(LinearGame, SolverAgreesOnEitherSideOfGammaStar) {
  problem::PendulumSwingUp task;
  const problem::RobustRule r = problem::robust_rule(task, kTau);
  task.set_gamma(1.0);
  const hinf::GameProblem g = problem::linear_game(task, kTau);
  const hinf::GameSolution s = hinf::solve_game_riccati(g.with_gamma(r.gamma));
  EXPECT_TRUE(s.game_shifted_hurwitz);
  EXPECT_THROW(hinf::solve_game_riccati(g.with_gamma(0.99 * r.gamma_star)),
               hinf::NoStabilisingSolution);
}

// The cart-pole has no γ: its prices are the saturating costs' d/(2 w_max) (C.9). The rule then
// says how far they could shrink, and that its pushes on ẍ and θ̈ cannot be held with the pole
// exactly upright (the pole must lean).
TEST(LinearGame, CartPoleReportsItsPriceFactorAndNoExactHold) {
  const problem::RobustRule r = problem::robust_rule(problem::CartPoleSwingUp{}, 1.0);
  EXPECT_GT(r.price_factor, 0.0);
  EXPECT_LT(r.price_factor, 1.0);  // the paper's prices are above the breakdown
  EXPECT_EQ(r.gamma_star, 0.0);    // no γ
  ASSERT_EQ(r.w_hold.size(), 2u);
  for (double h : r.w_hold) EXPECT_EQ(h, 0.0);
  for (double w : r.w_max) EXPECT_TRUE(std::isnan(w)) << "no hold, no bound by the rule";
  for (double p : r.push_over_hold) EXPECT_TRUE(std::isnan(p));
}

}  // namespace
}  // namespace rrl
