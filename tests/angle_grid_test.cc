// The angle representation of the swing-up networks (learn/angle_grid.h): "periodic" is the
// recipe unchanged, "bounded" changes only the angle axes, and a bounded network tells θ = π
// from θ = -π while a periodic one cannot.

#include "rrl/learn/angle_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"

namespace rrl {
namespace {

using learn::AngleGrid;
using learn::NGnetArchitecture;

// Axis fields are copied, not computed: equal means equal to the last bit.
void ExpectSameAxes(const std::vector<approx::Axis>& a, const std::vector<approx::Axis>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t d = 0; d < a.size(); ++d) {
    EXPECT_EQ(a[d].lo, b[d].lo) << "axis " << d;
    EXPECT_EQ(a[d].hi, b[d].hi) << "axis " << d;
    EXPECT_EQ(a[d].count, b[d].count) << "axis " << d;
    EXPECT_EQ(a[d].periodic, b[d].periodic) << "axis " << d;
  }
}

template <class Recipe>
void ExpectPeriodicIsTheRecipe() {
  using Plant = typename Recipe::Problem::Plant;
  const NGnetArchitecture recipe = Recipe::architecture();
  const NGnetArchitecture same = learn::with_angle_grid<Plant>(recipe, AngleGrid::kPeriodic);
  ExpectSameAxes(same.value_grid, recipe.value_grid);
  ExpectSameAxes(same.model_grid, recipe.model_grid);
  EXPECT_EQ(same.window_radius, recipe.window_radius);
  EXPECT_EQ(learn::angle_grid_of<Plant>(same.value_grid), AngleGrid::kPeriodic);
}

TEST(AngleGrid, PeriodicIsTheRecipeUnchanged) {
  ExpectPeriodicIsTheRecipe<recipes::PendulumSwingUpRecipe>();
  ExpectPeriodicIsTheRecipe<recipes::CartPoleSwingUpRecipe>();
}

// Bounded: the axes over Plant::periodic() dimensions lose the flag, keep lo, hi, count; the
// others, the model's control axis and the window radius are untouched.
template <class Recipe>
void ExpectBoundedChangesOnlyTheAngles() {
  using Plant = typename Recipe::Problem::Plant;
  const NGnetArchitecture recipe = Recipe::architecture();
  const NGnetArchitecture bounded = learn::with_angle_grid<Plant>(recipe, AngleGrid::kBounded);
  const auto angles = Plant::periodic();
  for (auto grids : {&NGnetArchitecture::value_grid, &NGnetArchitecture::model_grid}) {
    const auto& before = recipe.*grids;
    const auto& after = bounded.*grids;
    ASSERT_EQ(after.size(), before.size());
    for (size_t d = 0; d < after.size(); ++d) {
      const bool angle = d < angles.size() && angles[d];
      EXPECT_EQ(after[d].periodic, angle ? false : before[d].periodic) << "axis " << d;
      EXPECT_EQ(after[d].lo, before[d].lo);
      EXPECT_EQ(after[d].hi, before[d].hi);
      EXPECT_EQ(after[d].count, before[d].count);
    }
  }
  EXPECT_EQ(bounded.window_radius, recipe.window_radius);
  EXPECT_EQ(learn::angle_grid_of<Plant>(bounded.value_grid), AngleGrid::kBounded);
}

TEST(AngleGrid, BoundedChangesOnlyTheAngleAxes) {
  ExpectBoundedChangesOnlyTheAngles<recipes::PendulumSwingUpRecipe>();
  ExpectBoundedChangesOnlyTheAngles<recipes::CartPoleSwingUpRecipe>();
}

// The bounded θ axis has its 21 centres over [-π, π] with both ends included.
TEST(AngleGrid, BoundedCentresIncludeBothEnds) {
  constexpr double kUlp = 1e-12;  // lo + i·spacing rounds; no more than a few ulps of π
  const auto a = learn::with_angle_grid<plant::CartPole>(
      recipes::CartPoleSwingUpRecipe::architecture(), AngleGrid::kBounded);
  const approx::Axis& theta = a.value_grid[problem::CartPoleSwingUp::kAngle];
  ASSERT_EQ(theta.count, 21);
  EXPECT_NEAR(theta.center(0), -reward::kPi, kUlp);
  EXPECT_NEAR(theta.center(20), reward::kPi, kUlp);
  EXPECT_NEAR(theta.spacing(), 2 * reward::kPi / 20, kUlp);
}

// V(θ) = Σ w_i b_i(θ) with w_i = c_i (the centre of basis i), an odd function of θ as a
// symmetric learned V's slope is: periodic, V(π) = V(-π) and ∂V/∂θ(π) is the same from both
// sides; bounded, V(π) ≈ π and V(-π) ≈ -π, and beyond π the value stays near the edge weight.
TEST(AngleGrid, BoundedTellsPiFromMinusPi) {
  using Plant = plant::Pendulum;
  const auto recipe = recipes::PendulumSwingUpRecipe::architecture();
  auto network = [&](AngleGrid g) {
    approx::NGnet net(learn::with_angle_grid<Plant>(recipe, g).value_grid, 1, 0);
    const approx::Axis& theta = net.axes()[0];
    const int per_theta = net.size() / theta.count;  // θ is axis 0: the slowest index
    for (int k = 0; k < net.size(); ++k) net.weights()(0, k) = theta.center(k / per_theta);
    return net;
  };
  auto value = [](const approx::NGnet& net, double th) {
    const double x[2] = {th, 0.0};
    double out = 0.0;
    net.evaluate(x, &out);
    return out;
  };
  constexpr double kSeam = 1e-9;  // the periodic network at π and -π: the same point
  const approx::NGnet periodic = network(AngleGrid::kPeriodic);
  EXPECT_NEAR(value(periodic, reward::kPi), value(periodic, -reward::kPi), kSeam);

  // Bounded: the end bases dominate at the ends (neighbours one spacing away weigh e^-1, so
  // the value is pulled in from ±π by about a third of a spacing, 0.1 rad).
  constexpr double kEdge = 0.15;
  const approx::NGnet bounded = network(AngleGrid::kBounded);
  EXPECT_NEAR(value(bounded, reward::kPi), reward::kPi, kEdge);
  EXPECT_NEAR(value(bounded, -reward::kPi), -reward::kPi, kEdge);
  EXPECT_GT(value(bounded, reward::kPi) - value(bounded, -reward::kPi), 5.0);
  // Fed unwrapped, θ = 3π is past the last centre: the value is the edge weight, not V(π).
  constexpr double kFar = 1e-6;  // 3π is 20 spacings past π, the next centre 21: weight e^-41
  EXPECT_NEAR(value(bounded, 3 * reward::kPi), reward::kPi, kFar);
}

TEST(AngleGrid, NamesAndErrors) {
  EXPECT_EQ(learn::parse_choice<AngleGrid>("periodic", "--angle-grid"), AngleGrid::kPeriodic);
  EXPECT_EQ(learn::parse_choice<AngleGrid>("bounded", "--angle-grid"), AngleGrid::kBounded);
  EXPECT_STREQ(learn::choice_name(AngleGrid::kBounded), "bounded");
  EXPECT_THROW(learn::parse_choice<AngleGrid>("wrapped", "--angle-grid"), std::invalid_argument);
  // A grid whose angle axis is already not periodic is not a recipe this function knows.
  NGnetArchitecture odd = recipes::PendulumSwingUpRecipe::architecture();
  odd.value_grid[0].periodic = false;
  EXPECT_THROW(learn::with_angle_grid<plant::Pendulum>(odd, AngleGrid::kBounded),
               std::invalid_argument);
  NGnetArchitecture short_grid = recipes::CartPoleSwingUpRecipe::architecture();
  short_grid.value_grid.resize(2);
  EXPECT_THROW(learn::with_angle_grid<plant::CartPole>(short_grid, AngleGrid::kPeriodic),
               std::invalid_argument);
}

}  // namespace
}  // namespace rrl
