// The lazy eligibility trace (learn/trace.h) against the literal Euler steps of (3.9, 3.10).

#include "rrl/learn/trace.h"

#include <gtest/gtest.h>

#include <random>

namespace rrl {
namespace {

TEST(LazyTdTrace, MatchesTheLiteralUpdateAtEveryStep) {
  // Effective weights after every step, and folded weights after a whole trial, agree with
  // e ← λe + Δt φ, v ← v + c e done densely. The lazy form sums the same terms in another order
  // with factors up to λ^{-r} ≤ 1e4: agreement to 1e-11 relative to the largest weight.
  constexpr double kAgreement = 1e-11;
  std::mt19937 rng(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 199);
  for (double kappa : {0.1, 0.3, 0.05}) {
    const int K = 200;
    const double dt = 0.01, decay = 1.0 - dt / kappa;
    Eigen::MatrixXd w_lazy = Eigen::MatrixXd::Zero(1, K);
    for (int i = 0; i < K; ++i) w_lazy(0, i) = normal(rng);
    Eigen::MatrixXd w_dense = w_lazy;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(K);
    learn::LazyTdTrace trace(K, decay, dt);
    approx::Features phi;
    phi.index.resize(9);
    phi.b.resize(9);
    for (int trial = 0; trial < 3; ++trial) {
      trace.reset();
      e.setZero();
      for (int step = 0; step < 700; ++step) {
        phi.active = 9;
        const int centre = pick(rng);
        for (int j = 0; j < 9; ++j) {
          phi.index[j] = (centre + 3 * j) % K;
          phi.b[j] = std::abs(normal(rng)) / 9;
        }
        const double c = 0.05 * normal(rng);
        e *= decay;
        for (int j = 0; j < phi.active; ++j) e[phi.index[j]] += dt * phi.b[j];
        w_dense.row(0) += c * e.transpose();
        trace.step(phi, c, w_lazy);
        const double scale = w_dense.cwiseAbs().maxCoeff();
        for (int i = 0; i < K; i += 7)
          ASSERT_NEAR(trace.weight(w_lazy, i), w_dense(0, i), kAgreement * scale);
      }
      trace.fold(w_lazy);
      EXPECT_LT((w_lazy - w_dense).cwiseAbs().maxCoeff(),
                kAgreement * w_dense.cwiseAbs().maxCoeff());
    }
  }
}

}  // namespace
}  // namespace rrl
