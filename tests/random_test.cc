// rrl's random numbers (rrl/random.h): their sequence is fixed by rrl's code, equal to what
// libstdc++'s distributions give where the test is built against libstdc++, and distributed as
// they should be.

#include "rrl/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace {

// The C++ standard fixes mt19937_64's 10000th output from a default-constructed engine
// ([rand.predef]); the whole definition of rrl's sequences rests on the engine.
TEST(Random, EngineIsTheStandardOne) {
  rrl::RandomEngine engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
}

// The first draws for seed 1, printed with 17 digits by this implementation when it was written.
// Another toolchain, another standard library or a change of the algorithm that moved any of
// them would move every learned controller.
constexpr double kFirstUniform = -0.73224671197493452;
constexpr double kFirstNormal = -0.1480007443985612;
constexpr double kSecondNormal = -1.1030423944312993;
TEST(Random, FirstDrawsAreFixed) {
  rrl::RandomEngine engine(1);
  EXPECT_EQ(rrl::uniform(engine, -1.0, 1.0), kFirstUniform);
  rrl::StandardNormal normal;
  EXPECT_EQ(normal(engine), kFirstNormal);
  EXPECT_EQ(normal(engine), kSecondNormal);
}

#if defined(__GLIBCXX__)
// Built against libstdc++: the same numbers as its distributions, draw for draw, so the switch
// to rrl's own left every output of a gcc build as it was.
TEST(Random, EqualsLibstdcxxDistributions) {
  rrl::RandomEngine a(42), b(42);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  rrl::StandardNormal own;
  for (int i = 0; i < 200000; ++i) {
    ASSERT_EQ(rrl::uniform(a, -3.0, 3.0), uniform(b)) << "draw " << i;
    ASSERT_EQ(own(a), normal(b)) << "draw " << i;
  }
}
#endif

// 10^6 draws: the sample moments of N(0, 1) within 5 standard errors of 0, 1 and 0 (mean,
// variance, skewness: standard errors 1/sqrt(n), sqrt(2/n), sqrt(6/n)).
TEST(Random, NormalHasTheMomentsOfAStandardNormal) {
  constexpr int n = 1000000;
  rrl::RandomEngine engine(7);
  rrl::StandardNormal normal;
  double s1 = 0, s2 = 0, s3 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = normal(engine);
    s1 += z, s2 += z * z, s3 += z * z * z;
  }
  const double mean = s1 / n, var = s2 / n - mean * mean, skew = s3 / n;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(skew, 0.0, 5.0 * std::sqrt(6.0 / n));
}

// Uniform draws stay in [lo, hi), and each tenth of the interval holds a tenth of 10^6 draws
// within 5 binomial standard errors.
TEST(Random, UniformCoversItsIntervalEvenly) {
  constexpr int n = 1000000;
  rrl::RandomEngine engine(3);
  int bins[10] = {};
  for (int i = 0; i < n; ++i) {
    const double u = rrl::uniform(engine, -2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    ++bins[static_cast<int>((u + 2.0) / 0.5)];
  }
  for (int count : bins) EXPECT_NEAR(count, n / 10.0, 5.0 * std::sqrt(n * 0.1 * 0.9));
}

// The largest 64-bit word maps below 1, not to 1 (x / 2^64 rounds to 1 there).
struct TopWord {
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return max(); }
};
TEST(Random, CanonicalStaysBelowOne) {
  TopWord top;
  EXPECT_EQ(rrl::canonical(top), std::nextafter(1.0, 0.0));
}

}  // namespace
