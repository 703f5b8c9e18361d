// Tests of rrl/hinf/game_riccati.h: game Riccati solvers, critical gamma, H-infinity norms.

#include "rrl/hinf/game_riccati.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

namespace {

using Eigen::MatrixXd;
using rrl::hinf::GameProblem;
using rrl::hinf::NoStabilisingSolution;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Relative agreement of a scalar P with its closed form (a few ulps of a well-conditioned root).
constexpr double kScalarRelTol = 1e-12;
// Required relative Riccati residual of every accepted solution (the brief's bound).
constexpr double kResidualTol = 1e-10;
// Required relative Frobenius agreement of the Schur and sign-function solutions.
constexpr double kMethodAgreementTol = 1e-9;
// P counts as PSD if min eig >= -kPsdTestTol * ||P||_F (rounding level).
constexpr double kPsdTestTol = 1e-12;
// Relative distance from gamma* at which solvability must already be decided correctly.
constexpr double kGammaMargin = 1e-3;
// Bisection tolerance used for gamma* in the tests (well inside kGammaMargin).
constexpr double kBisectionTol = 1e-9;
// Agreement of critical_gamma with a closed-form gamma* (bisection tolerance plus slack).
constexpr double kClosedFormGammaTol = 1e-7;
// hinf_norm accuracy requested from the function in the tests.
constexpr double kHinfTol = 1e-12;
// Agreement of hinf_norm with exact values (requested tolerance plus rounding slack).
constexpr double kHinfExactTol = 1e-10;
// Agreement of hinf_norm with a refined dense frequency sweep (the brief's bound).
constexpr double kSweepTol = 1e-6;
// Slack allowed in "closed-loop norm <= gamma" (the norm's own relative accuracy).
constexpr double kNormBoundSlack = 1e-9;

std::string str(const MatrixXd& M) {
  std::ostringstream os;
  os.precision(12);
  os << M.format(
      Eigen::IOFormat(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]"));
  return os.str();
}

GameProblem scalar_problem(double a, double b1, double b2, double q, double r, double gamma,
                           double tau) {
  GameProblem p;
  p.A = MatrixXd::Constant(1, 1, a);
  p.B1 = MatrixXd::Constant(1, 1, b1);
  p.B2 = MatrixXd::Constant(1, 1, b2);
  p.Q = MatrixXd::Constant(1, 1, q);
  p.R = MatrixXd::Constant(1, 1, r);
  p.gamma = gamma;
  p.tau = tau;
  return p;
}

// The paper's linear pendulum: g = 9.8, l = 1, m = 1, mu = 0.01.
GameProblem pendulum_problem() {
  const double g = 9.8, l = 1.0, m = 1.0, mu = 0.01;
  GameProblem p;
  p.A.resize(2, 2);
  p.A << 0, 1, g / l, -mu / (m * l * l);
  p.B1.resize(2, 1);
  p.B1 << 0, 1 / (m * l * l);
  p.B2.resize(2, 1);
  p.B2 << 0, 1;
  p.Q = Eigen::Vector2d(0.5, 0).asDiagonal();
  p.R = MatrixXd::Identity(1, 1);
  p.gamma = 1.5;
  p.tau = 1.0;
  return p;
}

// A random (generically stabilisable) problem with a fixed seed; gamma is left at 1.
GameProblem random_problem(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const auto rnd = [&](int r, int c) {
    MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = normal(rng);
    return M;
  };
  const int n = 2 + static_cast<int>(seed % 5);         // 2..6
  const int m = 1 + static_cast<int>((seed / 5) % 3);   // 1..3
  const int l = 1 + static_cast<int>((seed / 15) % 3);  // 1..3
  const double taus[] = {0.5, 2.0, kInf};
  GameProblem p;
  p.A = rnd(n, n);
  p.B1 = rnd(n, m);
  p.B2 = rnd(n, l);
  const MatrixXd M = rnd(n, 1 + static_cast<int>(seed % n));  // Q of rank 1..n
  p.Q = M * M.transpose();
  const MatrixXd N = rnd(m, m);
  p.R = N * N.transpose() + 0.5 * MatrixXd::Identity(m, m);
  p.tau = taus[seed % 3];
  return p;
}

double rel_diff(const MatrixXd& X, const MatrixXd& Y) { return (X - Y).norm() / Y.norm(); }

void expect_good_solution(const GameProblem& p, const rrl::hinf::GameSolution& s) {
  EXPECT_LT(s.residual, kResidualTol);
  EXPECT_GE(s.min_eig_P, -kPsdTestTol * s.P.norm());
  EXPECT_TRUE(s.game_shifted_hurwitz);
  EXPECT_LT(s.max_re_game_shifted, 0.0);
  EXPECT_EQ((s.P - s.P.transpose()).norm(), 0.0);
  EXPECT_LT(rrl::hinf::analyse_game_solution(p, s.P).residual, kResidualTol);
}

// ------------------------------------------------------------------------------------------
// Scalar case: -s p^2 + 2 a_s p + q = 0, stabilising root p = q / (sqrt(a_s^2 + s q) - a_s).

struct ScalarCase {
  double a, b1, b2, q, r, gamma, tau;
};

const std::vector<ScalarCase> kScalarCases = {
    {1.0, 1.0, 1.0, 1.0, 1.0, 2.0, kInf},   // unstable plant, s > 0
    {-1.0, 0.5, 1.0, 2.0, 3.0, 1.0, 1.0},   // stable plant, s < 0
    {0.3, 2.0, 0.5, 0.1, 0.7, 5.0, 0.25},   // discount makes a_s stable
    {-2.0, 1.0, 2.0, 4.0, 1.0, 2.0, kInf},  // s = 0 exactly
};

TEST(HinfScalar, MatchesClosedForm) {
  for (const auto& c : kScalarCases) {
    const GameProblem p = scalar_problem(c.a, c.b1, c.b2, c.q, c.r, c.gamma, c.tau);
    const double as = c.a - (std::isinf(c.tau) ? 0.0 : 0.5 / c.tau);
    const double s = c.b1 * c.b1 / c.r - c.b2 * c.b2 / (c.gamma * c.gamma);
    const double p_exact = c.q / (std::sqrt(as * as + s * c.q) - as);
    const auto sol = rrl::hinf::solve_game_riccati(p);
    EXPECT_NEAR(sol.P(0, 0), p_exact, kScalarRelTol * p_exact) << "a = " << c.a;
    EXPECT_NEAR(sol.K_u(0, 0), -c.b1 * p_exact / c.r, kScalarRelTol * p_exact);
    EXPECT_NEAR(sol.K_w(0, 0), c.b2 * p_exact / (c.gamma * c.gamma), kScalarRelTol * p_exact);
    EXPECT_NEAR(sol.max_re_game_shifted, -std::sqrt(as * as + s * c.q), 1e-12);
    expect_good_solution(p, sol);
    const MatrixXd P_sign = rrl::hinf::solve_game_riccati_sign(p);
    EXPECT_NEAR(P_sign(0, 0), p_exact, kMethodAgreementTol * p_exact);
  }
}

TEST(HinfScalar, CriticalGammaMatchesClosedForm) {
  for (const auto& c : kScalarCases) {
    const GameProblem p = scalar_problem(c.a, c.b1, c.b2, c.q, c.r, c.gamma, c.tau);
    const double as = c.a - (std::isinf(c.tau) ? 0.0 : 0.5 / c.tau);
    // a_s < 0: gamma* where a_s^2 + s q = 0; a_s >= 0: gamma* where s = 0.
    const double denom = c.b1 * c.b1 / c.r + (as < 0 ? as * as / c.q : 0.0);
    const double g_exact = std::abs(c.b2) / std::sqrt(denom);
    const double g = rrl::hinf::critical_gamma(p, 0.0, 1.0, kBisectionTol);
    EXPECT_NEAR(g, g_exact, kClosedFormGammaTol * g_exact) << "a = " << c.a;
  }
}

// ------------------------------------------------------------------------------------------
// The paper's pendulum.

TEST(HinfPendulum, SolutionIsStabilisingAndAccurate) {
  const GameProblem p = pendulum_problem();
  const auto s = rrl::hinf::solve_game_riccati(p);
  expect_good_solution(p, s);
  EXPECT_LT(s.residual, kResidualTol);
  EXPECT_TRUE(s.control_hurwitz);
  EXPECT_LT(rel_diff(rrl::hinf::solve_game_riccati_sign(p), s.P), kMethodAgreementTol);
  const double norm = rrl::hinf::closed_loop_hinf_norm(p, s.K_u);
  EXPECT_LE(norm, p.gamma * (1 + kNormBoundSlack));
  const double g_star = rrl::hinf::critical_gamma(p, 0.0, 1.0, kBisectionTol);
  // B1 = B2 here, so S = (1 - gamma^-2) B1 B1' and gamma* = 1 exactly.
  EXPECT_NEAR(g_star, 1.0, kClosedFormGammaTol);

  ::testing::Test::RecordProperty("P", str(s.P));
  ::testing::Test::RecordProperty("K_u", str(s.K_u));
  ::testing::Test::RecordProperty("K_w", str(s.K_w));
  std::ostringstream os;
  os.precision(12);
  os << g_star;
  ::testing::Test::RecordProperty("gamma_star", os.str());
  os.str("");
  os << norm;
  ::testing::Test::RecordProperty("closed_loop_hinf_norm", os.str());
  std::cout << "[pendulum] P = " << str(s.P) << "\n[pendulum] K_u = " << str(s.K_u)
            << "\n[pendulum] K_w = " << str(s.K_w) << "\n[pendulum] residual = " << s.residual
            << ", min eig P = " << s.min_eig_P << "\n[pendulum] max Re: game (shifted) "
            << s.max_re_game_shifted << ", game " << s.max_re_game << ", control "
            << s.max_re_control << "\n[pendulum] gamma* = " << g_star
            << ", closed-loop Hinf norm = " << norm << std::endl;
}

TEST(HinfPendulum, SolvabilityAroundCriticalGamma) {
  const GameProblem p = pendulum_problem();
  const double g_star = rrl::hinf::critical_gamma(p, 0.0, 1.0, kBisectionTol);
  EXPECT_NO_THROW(rrl::hinf::solve_game_riccati(p.with_gamma(g_star * (1 + kGammaMargin))));
  EXPECT_THROW(rrl::hinf::solve_game_riccati(p.with_gamma(g_star * (1 - kGammaMargin))),
               NoStabilisingSolution);
  EXPECT_THROW(rrl::hinf::solve_game_riccati_sign(p.with_gamma(g_star * (1 - kGammaMargin))),
               NoStabilisingSolution);
  EXPECT_THROW(rrl::hinf::solve_game_riccati(p.with_gamma(0.5)), NoStabilisingSolution);
  try {
    rrl::hinf::solve_game_riccati(p.with_gamma(0.75));
    FAIL() << "expected NoStabilisingSolution";
  } catch (const NoStabilisingSolution& e) {
    EXPECT_EQ(e.gamma(), 0.75);
    EXPECT_NE(std::string(e.what()).find("gamma = 0.75"), std::string::npos) << e.what();
  }
}

// ------------------------------------------------------------------------------------------
// Random systems.

constexpr unsigned kRandomSystems = 24;

TEST(HinfRandom, SchurAndSignAgree) {
  for (unsigned seed = 0; seed < kRandomSystems; ++seed) {
    GameProblem p = random_problem(seed);
    const double g_star = rrl::hinf::critical_gamma(p, 0.0, 1.0, kBisectionTol);
    p.gamma = 1.5 * g_star;  // comfortably above gamma*
    SCOPED_TRACE("seed " + std::to_string(seed) + ", n = " + std::to_string(p.n()) +
                 ", gamma* = " + std::to_string(g_star));
    const auto s = rrl::hinf::solve_game_riccati(p);
    expect_good_solution(p, s);
    const MatrixXd P_sign = rrl::hinf::solve_game_riccati_sign(p);
    EXPECT_LT(rel_diff(P_sign, s.P), kMethodAgreementTol);
    EXPECT_LT(rrl::hinf::analyse_game_solution(p, P_sign).residual, kResidualTol);
    EXPECT_LE(rrl::hinf::closed_loop_hinf_norm(p, s.K_u), p.gamma * (1 + kNormBoundSlack));
  }
}

TEST(HinfRandom, SolvabilityAroundCriticalGamma) {
  for (unsigned seed = 0; seed < kRandomSystems; ++seed) {
    const GameProblem p = random_problem(seed);
    const double g_star = rrl::hinf::critical_gamma(p, 0.0, 1.0, kBisectionTol);
    SCOPED_TRACE("seed " + std::to_string(seed) + ", gamma* = " + std::to_string(g_star));
    EXPECT_NO_THROW(rrl::hinf::solve_game_riccati(p.with_gamma(g_star * (1 + kGammaMargin))));
    EXPECT_THROW(rrl::hinf::solve_game_riccati(p.with_gamma(g_star * (1 - kGammaMargin))),
                 NoStabilisingSolution);
    EXPECT_THROW(rrl::hinf::solve_game_riccati_sign(p.with_gamma(g_star * (1 - kGammaMargin))),
                 NoStabilisingSolution);
  }
}

// ------------------------------------------------------------------------------------------
// H-infinity norm.

// max over omega of sigma_max(G(j omega)): log grid, then golden-section refinement.
double sweep_norm(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& D,
                  double w_lo, double w_hi) {
  const auto sigma = [&](double w) {
    Eigen::MatrixXcd M = -A.cast<std::complex<double>>();
    M.diagonal().array() += std::complex<double>(0, w);
    const Eigen::MatrixXcd G =
        C.cast<std::complex<double>>() * M.partialPivLu().solve(B.cast<std::complex<double>>()) +
        D.cast<std::complex<double>>();
    return Eigen::JacobiSVD<Eigen::MatrixXcd>(G).singularValues()(0);
  };
  constexpr int kGrid = 100000;
  const double ratio = std::pow(w_hi / w_lo, 1.0 / kGrid);
  int best = 0;
  double best_val = sigma(0.0);
  double w = w_lo;
  std::vector<double> ws(kGrid + 1);
  for (int i = 0; i <= kGrid; ++i, w *= ratio) {
    ws[i] = w;
    const double v = sigma(w);
    if (v > best_val) best_val = v, best = i;
  }
  if (best == 0) return best_val;
  double a = ws[std::max(best - 1, 0)], b = ws[std::min(best + 1, kGrid)];
  const double phi = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < 200; ++it) {
    const double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
    (sigma(x1) > sigma(x2) ? b : a) = (sigma(x1) > sigma(x2) ? x2 : x1);
  }
  return std::max(best_val, sigma(0.5 * (a + b)));
}

TEST(HinfNorm, FirstOrder) {
  for (double a : {0.1, 1.0, 7.5}) {
    const MatrixXd A = MatrixXd::Constant(1, 1, -a), B = MatrixXd::Ones(1, 1),
                   C = MatrixXd::Ones(1, 1), D = MatrixXd::Zero(1, 1);
    EXPECT_NEAR(rrl::hinf::hinf_norm(A, B, C, D, kHinfTol), 1 / a, kHinfExactTol / a);
    EXPECT_NEAR(rrl::hinf::hinf_norm(A, B, C, MatrixXd(), kHinfTol), 1 / a, kHinfExactTol / a);
  }
}

TEST(HinfNorm, SecondOrderMatchesSweepAndClosedForm) {
  // G(s) = wn^2 / (s^2 + 2 zeta wn s + wn^2), peak 1 / (2 zeta sqrt(1 - zeta^2)).
  const double wn = 2.0, zeta = 0.05;
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -wn * wn, -2 * zeta * wn;
  B << 0, 1;
  C << wn * wn, 0;
  const MatrixXd D = MatrixXd::Zero(1, 1);
  const double norm = rrl::hinf::hinf_norm(A, B, C, D, kHinfTol);
  const double exact = 1 / (2 * zeta * std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(norm, exact, kHinfExactTol * exact);
  const double swept = sweep_norm(A, B, C, D, 1e-3, 1e3);
  EXPECT_NEAR(norm, swept, kSweepTol * swept);
}

TEST(HinfNorm, RandomMimoMatchesSweep) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial) {
    const int n = 3 + trial, nu = 2, ny = 3;
    MatrixXd A(n, n), B(n, nu), C(ny, n), D(ny, nu);
    for (auto* M : {&A, &B, &C, &D})
      for (int i = 0; i < M->size(); ++i) M->data()[i] = normal(rng);
    // Shift A to make it stable with a lightly damped rightmost mode.
    const double re = Eigen::EigenSolver<MatrixXd>(A).eigenvalues().real().maxCoeff();
    A -= (re + 0.05) * MatrixXd::Identity(n, n);
    const double norm = rrl::hinf::hinf_norm(A, B, C, D, kHinfTol);
    const double swept = sweep_norm(A, B, C, D, 1e-3, 1e3);
    EXPECT_NEAR(norm, swept, kSweepTol * swept) << "trial " << trial;
    EXPECT_GE(norm, swept * (1 - kHinfExactTol)) << "the norm is a supremum";
  }
}

