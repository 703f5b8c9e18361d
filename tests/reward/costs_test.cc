// Control and disturbance costs (3.15, 3.23, C.8-C.10) and the greedy inverses the policies use.

#include "rrl/reward/costs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rrl/io/json.h"
#include "rrl/reward/channel_cost.h"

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

// Both forms of a bounded channel are priced by the same weight near 0 (S''(0) = 2 weight), so
// γ = √weight means the same local price; each greedy action inverts its derivative and stays
// within the bound.
TEST(ChannelCost, BothFormsShareTheSmallSignalPriceAndKeepTheBound) {
  constexpr double kSecondDifference = 1e-5, kInverse = 1e-10;
  for (const auto c :
       {reward::ChannelCost::quadratic(0.3, 2.0), reward::ChannelCost::saturating(0.3, 2.0)}) {
    const double h = 1e-3;
    EXPECT_NEAR((c.cost(h) - 2 * c.cost(0.0) + c.cost(-h)) / (h * h), c.curvature(),
                kSecondDifference);
    EXPECT_EQ(c.curvature(), 0.6);
    for (double a : {-1.9, -0.5, 0.0, 0.7, 1.5}) {
      EXPECT_NEAR(c.greedy(c.derivative(a)), a, kInverse) << a;
      const double e = 1e-6;
      EXPECT_NEAR((c.cost(a + e) - c.cost(a - e)) / (2 * e), c.derivative(a), 1e-5) << a;
    }
    EXPECT_LE(std::abs(c.greedy(1e9)), 2.0);
    EXPECT_LE(std::abs(c.admissible(-7.0)), 2.0);
    EXPECT_TRUE(std::isinf(c.cost(2.5)));
    EXPECT_EQ(c.cost(0.0), 0.0);
  }
  EXPECT_EQ(reward::ChannelCost::quadratic(0.3, 2.0).greedy(100.0), 2.0);       // clipped
  EXPECT_EQ(reward::ChannelCost::saturating(0.3, 2.0).scale(), 2 * 0.3 * 2.0);  // d of (C.9)
}

// The saturating form with d = 2 weight maximum is the cart-pole's SaturatingCost exactly.
TEST(ChannelCost, SaturatingFormIsTheCartPolesCost) {
  const reward::SaturatingCost paper{1.0, 20.0};
  const auto c = reward::ChannelCost::saturating(1.0 / 40.0, 20.0);
  for (double u : {-15.0, 0.3, 12.0}) {
    EXPECT_DOUBLE_EQ(c.cost(u), paper.cost(u));
    EXPECT_DOUBLE_EQ(c.greedy(u), paper.greedy(u));
  }
}

TEST(ChannelCost, StandardLimitAndUnboundedQuadratic) {
  const auto standard =
      reward::ChannelCost::saturating(std::numeric_limits<double>::infinity(), 1.0);
  EXPECT_EQ(standard.greedy(5.0), 0.0);
  EXPECT_EQ(standard.cost(0.0), 0.0);
  const auto paper = reward::ChannelCost::quadratic(0.0625);  // γ = 0.25, no bound: (A.3)
  EXPECT_EQ(paper.greedy(1e6), 1e6 / 0.125);
  EXPECT_NO_THROW(paper.validate());
  EXPECT_THROW(
      reward::ChannelCost::saturating(1.0, std::numeric_limits<double>::infinity()).validate(),
      std::invalid_argument);
  EXPECT_THROW(reward::ChannelCost::quadratic(0.0).validate(), std::invalid_argument);
}

TEST(ChannelCost, JsonRoundTripAndRefusals) {
  for (const auto c : {reward::ChannelCost::quadratic(std::numeric_limits<double>::infinity()),
                       reward::ChannelCost::saturating(0.25, 1.0)}) {
    reward::ChannelCost back;
    io::from_json_checked(io::to_json(c), &back, "test");
    EXPECT_EQ(back.form, c.form);
    EXPECT_EQ(back.weight, c.weight);
    EXPECT_EQ(back.maximum, c.maximum);
  }
  reward::ChannelCost back;
  EXPECT_THROW(io::from_json_checked(
                   io::json{{"type", "channel"}, {"form", "cubic"}, {"weight", 1}, {"maximum", 1}},
                   &back, "test"),
               std::invalid_argument);
  EXPECT_THROW(
      io::from_json_checked(
          io::json{{"type", "channel"}, {"form", "saturating"}, {"weight", 1}, {"maximum", "inf"}},
          &back, "test"),
      std::invalid_argument);
}

}  // namespace
}  // namespace rrl
