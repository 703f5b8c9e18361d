#pragma once
/// \file
/// rrl's random numbers, defined here rather than by the standard library. The engine is
/// std::mt19937_64, whose sequence the C++ standard fixes; the distributions over it
/// (std::uniform_real_distribution, std::normal_distribution) it leaves to each library, and
/// libstdc++ and libc++ give different numbers for the same seed. So the learners, the tasks'
/// start states and `evaluate` draw through these, which follow libstdc++ 12's algorithms step
/// for step: the outputs of gcc builds stayed as they were, and a clang/libc++ build gives the
/// same controllers (scripts/cross_toolchain.sh; README, "What is reproducible").

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace rrl {

/// The engine of every learner and test draw.
using RandomEngine = std::mt19937_64;

/// A uniform double in [0, 1) from one 64-bit draw: x / 2^64, rounded to the nearest double,
/// and the largest double below 1 where that rounding reaches 1.
template <class Engine>
double canonical(Engine& engine) {
  static_assert(Engine::min() == 0 && Engine::max() == std::numeric_limits<std::uint64_t>::max(),
                "rrl::canonical takes an engine of full 64-bit words (rrl::RandomEngine)");
  const double u = static_cast<double>(engine()) / 18446744073709551616.0;  // 2^64
  return u < 1.0 ? u : std::nextafter(1.0, 0.0);
}

/// A uniform double in [lo, hi): canonical * (hi - lo) + lo.
template <class Engine>
double uniform(Engine& engine, double lo, double hi) {
  return canonical(engine) * (hi - lo) + lo;
}

/// Standard normal draws by Marsaglia's polar method: a pair (x, y) uniform in the unit disc
/// gives two independent normals; y·m is returned first and x·m kept for the next call,
/// m = sqrt(-2 ln r² / r²).
class StandardNormal {
 public:
  template <class Engine>
  double operator()(Engine& engine) {
    if (has_saved_) {
      has_saved_ = false;
      return saved_;
    }
    double x, y, r2;
    do {
      x = 2.0 * canonical(engine) - 1.0;
      y = 2.0 * canonical(engine) - 1.0;
      r2 = x * x + y * y;
    } while (r2 > 1.0 || r2 == 0.0);
    const double m = std::sqrt(-2.0 * std::log(r2) / r2);
    saved_ = x * m;
    has_saved_ = true;
    return y * m;
  }

 private:
  double saved_ = 0.0;
  bool has_saved_ = false;
};

}  // namespace rrl
