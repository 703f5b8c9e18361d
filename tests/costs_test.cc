// Control and disturbance costs (3.15, 3.23, C.8-C.10) and the greedy inverses the policies use.

#include "rrl/reward/costs.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rrl {
namespace {

TEST(Sigmoid, SaturatesAtOneWithUnitSlope) {
  EXPECT_EQ(reward::sigmoid(0.0), 0.0);
  EXPECT_NEAR((reward::sigmoid(1e-6) - reward::sigmoid(-1e-6)) / 2e-6, 1.0, 1e-9);  // s'(0) = 1
  EXPECT_NEAR(reward::sigmoid(1e9), 1.0, 1e-8);
  EXPECT_NEAR(reward::sigmoid(-1e9), -1.0, 1e-8);
  for (double y : {-0.9, -0.3, 0.0, 0.5, 0.99})
    EXPECT_NEAR(reward::sigmoid(reward::sigmoid_inverse(y)), y, 1e-14);
}

TEST(QuadraticCost, GreedyInvertsTheDerivative) {
  const reward::QuadraticCost c{0.05};  // R of section 4.2
  for (double u : {-3.0, 0.0, 1.5}) EXPECT_NEAR(c.greedy(c.derivative(u)), u, 1e-14);
  EXPECT_EQ(c.cost(2.0), 0.2);
  const reward::QuadraticCost standard{std::numeric_limits<double>::infinity()};  // γ = ∞
  EXPECT_EQ(standard.greedy(5.0), 0.0);
  EXPECT_EQ(standard.cost(0.0), 0.0);
}

TEST(SaturatingCost, DerivativeGreedyAndSmallSignalLimit) {
  const reward::SaturatingCost c{1.0, 20.0};  // c = 1, u_max = 20 N (appendix C)
  for (double u : {-19.0, -5.0, 0.0, 3.0, 15.0}) {
    EXPECT_NEAR(c.greedy(c.derivative(u)), u, 1e-11);
    const double h = 1e-5;
    EXPECT_NEAR((c.cost(u + h) - c.cost(u - h)) / (2 * h), c.derivative(u), 1e-6) << u;
  }
  EXPECT_EQ(c.cost(0.0), 0.0);
  // S(u) ≈ c u²/(2 u_max) for |u| ≪ u_max; the next term is (πu/(2u_max))²/6 ≈ 1e-5 relative
  EXPECT_NEAR(c.cost(0.1), 0.1 * 0.1 / 40.0, 1e-8);
  EXPECT_LE(std::abs(c.greedy(1e6)), 20.0);
  EXPECT_GT(std::abs(c.greedy(1e6)), 19.99);
  EXPECT_TRUE(std::isinf(c.cost(20.0)));
}

}  // namespace
}  // namespace rrl
