// The normalized Gaussian network (appendix D): partition of unity, exact gradient, double/Jet
// agreement, periodic seam, truncated windows against the dense network.

#include "rrl/approx/ngnet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rrl/approx/feature_energy.h"
#include "rrl/autodiff.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "rrl/reward/costs.h"

namespace rrl {
namespace {

// The paper's grids.
std::vector<approx::Axis> PendulumValueGrid() {  // 21×21 over (θ, θ̇)
  return {{-reward::kPi, reward::kPi, 21, true}, {-2 * reward::kPi, 2 * reward::kPi, 21, false}};
}
std::vector<approx::Axis> PendulumModelGrid() {  // 4×4×2 over (θ, θ̇, u)
  return {{-reward::kPi, reward::kPi, 4, true},
          {-2 * reward::kPi, 2 * reward::kPi, 4, false},
          {-10, 10, 2, false}};
}
std::vector<approx::Axis> CartPoleValueGrid() {  // 7×7×21×21 = 21,609
  return {{-3.6, 3.6, 7, false},
          {-3, 3, 7, false},
          {-reward::kPi, reward::kPi, 21, true},
          {-3 * reward::kPi, 3 * reward::kPi, 21, false}};
}
std::vector<approx::Axis> CartPoleModelGrid() {  // 2×2×4×2×4 over (x, v, θ, θ̇, u)
  return {{-3.6, 3.6, 2, false},
          {-3, 3, 2, false},
          {-reward::kPi, reward::kPi, 4, true},
          {-3 * reward::kPi, 3 * reward::kPi, 2, false},
          {-20, 20, 4, false}};
}

Eigen::VectorXd RandomPoint(const std::vector<approx::Axis>& axes, std::mt19937& rng,
                            double overshoot) {
  Eigen::VectorXd x(axes.size());
  for (size_t d = 0; d < axes.size(); ++d) {
    const double span = axes[d].hi - axes[d].lo;
    std::uniform_real_distribution<double> u(axes[d].lo - overshoot * span,
                                             axes[d].hi + overshoot * span);
    x[d] = u(rng);
  }
  return x;
}

void Randomize(approx::NGnet* net, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (int o = 0; o < net->outputs(); ++o)
    for (int k = 0; k < net->size(); ++k) net->weights()(o, k) = n(rng);
}

struct Case {
  const char* name;
  std::vector<approx::Axis> axes;
  int size;
};
std::vector<Case> PaperGrids() {
  return {{"21x21", PendulumValueGrid(), 441},
          {"4x4x2", PendulumModelGrid(), 32},
          {"7x7x21x21", CartPoleValueGrid(), 21609},
          {"2x2x4x2x4", CartPoleModelGrid(), 128}};
}

TEST(NGnet, ServesThePapersGridsAndSumsToOne) {
  // Σ_k b_k(x) = 1 (D.2) everywhere, inside the box and beyond it; rounding over 21,609 terms
  // stays below 1e-12.
  constexpr double kPartitionTolerance = 1e-12;
  std::mt19937 rng(1);
  for (const Case& c : PaperGrids()) {
    approx::NGnet net(c.axes);
    EXPECT_EQ(net.size(), c.size) << c.name;
    auto f = net.make_features();
    for (int t = 0; t < 20; ++t) {
      const Eigen::VectorXd x = RandomPoint(c.axes, rng, 0.2);
      net.features(x.data(), &f);
      EXPECT_EQ(f.active, c.size) << c.name;  // dense: every basis
      double sum = 0.0;
      for (int j = 0; j < f.active; ++j) sum += f.b[j];
      EXPECT_NEAR(sum, 1.0, kPartitionTolerance) << c.name;
      // and the gradient of the partition of unity is zero
      for (int d = 0; d < net.dims(); ++d) {
        double g = 0.0;
        for (int j = 0; j < f.active; ++j) g += f.db[j * net.dims() + d];
        EXPECT_NEAR(g, 0.0, 1e-9) << c.name << " dim " << d;
      }
    }
  }
}

TEST(NGnet, FastPathAgreesWithJetsExactlyInValueAndToRoundingInGradient) {
  // The value parts are the same operations in the same order: equal bit for bit. The gradient
  // of the fast path is the analytic chain rule, the Jet one forward-mode: they agree to
  // rounding, 1e-12 relative to the largest weight times the number of terms.
  constexpr double kGradientAgreement = 1e-11;
  std::mt19937 rng(2);
  for (const Case& c : PaperGrids()) {
    for (int radius : {approx::NGnet::kDense, 3}) {
      approx::NGnet net(c.axes, 1, radius);
      Randomize(&net, rng);
      auto f = net.make_features();
      for (int t = 0; t < 10; ++t) {
        const Eigen::VectorXd x = RandomPoint(c.axes, rng, 0.1);
        net.features(x.data(), &f);
        const double v_fast = net.value(f);
        double v_double;
        net.evaluate(x.data(), &v_double);
        EXPECT_EQ(v_fast, v_double) << c.name;
        std::vector<double> g_fast(net.dims());
        net.gradient(f, g_fast.data());
        const int D = net.dims();
        // Jets of the runtime dimension through a dynamic-size helper
        using J = ceres::Jet<double, 5>;
        std::vector<J> xj(D);
        for (int d = 0; d < D; ++d) xj[d] = J(x[d], d);
        J out;
        net.evaluate(xj.data(), &out);
        EXPECT_EQ(out.a, v_fast) << c.name;
        for (int d = 0; d < D; ++d)
          EXPECT_NEAR(out.v[d], g_fast[d], kGradientAgreement * std::max(1.0, std::abs(g_fast[d])))
              << c.name << " dim " << d;
      }
    }
  }
}

TEST(NGnet, FactoredGradientEqualsTheFullOneBitForBit) {
  // The learner's critic stores ∂φ/∂x factored (Features): the head's gradient and the last
  // axis's β, β' apart. weighted_sums() forms the same products and sums them in the same order
  // as the full layout, so V and ∂V/∂x are equal, not merely close; the features themselves too.
  std::mt19937 rng(8);
  auto grids = PaperGrids();  // and a 6-D grid, beyond the expansions unrolled at compile time
  grids.push_back({"6-D",
                   {{-1, 1, 3, false},
                    {-1, 1, 2, false},
                    {-reward::kPi, reward::kPi, 4, true},
                    {-1, 1, 2, false},
                    {-1, 1, 3, false},
                    {-2, 2, 5, false}},
                   720});
  for (const Case& c : grids) {
    for (int radius : {approx::NGnet::kDense, 4}) {
      approx::NGnet net(c.axes, 1, radius);
      Randomize(&net, rng);
      auto full = net.make_features();
      auto factored = net.make_features();
      factored.factored_gradient = true;
      const int D = net.dims();
      for (int t = 0; t < 10; ++t) {
        const Eigen::VectorXd x = RandomPoint(c.axes, rng, 0.1);
        net.features(x.data(), &full);
        net.features(x.data(), &factored);
        EXPECT_EQ(full.tail, 0) << c.name;
        EXPECT_EQ(factored.tail, full.length[D - 1]) << c.name;
        ASSERT_EQ(factored.active, full.active) << c.name;
        for (int j = 0; j < full.active; ++j) {
          EXPECT_EQ(factored.index[j], full.index[j]) << c.name;
          EXPECT_EQ(factored.b[j], full.b[j]) << c.name;
        }
        std::vector<double> g_full(D), g_factored(D);
        net.gradient(full, g_full.data());
        net.gradient(factored, g_factored.data());
        for (int d = 0; d < D; ++d) EXPECT_EQ(g_factored[d], g_full[d]) << c.name << " dim " << d;
        // A copy is self-contained: it still reads its own gradient after the original moved on.
        const approx::Features copy = factored;
        const Eigen::VectorXd elsewhere = RandomPoint(c.axes, rng, 0.1);
        net.features(elsewhere.data(), &factored);
        std::vector<double> g_copy(D);
        net.gradient(copy, g_copy.data());
        for (int d = 0; d < D; ++d) EXPECT_EQ(g_copy[d], g_full[d]) << c.name << " dim " << d;
        net.features(x.data(), &factored);
        const auto w = [&](int k) { return net.weights()(0, k); };
        std::vector<double> g(D);
        EXPECT_EQ(approx::weighted_sums<0>(factored, D, w, g.data()), net.value(full)) << c.name;
        // Values only: the layout falls back to full (tail 0), the values unchanged.
        net.features(x.data(), &factored, false);
        EXPECT_EQ(factored.tail, 0) << c.name;
        EXPECT_EQ(net.value(factored), net.value(full)) << c.name;
      }
    }
  }
}

TEST(NGnet, GradientMatchesCentralDifferences) {
  // h = 1e-6 against bases of width ≥ 0.3: truncation ~h²/σ³ ≈ 1e-11, rounding ~ε/h ≈ 1e-10.
  constexpr double kStep = 1e-6;
  constexpr double kTolerance = 1e-6;
  std::mt19937 rng(3);
  for (const Case& c : PaperGrids()) {
    approx::NGnet net(c.axes, 1, 4);
    Randomize(&net, rng);
    auto f = net.make_features();
    for (int t = 0; t < 10; ++t) {
      Eigen::VectorXd x = RandomPoint(c.axes, rng, 0.0);
      net.features(x.data(), &f);
      std::vector<double> g(net.dims());
      net.gradient(f, g.data());
      for (int d = 0; d < net.dims(); ++d) {
        Eigen::VectorXd xp = x, xm = x;
        xp[d] += kStep;
        xm[d] -= kStep;
        const double fd = (net(xp.data()) - net(xm.data())) / (2 * kStep);
        EXPECT_NEAR(g[d], fd, kTolerance * std::max(1.0, std::abs(fd))) << c.name << " dim " << d;
      }
    }
  }
}

TEST(NGnet, PeriodicAxisIsContinuousAcrossTheSeam) {
  // θ = π - ε and θ = -π + ε are 2ε apart on the circle: V and ∂V/∂x differ by O(ε·max|∂²V|).
  constexpr double kEpsilon = 1e-9;
  constexpr double kSeamTolerance = 1e-6;
  std::mt19937 rng(4);
  approx::NGnet net(PendulumValueGrid());
  Randomize(&net, rng);
  auto fa = net.make_features(), fb = net.make_features();
  for (double rate : {-5.0, 0.0, 2.0}) {
    const double a[2] = {reward::kPi - kEpsilon, rate};
    const double b[2] = {-reward::kPi + kEpsilon, rate};
    net.features(a, &fa);
    net.features(b, &fb);
    EXPECT_NEAR(net.value(fa), net.value(fb), kSeamTolerance);
    double ga[2], gb[2];
    net.gradient(fa, ga);
    net.gradient(fb, gb);
    EXPECT_NEAR(ga[0], gb[0], kSeamTolerance);
    EXPECT_NEAR(ga[1], gb[1], kSeamTolerance);
    // and a whole turn later, the same value (θ is not wrapped by the caller)
    const double c[2] = {reward::kPi - kEpsilon + 4 * reward::kPi, rate};
    EXPECT_NEAR(net(c), net.value(fa), 1e-12);
  }
}

TEST(NGnet, TruncatedWindowsMatchTheDenseNetwork) {
  // Neglected per-axis factors are below exp(-(r + 1/2)²) of the nearest: r = 4 gives 1.6e-9 per
  // axis; with |W| ~ 1 (normal weights) the value and gradient errors stay below 1e-7.
  constexpr double kWindowTolerance = 1e-7;
  std::mt19937 rng(5);
  for (const Case& c : PaperGrids()) {
    approx::NGnet dense(c.axes, 1, approx::NGnet::kDense);
    Randomize(&dense, rng);
    approx::NGnet windowed(c.axes, 1, 4);
    windowed.weights() = dense.weights();
    auto fd = dense.make_features(), fw = windowed.make_features();
    for (int t = 0; t < 20; ++t) {
      const Eigen::VectorXd x = RandomPoint(c.axes, rng, 0.1);
      dense.features(x.data(), &fd);
      windowed.features(x.data(), &fw);
      EXPECT_NEAR(dense.value(fd), windowed.value(fw), kWindowTolerance) << c.name;
      std::vector<double> gd(c.axes.size()), gw(c.axes.size());
      dense.gradient(fd, gd.data());
      windowed.gradient(fw, gw.data());
      for (size_t d = 0; d < gd.size(); ++d) EXPECT_NEAR(gd[d], gw[d], kWindowTolerance) << c.name;
    }
  }
  approx::NGnet w(CartPoleValueGrid(), 1, 4);
  auto f = w.make_features();
  const double x[4] = {0.1, 0.2, 0.3, 0.4};
  w.features(x, &f);
  EXPECT_EQ(f.active, 7 * 7 * 9 * 9);  // 3,969 of 21,609 bases
}

TEST(NGnet, StaysFiniteFarOutsideTheBox) {
  // exp(-z²) underflows to 0 beyond z ≈ 27 grid spacings; the activations are scaled by the
  // nearest basis, so the network stays a partition of unity (it extends like a sigmoid, D.2)
  // and its gradient vanishes, for any window.
  for (int radius : {approx::NGnet::kDense, 4}) {
    approx::NGnet net(PendulumValueGrid(), 1, radius);
    for (int k = 0; k < net.size(); ++k) net.weights()(0, k) = k % 7;
    auto f = net.make_features();
    for (double rate : {-1e3, -60.0, 45.0, 1e6, 1e12, -1e300}) {
      const double x[2] = {0.3, rate};
      net.features(x, &f);
      double sum = 0.0;
      for (int j = 0; j < f.active; ++j) sum += f.b[j];
      EXPECT_NEAR(sum, 1.0, 1e-12) << rate;
      double g[2];
      net.gradient(f, g);
      EXPECT_TRUE(std::isfinite(net.value(f)) && std::isfinite(g[0]) && std::isfinite(g[1]))
          << rate;
      EXPECT_NEAR(g[1], 0.0, 1e-9) << rate;
    }
  }
}

TEST(NGnet, HugeAnglesWrapWithoutOverflow) {
  // A periodic axis reduces x modulo the period in double before any int cast: angles far
  // beyond an int's range of grid cells still give a finite partition of unity, and an angle
  // of whole periods (exact in double) gives the same features as its representative.
  approx::NGnet net(PendulumValueGrid(), 1, 4);
  auto f = net.make_features();
  for (double angle : {4e10, -3e15, 1e200, -1e300}) {
    const double x[2] = {angle, 0.5};
    net.features(x, &f);
    double sum = 0.0;
    for (int j = 0; j < f.active; ++j) sum += f.b[j];
    EXPECT_NEAR(sum, 1.0, 1e-12) << angle;
    for (int j = 0; j < f.active; ++j) {
      EXPECT_GE(f.index[j], 0) << angle;
      EXPECT_LT(f.index[j], net.size()) << angle;
    }
  }
  const double period = 2 * M_PI;
  auto g = net.make_features();
  const double base[2] = {0.7, 0.5}, shifted[2] = {0.7 + 1024 * period, 0.5};
  net.features(base, &f);
  net.features(shifted, &g);
  ASSERT_EQ(f.active, g.active);
  for (int j = 0; j < f.active; ++j) {
    EXPECT_EQ(f.index[j], g.index[j]);
    EXPECT_NEAR(f.b[j], g.b[j], 1e-9);  // 0.7 + 1024·2π carries ~1e-12 rad of rounding
  }
}

TEST(NGnet, SharesFeaturesOnlyWithTheSameGridAndWindow) {
  // The learner lets an actor read the critic's features when this says they are the same.
  const approx::NGnet a(PendulumValueGrid(), 1, 4), b(PendulumValueGrid(), 2, 4);
  EXPECT_TRUE(approx::shares_features(a, b));  // the number of outputs does not matter
  EXPECT_FALSE(approx::shares_features(a, approx::NGnet(PendulumValueGrid(), 1, 3)));
  auto axes = PendulumValueGrid();
  axes[1].count = 19;
  EXPECT_FALSE(approx::shares_features(a, approx::NGnet(axes, 1, 4)));
  axes = PendulumValueGrid();
  axes[0].periodic = !axes[0].periodic;
  EXPECT_FALSE(approx::shares_features(a, approx::NGnet(axes, 1, 4)));
  auto fa = a.make_features(), fb = b.make_features();
  const double x[2] = {1.2, -0.7};
  a.features(x, &fa);
  b.features(x, &fb);
  ASSERT_EQ(fa.active, fb.active);
  for (int j = 0; j < fa.active; ++j) {
    EXPECT_EQ(fa.index[j], fb.index[j]);
    EXPECT_EQ(fa.b[j], fb.b[j]);
  }
}

TEST(NGnet, MeanFeatureEnergyIsTheMeanOfTheFullNetworksPhiSquared) {
  // approx::mean_feature_energy multiplies per-axis means of Σβ² (the product form of b_k); a
  // sample of 4000 uniform points of the full network must agree within its sampling error
  // (below 0.002 for these grids). Grids: the pendulum's 21×21 critic (0.162), the cart-pole's
  // 7×7×21×21 (0.029), and a bounded 3-axis grid.
  constexpr double kSamplingTolerance = 0.004;
  auto sampled_energy = [](const std::vector<approx::Axis>& axes) {
    std::mt19937 rng(2);
    approx::NGnet net(axes, 1, learn::kDefaultWindowRadius);
    auto f = net.make_features();
    double sum = 0.0;
    constexpr int kPoints = 4000;
    for (int t = 0; t < kPoints; ++t) {
      const Eigen::VectorXd x = RandomPoint(axes, rng, 0.0);
      net.features(x.data(), &f, false);
      for (int j = 0; j < f.active; ++j) sum += f.b[j] * f.b[j];
    }
    return sum / kPoints;
  };
  const auto pendulum = recipes::PendulumSwingUpRecipe::architecture().value_grid;
  const auto cart_pole = recipes::CartPoleSwingUpRecipe::architecture().value_grid;
  const std::vector<approx::Axis> bounded = {
      {-3, 3, 21, false}, {-6, 6, 21, false}, {-2, 2, 7, false}};
  for (const auto& axes : {pendulum, cart_pole, bounded})
    EXPECT_NEAR(approx::mean_feature_energy(axes, learn::kDefaultWindowRadius),
                sampled_energy(axes), kSamplingTolerance);
  EXPECT_NEAR(approx::mean_feature_energy(pendulum, learn::kDefaultWindowRadius), 0.162, 0.001);
  EXPECT_NEAR(approx::mean_feature_energy(cart_pole, learn::kDefaultWindowRadius), 0.029, 0.001);
}

TEST(NGnet, MeanFeatureEnergyOfAPeriodicAxisIsItsMeanOverOnePeriod) {
  // A periodic axis' Σβ² has the period of its spacing, so the mean over any whole number of
  // cells is the same: the midpoint rule over 21 cells equals one over a single cell of the
  // same axis shifted, to rounding; and a finer rule changes it by less than 1e-12.
  const approx::Axis axis{-reward::kPi, reward::kPi, 21, true};
  const double e = approx::mean_axis_energy(axis, learn::kDefaultWindowRadius);
  approx::NGnet line({axis}, 1, learn::kDefaultWindowRadius);
  auto f = line.make_features();
  double fine = 0.0;
  constexpr int kFine = 10000;
  for (int p = 0; p < kFine; ++p) {
    const double x = axis.lo + (p + 0.5) * axis.spacing() / kFine;  // one cell, finely
    line.features(&x, &f, false);
    for (int j = 0; j < f.active; ++j) fine += f.b[j] * f.b[j];
  }
  EXPECT_NEAR(e, fine / kFine, 1e-12);
  // More centres over the same range: the same per-cell shape, so the same mean.
  EXPECT_NEAR(approx::mean_axis_energy({-reward::kPi, reward::kPi, 42, true}, 4), e, 1e-12);
}

TEST(NGnet, CartPoleCriticHasLessFeatureEnergyThanThePendulums) {
  // The reason the cart-pole learns with η = 100 (CartPoleSwingUpRecipe::default_settings): a TD
  // step moves V(x) by η κ δ |φ(x)|², and E|φ|² is 0.162 for the pendulum's critic but 0.029 for
  // the cart-pole's (each axis contributes Σ_j β_j² ≈ 0.4 with widths equal to the spacing).
  // η E|φ|²: pendulum 10 × 0.162 = 1.6; cart-pole 20 × 0.029 = 0.58 as printed, 100 × 0.029 = 2.9.
  const double pendulum = approx::mean_feature_energy(
      recipes::PendulumSwingUpRecipe::architecture().value_grid, learn::kDefaultWindowRadius);
  const double cart_pole = approx::mean_feature_energy(
      recipes::CartPoleSwingUpRecipe::architecture().value_grid, learn::kDefaultWindowRadius);
  EXPECT_LT(20.0 * cart_pole, 0.5 * 10.0 * pendulum);
  EXPECT_GT(
      recipes::CartPoleSwingUpRecipe::default_settings(learn::Scheme::kValueGradientStandard).eta *
          cart_pole,
      10.0 * pendulum);
}

TEST(NGnet, RejectsBadGrids) {
  EXPECT_THROW(approx::NGnet({{0.0, 1.0, 0, false}}), std::invalid_argument);
  EXPECT_THROW(approx::NGnet({{1.0, 1.0, 3, false}}), std::invalid_argument);
  EXPECT_THROW(approx::NGnet(std::vector<approx::Axis>{}), std::invalid_argument);
  EXPECT_THROW(approx::NGnet({{0.0, 1.0, 3, false}}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace rrl
