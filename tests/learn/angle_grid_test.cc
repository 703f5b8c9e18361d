// The angle representation of the swing-up networks (learn/angle_grid.h): "periodic" is the
// recipe unchanged, "bounded" and "wrapped" change only the angle axes, a bounded network tells
// θ = π from θ = -π while a periodic one cannot, and a wrapped one is the bounded one fed the
// wrapped angle.

#include "rrl/learn/angle_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rrl/io/json.h"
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

// Bounded and wrapped: the axes over Plant::periodic() dimensions lose the flag (wrapped: gain
// `wrap`), keep lo, hi, count; the others, the model's control axis and the window radius are
// untouched.
template <class Recipe>
void ExpectOnlyTheAnglesChange(AngleGrid grid) {
  using Plant = typename Recipe::Problem::Plant;
  const NGnetArchitecture recipe = Recipe::architecture();
  const NGnetArchitecture bounded = learn::with_angle_grid<Plant>(recipe, grid);
  const auto angles = Plant::periodic();
  for (auto grids : {&NGnetArchitecture::value_grid, &NGnetArchitecture::model_grid}) {
    const auto& before = recipe.*grids;
    const auto& after = bounded.*grids;
    ASSERT_EQ(after.size(), before.size());
    for (size_t d = 0; d < after.size(); ++d) {
      const bool angle = d < angles.size() && angles[d];
      EXPECT_EQ(after[d].periodic, angle ? false : before[d].periodic) << "axis " << d;
      EXPECT_EQ(after[d].wrap, angle && grid == AngleGrid::kWrapped) << "axis " << d;
      EXPECT_EQ(after[d].lo, before[d].lo);
      EXPECT_EQ(after[d].hi, before[d].hi);
      EXPECT_EQ(after[d].count, before[d].count);
    }
  }
  EXPECT_EQ(bounded.window_radius, recipe.window_radius);
  EXPECT_EQ(learn::angle_grid_of<Plant>(bounded.value_grid), grid);
}

TEST(AngleGrid, BoundedAndWrappedChangeOnlyTheAngleAxes) {
  for (AngleGrid grid : {AngleGrid::kBounded, AngleGrid::kWrapped}) {
    ExpectOnlyTheAnglesChange<recipes::PendulumSwingUpRecipe>(grid);
    ExpectOnlyTheAnglesChange<recipes::CartPoleSwingUpRecipe>(grid);
  }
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
approx::NGnet OddPendulumNetwork(AngleGrid g) {
  const auto recipe = recipes::PendulumSwingUpRecipe::architecture();
  approx::NGnet net(learn::with_angle_grid<plant::Pendulum>(recipe, g).value_grid, 1, 0);
  const approx::Axis& theta = net.axes()[0];
  const int per_theta = net.size() / theta.count;  // θ is axis 0: the slowest index
  for (int k = 0; k < net.size(); ++k) net.weights()(0, k) = theta.center(k / per_theta);
  return net;
}
template <class T>
T Value(const approx::NGnet& net, const T& th) {
  const T x[2] = {th, T(0.0)};
  T out(0.0);
  net.evaluate(x, &out);
  return out;
}

TEST(AngleGrid, BoundedTellsPiFromMinusPi) {
  auto network = OddPendulumNetwork;
  auto value = [](const approx::NGnet& net, double th) { return Value(net, th); };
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

// Wrapped: the bounded network fed θ less whole turns, in [-π, π): equal values (and, through
// Jets, slopes) at θ and θ + 2πk; θ = π is the seam, seen as -π.
TEST(AngleGrid, WrappedIsBoundedFedTheWrappedAngle) {
  constexpr double kRound = 1e-9;  // θ + 2πk - 2πk differs from θ by rounding, a few ulps of 5π
  const approx::NGnet bounded = OddPendulumNetwork(AngleGrid::kBounded);
  const approx::NGnet wrapped = OddPendulumNetwork(AngleGrid::kWrapped);
  for (double th : {-3.0, -1.0, 0.0, 0.4, 2.9, 3.1})
    for (int k : {-2, -1, 0, 1, 2}) {
      const double turned = th + 2 * reward::kPi * k;
      EXPECT_NEAR(Value(wrapped, turned), Value(bounded, th), kRound) << th << " + 2π·" << k;
      using Jet = ceres::Jet<double, 1>;
      const Jet slope_w = Value(wrapped, Jet(turned, 0)), slope_b = Value(bounded, Jet(th, 0));
      EXPECT_NEAR(slope_w.v[0], slope_b.v[0], kRound) << th << " + 2π·" << k;
    }
  EXPECT_NEAR(Value(wrapped, reward::kPi), Value(bounded, -reward::kPi), kRound);
  EXPECT_GT(Value(wrapped, reward::kPi - 1e-6) - Value(wrapped, reward::kPi), 5.0);  // the seam
}

// Controller files: "wrap" is written only on a wrapped axis and read back; a periodic axis
// cannot also be wrapped.
TEST(AngleGrid, WrapInFiles) {
  const approx::NGnet wrapped = OddPendulumNetwork(AngleGrid::kWrapped);
  const nlohmann::json file = io::to_json(wrapped);
  EXPECT_EQ(file["axes"][0]["wrap"], true);
  EXPECT_FALSE(file["axes"][1].contains("wrap"));
  EXPECT_FALSE(io::to_json(OddPendulumNetwork(AngleGrid::kPeriodic))["axes"][0].contains("wrap"));
  const approx::NGnet back = io::ngnet_from_json(file, "test");
  EXPECT_TRUE(back.axes()[0].wrap);
  EXPECT_TRUE(approx::shares_features(back, wrapped));
  EXPECT_FALSE(approx::shares_features(back, OddPendulumNetwork(AngleGrid::kBounded)));
  approx::Axis both{-reward::kPi, reward::kPi, 21, true};
  both.wrap = true;
  EXPECT_THROW(both.validate(), std::invalid_argument);
  nlohmann::json bad = file;
  bad["axes"][0]["periodic"] = true;
  EXPECT_THROW(io::ngnet_from_json(bad, "test"), std::exception);
}

TEST(AngleGrid, NamesAndErrors) {
  EXPECT_EQ(learn::parse_choice<AngleGrid>("periodic", "--angle-grid"), AngleGrid::kPeriodic);
  EXPECT_EQ(learn::parse_choice<AngleGrid>("bounded", "--angle-grid"), AngleGrid::kBounded);
  EXPECT_EQ(learn::parse_choice<AngleGrid>("wrapped", "--angle-grid"), AngleGrid::kWrapped);
  EXPECT_STREQ(learn::choice_name(AngleGrid::kBounded), "bounded");
  EXPECT_THROW(learn::parse_choice<AngleGrid>("wrap", "--angle-grid"), std::invalid_argument);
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