TEST(HinfNorm, RejectsUnstableAndBadSizes) {
  const MatrixXd one = MatrixXd::Ones(1, 1);
  EXPECT_THROW(rrl::hinf::hinf_norm(one, one, one, one), std::invalid_argument);
  EXPECT_THROW(rrl::hinf::hinf_norm(-one, MatrixXd::Ones(2, 1), one, one), std::invalid_argument);
  EXPECT_THROW(rrl::hinf::hinf_norm(-one, one, one, MatrixXd::Ones(2, 2)), std::invalid_argument);
  const GameProblem p = pendulum_problem();
  EXPECT_THROW(rrl::hinf::closed_loop_hinf_norm(p, MatrixXd::Zero(1, 2)), std::invalid_argument);
  EXPECT_THROW(rrl::hinf::closed_loop_hinf_norm(p, MatrixXd::Zero(2, 2)), std::invalid_argument);
}

// ------------------------------------------------------------------------------------------
// Input validation.

TEST(HinfValidation, InvalidInputThrows) {
  const GameProblem good = pendulum_problem();
  EXPECT_NO_THROW(good.validate());
  std::vector<GameProblem> bad;
  auto add = [&](auto change) {
    GameProblem p = good;
    change(p);
    bad.push_back(p);
  };
  add([](GameProblem& p) { p.A = MatrixXd::Zero(2, 3); });
  add([](GameProblem& p) { p.A = MatrixXd(); });
  add([](GameProblem& p) { p.B1 = MatrixXd::Ones(3, 1); });
  add([](GameProblem& p) { p.B2 = MatrixXd::Ones(2, 0); });
  add([](GameProblem& p) { p.Q = MatrixXd::Identity(3, 3); });
  add([](GameProblem& p) { p.R = MatrixXd::Identity(2, 2); });
  add([](GameProblem& p) { p.Q(0, 1) = 0.3; });           // Q not symmetric
  add([](GameProblem& p) { p.Q(1, 1) = -0.1; });          // Q not PSD
  add([](GameProblem& p) { p.R(0, 0) = 0.0; });           // R not PD
  add([](GameProblem& p) { p.R(0, 0) = -1.0; });          // R not PD
  add([](GameProblem& p) { p.A(0, 0) = std::nan(""); });  // non-finite
  add([](GameProblem& p) { p.gamma = 0.0; });
  add([](GameProblem& p) { p.gamma = -1.0; });
  add([](GameProblem& p) { p.gamma = std::nan(""); });
  add([](GameProblem& p) { p.gamma = kInf; });
  add([](GameProblem& p) { p.tau = 0.0; });
  add([](GameProblem& p) { p.tau = -2.0; });
  add([](GameProblem& p) { p.tau = std::nan(""); });
  for (size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    EXPECT_THROW(bad[i].validate(), std::invalid_argument);
    EXPECT_THROW(rrl::hinf::solve_game_riccati(bad[i]), std::invalid_argument);
    EXPECT_THROW(rrl::hinf::solve_game_riccati_sign(bad[i]), std::invalid_argument);
  }
  GameProblem p2 = good;
  p2.R(0, 0) = -1;
  EXPECT_THROW(rrl::hinf::critical_gamma(p2), std::invalid_argument);
  EXPECT_THROW(rrl::hinf::critical_gamma(good, 2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(rrl::hinf::analyse_game_solution(good, MatrixXd::Zero(3, 3)), std::invalid_argument);
  try {
    good.with_gamma(-1).validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
  GameProblem undiscounted = good;
  undiscounted.tau = kInf;
  EXPECT_NO_THROW(undiscounted.validate());
}

}  // namespace
