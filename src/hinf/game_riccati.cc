#include "rrl/hinf/game_riccati.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <vector>

namespace rrl::hinf {
namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using cd = std::complex<double>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Relative tolerance for "Q, R symmetric" and "Q PSD" in validate().
constexpr double kInputSymmetryTol = 1e-10;
// Hamiltonian eigenvalues with |Re| <= kImagAxisTol * ||H||_F count as on the imaginary axis.
constexpr double kImagAxisTol = 1e-9;
// X1 (or [W12; W22]) with reciprocal condition number below this counts as singular.
constexpr double kSingularRcond = 1e-13;
// X2 X1^-1 with a larger relative asymmetry does not come from a Lagrangian subspace; nor does
// an orthonormal basis [X1; X2] with ||X1^* X2 - X2^* X1||_F above it.
constexpr double kLagrangianTol = 1e-6;
// A computed P with a larger normwise relative residual (normwise_residual) is rejected as not
// a solution.
constexpr double kAcceptResidual = 1e-8;
// P with min eig < -kPsdTol * ||P||_2 is not PSD.
constexpr double kPsdTol = 1e-9;
// At most this many Newton polishing steps after the Schur solve.
constexpr int kPolishSteps = 4;
// A polishing step that changes P by more than this (relative, Frobenius) is not taken. Newton
// steps are to remove rounding-level errors of the Schur solution (the pendulum's: <= 1e-14).
// Where P is large (near a gamma* where it grows without bound, or (A_s, B1) nearly
// uncontrollable) the residual they are computed from is at its rounding floor
// eps ||S|| ||P||^2 and A_s - SP is far from normal, so the step is amplified rounding noise:
// such steps reached 5e-4 ||P|| and made P that much less accurate, while the Schur P itself
// was accurate to ~1e-10 (tests/hinf_reference, docs/LINEAR.md). 1e-12 rather than smaller:
// smaller thresholds also dropped a few useful steps of ~1e-12.
constexpr double kMaxPolishStep = 1e-12;
// Sign iteration: stop after this many steps; switch scaling off and finish when the relative
// change drops below the given thresholds.
constexpr int kSignMaxIter = 100;
constexpr double kSignUnscaleBelow = 1e-2;
constexpr double kSignConverged = 1e-10;
// hinf_norm: eigenvalues of M(gamma) with |Re| <= kHinfImagTol * ||M||_F are imaginary.
constexpr double kHinfImagTol = 1e-8;
constexpr int kHinfMaxIter = 200;

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string dims(const MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

[[noreturn]] void bad(const std::string& what) {
  throw std::invalid_argument("GameProblem: " + what);
}

double max_real_eig(const MatrixXd& M) {
  if (M.rows() == 0) return -std::numeric_limits<double>::infinity();
  return Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues().real().maxCoeff();
}

MatrixXd sym(const MatrixXd& M) { return 0.5 * (M + M.transpose()); }

double rel_asym(const MatrixXd& P) {
  const double np = P.norm();
  return np > 0 ? (P - P.transpose()).norm() / np : 0.0;
}

/// Symmetric PSD square root (negative rounding-level eigenvalues clamped to 0).
MatrixXd psd_sqrt(const MatrixXd& M) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(sym(M));
  const Eigen::VectorXd d = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return es.eigenvectors() * d.asDiagonal() * es.eigenvectors().transpose();
}

/// Game Hamiltonian H = [A_s, -S; -Q, -A_s'] of the shifted ARE (corrected eq. 3.24).
MatrixXd hamiltonian(const GameProblem& p) {
  const Index n = p.n();
  const MatrixXd As = p.shifted_A();
  MatrixXd H(2 * n, 2 * n);
  H << As, -p.S(), -sym(p.Q), -As.transpose();
  return H;
}

/// Reorders a complex Schur form H = U T U^* so that the eigenvalues with negative real part
/// lead, by adjacent swaps with Givens rotations; returns how many there are.
Index order_stable_first(MatrixXcd& T, MatrixXcd& U) {
  const Index N = T.rows();
  Index placed = 0;
  for (Index j = 0; j < N; ++j) {
    if (T(j, j).real() >= 0) continue;
    for (Index k = j - 1; k >= placed; --k) {  // move T(k+1,k+1) up to position k
      const cd a = T(k, k), b = T(k + 1, k + 1);
      const cd x = T(k, k + 1), y = b - a;  // (x, y) is the eigenvector of eigenvalue b
      const double r = std::hypot(std::abs(x), std::abs(y));
      if (r == 0) continue;
      const cd c = x / r, s = y / r;
      Eigen::Matrix2cd G;
      G << c, -std::conj(s), s, std::conj(c);
      T.middleRows(k, 2) = (G.adjoint() * T.middleRows(k, 2)).eval();
      T.middleCols(k, 2) = (T.middleCols(k, 2) * G).eval();
      U.middleCols(k, 2) = (U.middleCols(k, 2) * G).eval();
      T(k + 1, k) = 0;
    }
    ++placed;
  }
  return placed;
}

/// Solves Ac' X + X Ac + C = 0 for Hurwitz Ac by Bartels-Stewart on the complex Schur form.
MatrixXd solve_lyapunov(const MatrixXd& Ac, const MatrixXd& C) {
  const Index n = Ac.rows();
  Eigen::ComplexSchur<MatrixXcd> schur(Ac.cast<cd>());
  const MatrixXcd& T = schur.matrixT();
  const MatrixXcd& U = schur.matrixU();
  const MatrixXcd F = -U.adjoint() * C.cast<cd>() * U;  // T^* Y + Y T = F, X = U Y U^*
  const MatrixXcd Th = T.adjoint();
  MatrixXcd Y(n, n);
  for (Index j = 0; j < n; ++j) {
    Eigen::VectorXcd rhs = F.col(j);
    for (Index k = 0; k < j; ++k) rhs -= T(k, j) * Y.col(k);
    MatrixXcd L = Th;
    L.diagonal().array() += T(j, j);
    Y.col(j) = L.triangularView<Eigen::Lower>().solve(rhs);
  }
  return sym((U * Y * U.adjoint()).real());
}

/// Newton (Kleinman) refinement of a stabilising ARE solution: Res(P + X) = -X S X for
/// (A_s - SP)'X + X(A_s - SP) = -Res(P). A step is kept only if it lowers the residual and
/// changes P by at most kMaxPolishStep ||P||; the first step that does not ends the polishing.
MatrixXd polish(const GameProblem& p, MatrixXd P) {
  const MatrixXd As = p.shifted_A(), S = p.S();
  double res = analyse_game_solution(p, P).residual;
  for (int it = 0; it < kPolishSteps && res > 0; ++it) {
    const MatrixXd Ac = As - S * P;
    if (!(max_real_eig(Ac) < 0)) break;
    const MatrixXd Pn = sym(P + solve_lyapunov(Ac, game_riccati_residual(p, P)));
    if (!((Pn - P).norm() <= kMaxPolishStep * P.norm())) break;
    const double rn = analyse_game_solution(p, Pn).residual;
    if (!(rn < res)) break;
    P = Pn;
    res = rn;
  }
  return P;
}

/// ||Res||_F / (||Q|| + 2 ||A|| ||P|| + ||S|| ||P||^2 + ||P|| / tau) (Frobenius norms): the
/// residual relative to the rounding error of evaluating it. GameSolution::residual divides by
/// the norms of the terms instead, ||A'P|| + ||PA|| + ||PSP|| + ..., which are much smaller than
/// these products when P is large near a gamma* where P grows without bound (the terms of PSP
/// cancel): its floor there is about eps ||P|| ||S|| / ||A||, so an accurate P would fail a
/// fixed threshold on it. This one is never larger than GameSolution::residual.
double normwise_residual(const GameProblem& p, const MatrixXd& P) {
  const double np = P.norm();
  const double scale =
      p.Q.norm() + 2 * p.A.norm() * np + p.S().norm() * np * np + p.inverse_tau() * np;
  const double res = game_riccati_residual(p, P).norm();
  return scale > 0 ? res / scale : res;
}

/// Throws NoStabilisingSolution unless s is an accurate, PSD, stabilising solution.
void require_acceptable(const GameProblem& p, const GameSolution& s) {
  std::ostringstream why;
  if (!(s.min_eig_P >= -kPsdTol * std::max(1.0, s.P.operatorNorm()))) {
    why << "the stabilising solution P is not positive semidefinite (min eig " << s.min_eig_P
        << ")";
  } else if (const double res = normwise_residual(p, s.P); !(res <= kAcceptResidual)) {
    why << "computed P is not an accurate solution (normwise relative residual " << res << ")";
  } else if (!s.game_shifted_hurwitz) {
    why << "the game closed loop A_s - SP is not Hurwitz (max Re eig " << s.max_re_game_shifted
        << ")";
  } else {
    return;
  }
  throw NoStabilisingSolution(p.gamma, why.str());
}

/// The first stage of solve_game_riccati: P = X2 X1^-1 (real part, not symmetrised) from the
/// stable invariant subspace [X1; X2] of H, an orthonormal basis from the ordered complex Schur
/// form. Throws NoStabilisingSolution if H has imaginary-axis eigenvalues, no n-dimensional
/// stable subspace, or X1 has reciprocal condition number <= min_rcond. If `lagrangian` is
/// given, it receives ||X1^* X2 - X2^* X1||_F (zero for the exact stable subspace, which is
/// Lagrangian).
MatrixXd stable_subspace_P(const GameProblem& p, double min_rcond, double* lagrangian) {
  const Index n = p.n();
  const MatrixXd H = hamiltonian(p);
  Eigen::ComplexSchur<MatrixXcd> schur(H.cast<cd>());
  MatrixXcd T = schur.matrixT(), U = schur.matrixU();
  const double axis_tol = kImagAxisTol * H.norm();
  for (Index i = 0; i < 2 * n; ++i)
    if (std::abs(T(i, i).real()) <= axis_tol)
      throw NoStabilisingSolution(p.gamma, "the Hamiltonian has eigenvalues on the imaginary axis");
  if (order_stable_first(T, U) != n)
    throw NoStabilisingSolution(p.gamma, "the Hamiltonian has no n-dimensional stable subspace");
  const MatrixXcd X1 = U.topLeftCorner(n, n), X2 = U.bottomLeftCorner(n, n);
  const Eigen::PartialPivLU<MatrixXcd> lu(X1.transpose());
  if (!(lu.rcond() > min_rcond))
    throw NoStabilisingSolution(p.gamma, "the stable-subspace basis X1 is singular");
  if (lagrangian) *lagrangian = (X1.adjoint() * X2 - X2.adjoint() * X1).norm();
  // P = X2 X1^-1, computed as (X1^-T X2^T)^T.
  const MatrixXcd Pc = lu.solve(X2.transpose()).transpose();
  return Pc.real();
}

/// critical_gamma's test: H has an n-dimensional stable subspace, Lagrangian to rounding, whose
/// P = X2 X1^-1 is finite and PSD. Unlike solve_game_riccati it does not ask whether P itself
/// can be computed accurately (X1 well conditioned, X2 X1^-1 symmetric, a small residual, the
/// computed A_s - SP Hurwitz; the eigenvalues of A_s - SP are the stable ones of H). Those tests
/// fail first near a gamma* where P grows without bound (their floors grow with ||P||), while
/// the basis [X1; X2] stays well conditioned and the smallest eigenvalue of P jumps from >= 0
/// to about -||P|| across gamma*.
bool has_stabilising_psd_solution(const GameProblem& p) {
  try {
    double lagrangian = 0.0;
    const MatrixXd P = sym(stable_subspace_P(p, 0.0, &lagrangian));
    if (!(lagrangian <= kLagrangianTol) || !P.allFinite()) return false;
    const double min_eig =
        Eigen::SelfAdjointEigenSolver<MatrixXd>(P, Eigen::EigenvaluesOnly).eigenvalues()(0);
    return min_eig >= -kPsdTol * std::max(1.0, P.operatorNorm());
  } catch (const NoStabilisingSolution&) {
    return false;
  }
}

/// Largest singular value of G(j omega) = C (j omega I - A)^-1 B + D.
double sigma_max(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& D,
                 double omega) {
  MatrixXcd M = -A.cast<cd>();
  M.diagonal().array() += cd(0.0, omega);
  const MatrixXcd G = C.cast<cd>() * M.partialPivLu().solve(B.cast<cd>()) + D.cast<cd>();
  return Eigen::JacobiSVD<MatrixXcd>(G).singularValues()(0);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// GameProblem

void GameProblem::validate() const {
  const Index n = A.rows();
  if (n == 0 || A.cols() != n) bad("A must be square and non-empty, got " + dims(A));
  if (B1.rows() != n || B1.cols() == 0)
    bad("B1 must be " + std::to_string(n) + "xm with m >= 1, got " + dims(B1));
  if (B2.rows() != n || B2.cols() == 0)
    bad("B2 must be " + std::to_string(n) + "xl with l >= 1, got " + dims(B2));
  if (Q.rows() != n || Q.cols() != n) bad("Q must be " + dims(A) + ", got " + dims(Q));
  const Index m = B1.cols();
  if (R.rows() != m || R.cols() != m)
    bad("R must be " + std::to_string(m) + "x" + std::to_string(m) + ", got " + dims(R));
  if (!A.allFinite() || !B1.allFinite() || !B2.allFinite() || !Q.allFinite() || !R.allFinite())
    bad("A, B1, B2, Q and R must have finite entries");
  if ((Q - Q.transpose()).norm() > kInputSymmetryTol * std::max(1.0, Q.norm()))
    bad("Q must be symmetric");
  if (Eigen::SelfAdjointEigenSolver<MatrixXd>(sym(Q), Eigen::EigenvaluesOnly).eigenvalues()(0) <
      -kInputSymmetryTol * std::max(1.0, Q.norm()))
    bad("Q must be positive semidefinite");
  if ((R - R.transpose()).norm() > kInputSymmetryTol * std::max(1.0, R.norm()))
    bad("R must be symmetric");
  if (Eigen::LLT<MatrixXd>(sym(R)).info() != Eigen::Success) bad("R must be positive definite");
  if (!(std::isfinite(gamma) && gamma > 0)) bad("gamma must be finite and > 0, got " + num(gamma));
  if (!(tau > 0)) bad("tau must be > 0 (or +inf), got " + num(tau));
}

double GameProblem::inverse_tau() const { return std::isinf(tau) ? 0.0 : 1.0 / tau; }

MatrixXd GameProblem::shifted_A() const {
  MatrixXd As = A;
  As.diagonal().array() -= 0.5 * inverse_tau();
  return As;
}

MatrixXd GameProblem::S() const {
  return B1 * R.llt().solve(B1.transpose()) - (B2 * B2.transpose()) / (gamma * gamma);
}

GameProblem GameProblem::with_gamma(double new_gamma) const {
  GameProblem p = *this;
  p.gamma = new_gamma;
  return p;
}

NoStabilisingSolution::NoStabilisingSolution(double gamma, const std::string& reason)
    : std::runtime_error([&] {
        std::ostringstream msg;
        msg.precision(10);
        msg << "no stabilising PSD solution of the game Riccati equation for gamma = " << gamma
            << ": " << reason;
        return msg.str();
      }()),
      gamma_(gamma) {}

// ---------------------------------------------------------------------------------------------
// Riccati equation

MatrixXd game_riccati_residual(const GameProblem& p, const MatrixXd& P) {
  return p.A.transpose() * P + P * p.A - P * p.S() * P + p.Q - p.inverse_tau() * P;  // eq. 3.24
}

GameSolution analyse_game_solution(const GameProblem& p, const MatrixXd& P) {
  p.validate();
  if (P.rows() != p.n() || P.cols() != p.n())
    throw std::invalid_argument("analyse_game_solution: P must be " + dims(p.A) + ", got " +
                                dims(P));
  GameSolution s;
  s.P = P;
  s.K_u = -p.R.llt().solve(p.B1.transpose() * P);      // eq. 3.25
  s.K_w = p.B2.transpose() * P / (p.gamma * p.gamma);  // eq. 3.26
  const MatrixXd AtP = p.A.transpose() * P, PA = P * p.A, PSP = P * p.S() * P;
  const MatrixXd res = AtP + PA - PSP + p.Q - p.inverse_tau() * P;
  const double scale =
      AtP.norm() + PA.norm() + PSP.norm() + p.Q.norm() + (p.inverse_tau() * P).norm();
  s.residual = scale > 0 ? res.norm() / scale : res.norm();
  s.symmetry_error = rel_asym(P);
  s.min_eig_P =
      Eigen::SelfAdjointEigenSolver<MatrixXd>(sym(P), Eigen::EigenvaluesOnly).eigenvalues()(0);
  const MatrixXd game = p.B1 * s.K_u + p.B2 * s.K_w;
  s.max_re_game_shifted = max_real_eig(p.shifted_A() + game);
  s.max_re_game = max_real_eig(p.A + game);
  s.max_re_control = max_real_eig(p.A + p.B1 * s.K_u);
  s.game_shifted_hurwitz = s.max_re_game_shifted < 0;
  s.game_hurwitz = s.max_re_game < 0;
  s.control_hurwitz = s.max_re_control < 0;
  return s;
}

GameSolution solve_game_riccati(const GameProblem& p) {
  p.validate();
  const MatrixXd P = stable_subspace_P(p, kSingularRcond, nullptr);
  const double asym = rel_asym(P);
  if (!(asym <= kLagrangianTol))
    throw NoStabilisingSolution(p.gamma,
                                "X2 X1^-1 is not symmetric (relative asymmetry " + num(asym) + ")");
  GameSolution s = analyse_game_solution(p, polish(p, sym(P)));
  require_acceptable(p, s);
  s.symmetry_error = asym;  // of X2 X1^-1 before symmetrisation (s.P itself is symmetric)
  return s;
}

MatrixXd solve_game_riccati_sign(const GameProblem& p) {
  p.validate();
  const Index n = p.n(), N = 2 * n;
  MatrixXd Z = hamiltonian(p);
  bool scaling = true, converged = false;
  for (int it = 0; it < kSignMaxIter && !converged; ++it) {
    const Eigen::PartialPivLU<MatrixXd> lu(Z);
    if (!(lu.rcond() > kEps))
      throw NoStabilisingSolution(p.gamma,
                                  "sign iteration met a singular matrix (eigenvalues on "
                                  "the imaginary axis)");
    double c = 1.0;
    if (scaling) {  // determinant scaling c = |det Z|^(-1/N), via log to avoid overflow
      const double logdet = lu.matrixLU().diagonal().array().abs().log().sum();
      c = std::exp(-logdet / static_cast<double>(N));
    }
    const MatrixXd Zn = 0.5 * (c * Z + lu.inverse() / c);
    const double change = (Zn - Z).lpNorm<1>() / Zn.lpNorm<1>();
    Z = Zn;
    if (change < kSignUnscaleBelow) scaling = false;
    converged = change < kSignConverged;
  }
  if (!converged)
    throw NoStabilisingSolution(p.gamma,
                                "sign iteration did not converge (eigenvalues on or "
                                "near the imaginary axis)");
  Z = 0.5 * (Z + Z.inverse());  // one more unscaled step: quadratic convergence
  // The stable subspace [I; P] is the null space of W = sign(H) + I.
  MatrixXd W = Z;
  W.diagonal().array() += 1.0;
  MatrixXd L(N, n), rhs(N, n);
  L << W.topRightCorner(n, n), W.bottomRightCorner(n, n);
  rhs << -W.topLeftCorner(n, n), -W.bottomLeftCorner(n, n);
  const Eigen::ColPivHouseholderQR<MatrixXd> qr(L);
  const Eigen::VectorXd rdiag = qr.matrixQR().diagonal().cwiseAbs();
  if (!(rdiag.minCoeff() > kSingularRcond * rdiag.maxCoeff()))
    throw NoStabilisingSolution(p.gamma, "the stable-subspace basis X1 is singular");
  const MatrixXd P = qr.solve(rhs);
  const double asym = rel_asym(P);
  if (!(asym <= kLagrangianTol))
    throw NoStabilisingSolution(
        p.gamma, "sign-function P is not symmetric (relative asymmetry " + num(asym) + ")");
  const GameSolution s = analyse_game_solution(p, sym(P));
  require_acceptable(p, s);
  return s.P;
}

double critical_gamma(const GameProblem& problem, double lo, double hi, double tol) {
  if (!(lo >= 0 && std::isfinite(hi) && hi > lo && tol > 0 && tol < 1))
    throw std::invalid_argument("critical_gamma: need 0 <= lo < hi < inf and 0 < tol < 1");
  problem.with_gamma(hi).validate();
  const auto solvable = [&](double g) {
    return g > 0 && has_stabilising_psd_solution(problem.with_gamma(g));
  };
  for (int i = 0; !solvable(hi); ++i, hi *= 2) {
    lo = hi;
    if (i == 60) throw std::runtime_error("critical_gamma: no solvable gamma up to " + num(hi));
  }
  for (int i = 0; i < 60 && solvable(lo); ++i) {
    hi = lo;
    lo *= 0.5;
  }
  while (hi - lo > tol * hi) {
    const double mid = 0.5 * (lo + hi);
    (solvable(mid) ? hi : lo) = mid;
  }
  return hi;
}

// ---------------------------------------------------------------------------------------------
// H-infinity norm

double hinf_norm(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& D_in,
                 double tol) {
  const Index n = A.rows(), nu = B.cols(), ny = C.rows();
  if (n == 0 || A.cols() != n || B.rows() != n || C.cols() != n)
    throw std::invalid_argument("hinf_norm: inconsistent sizes A " + dims(A) + ", B " + dims(B) +
                                ", C " + dims(C));
  const MatrixXd D = D_in.size() == 0 ? MatrixXd::Zero(ny, nu) : D_in;
  if (D.rows() != ny || D.cols() != nu)
    throw std::invalid_argument("hinf_norm: D must be " + dims(MatrixXd(ny, nu)) + ", got " +
                                dims(D));
  if (!A.allFinite() || !B.allFinite() || !C.allFinite() || !D.allFinite() || !(tol > 0))
    throw std::invalid_argument("hinf_norm: non-finite entries or tol <= 0");
  const Eigen::VectorXcd poles = Eigen::EigenSolver<MatrixXd>(A, false).eigenvalues();
  if (!(poles.real().maxCoeff() < 0))
    throw std::invalid_argument(
        "hinf_norm: A is not Hurwitz (max Re eig = " + num(poles.real().maxCoeff()) + ")");
  if (nu == 0 || ny == 0) return 0.0;

  const double sigma_D = D.size() ? Eigen::JacobiSVD<MatrixXd>(D).singularValues()(0) : 0.0;
  double lb = std::max({sigma_D, sigma_max(A, B, C, D, 0.0), sigma_max(A, B, C, D, 1.0)});
  for (Index i = 0; i < n; ++i) {
    lb = std::max(lb, sigma_max(A, B, C, D, std::abs(poles(i))));
    lb = std::max(lb, sigma_max(A, B, C, D, std::abs(poles(i).imag())));
  }
  if (lb == 0) return 0.0;

  for (int it = 0; it < kHinfMaxIter; ++it) {
    const double g = (1 + 2 * tol) * lb;
    // M(g): jw is an eigenvalue iff g is a singular value of G(jw). With Rg = D'D - g^2 I:
    // M = [A - B Rg^-1 D'C, -g B Rg^-1 B'; -(1/g) C'(I - D Rg^-1 D')C, -A' + C'D Rg^-1 B'].
    MatrixXd Rg = D.transpose() * D;
    Rg.diagonal().array() -= g * g;
    const Eigen::LDLT<MatrixXd> Rinv(Rg);
    const MatrixXd RB = Rinv.solve(B.transpose()), RDC = Rinv.solve(D.transpose() * C);
    MatrixXd M(2 * n, 2 * n);
    M << A - B * RDC, -g * B * RB, -(C.transpose() * C - C.transpose() * D * RDC) / g,
        -A.transpose() + C.transpose() * D * RB;
    const Eigen::VectorXcd ev = Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues();
    std::vector<double> omegas{0.0};
    for (Index i = 0; i < ev.size(); ++i)
      if (std::abs(ev(i).real()) <= kHinfImagTol * M.norm())
        omegas.push_back(std::abs(ev(i).imag()));
    if (omegas.size() == 1) return lb;  // no imaginary-axis eigenvalue: ||G|| < g
    std::sort(omegas.begin(), omegas.end());
    double best = 0.0;
    for (size_t i = 0; i + 1 < omegas.size(); ++i)
      best = std::max(best, sigma_max(A, B, C, D, 0.5 * (omegas[i] + omegas[i + 1])));
    if (!(best > lb)) return lb;  // the detected eigenvalues were spurious
    lb = best;
  }
  return lb;
}

double closed_loop_hinf_norm(const GameProblem& p, const MatrixXd& K_u, double tol) {
  p.validate();
  if (K_u.rows() != p.B1.cols() || K_u.cols() != p.n())
    throw std::invalid_argument("closed_loop_hinf_norm: K_u must be " +
                                dims(MatrixXd(p.B1.cols(), p.n())) + ", got " + dims(K_u));
  const MatrixXd Acl = p.shifted_A() + p.B1 * K_u;
  const double re = max_real_eig(Acl);
  if (!(re < 0))
    throw std::invalid_argument(
        "closed_loop_hinf_norm: A_s + B1 K_u is not Hurwitz (max Re eig = " + num(re) + ")");
  MatrixXd Cz(p.n() + p.B1.cols(), p.n());
  Cz << psd_sqrt(p.Q), psd_sqrt(p.R) * K_u;
  return hinf_norm(Acl, p.B2, Cz, MatrixXd::Zero(Cz.rows(), p.B2.cols()), tol);
}

}  // namespace rrl::hinf
