#pragma once
/// \file
/// Linear-quadratic differential game (H-infinity state feedback) for the robust reinforcement
/// learning setting of Morimoto & Doya (2005), section 3 (linear case).
///
/// Convention used throughout (the paper's, corrected: docs/PAPER_NOTES.md#sign-conventions):
///  - plant  xdot = A x + B1 u + B2 w   (n states, m controls, l disturbances);
///  - reward q(x, u, w) = -x'Qx - u'Ru + gamma^2 w'w, discounted with time constant tau;
///  - value  V(x) = -x'Px, P symmetric positive semidefinite;
///  - S = B1 R^-1 B1' - gamma^-2 B2 B2';
///  - discounted game Riccati equation (corrected eq. 3.24, docs/PAPER_NOTES.md#game-riccati):
///        A'P + PA - P S P + Q = P / tau,
///    which is the undiscounted game ARE for the shifted matrix A_s = A - I / (2 tau):
///        A_s'P + P A_s - P S P + Q = 0;
///  - policies (eqs. 3.25 / 3.26 in this convention): u = K_u x, K_u = -R^-1 B1' P and
///    w = K_w x, K_w = +gamma^-2 B2' P.
/// tau = +infinity (std::numeric_limits<double>::infinity()) means no discount (A_s = A).

// GCC 12 reports false -Wmaybe-uninitialized positives inside Eigen 3.4's triangular and
// self-adjoint matrix-vector kernels (used by its Householder-based decompositions) when Eigen is
// included with -I rather than -isystem; silence them for Eigen's own code only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <limits>
#include <stdexcept>
#include <string>

namespace rrl::hinf {

/// One instance of the linear-quadratic game: plant, weights, disturbance attenuation gamma and
/// discount time constant tau. Check it with validate() before use (the solvers do).
struct GameProblem {
  Eigen::MatrixXd A;   ///< n x n drift matrix
  Eigen::MatrixXd B1;  ///< n x m control input matrix
  Eigen::MatrixXd B2;  ///< n x l disturbance input matrix
  Eigen::MatrixXd Q;   ///< n x n state weight, symmetric positive semidefinite
  Eigen::MatrixXd R;   ///< m x m control weight, symmetric positive definite
  double gamma = 1.0;  ///< disturbance attenuation level, > 0
  double tau = std::numeric_limits<double>::infinity();  ///< discount time constant, > 0 or +inf

  /// Throws std::invalid_argument with a one-line message naming the first problem found:
  /// empty or inconsistent sizes, non-finite entries, Q not symmetric PSD, R not symmetric
  /// positive definite, gamma not finite and > 0, tau not > 0 (+inf is allowed).
  void validate() const;

  /// Number of states n (rows of A).
  Eigen::Index n() const { return A.rows(); }

  /// 1 / tau, zero for tau = +inf.
  double inverse_tau() const;

  /// The shifted drift A_s = A - I / (2 tau) (equals A for tau = +inf).
  Eigen::MatrixXd shifted_A() const;

  /// S = B1 R^-1 B1' - gamma^-2 B2 B2', the quadratic coefficient of the game ARE (eq. 3.24).
  Eigen::MatrixXd S() const;

  /// Copy of this problem with a different gamma.
  GameProblem with_gamma(double new_gamma) const;
};

/// Thrown when the game ARE has no stabilising positive semidefinite solution, i.e. gamma is
/// at or below the critical gamma* (the Hamiltonian has imaginary-axis eigenvalues, the basis X1
/// of its stable subspace is singular, or the resulting P is not PSD / not an accurate solution),
/// and also just above a gamma* at which P grows without bound, where P cannot be computed
/// accurately enough (see solve_game_riccati).
class NoStabilisingSolution : public std::runtime_error {
 public:
  /// `reason` is a short phrase describing which test failed; the message includes gamma.
  NoStabilisingSolution(double gamma, const std::string& reason);
  /// The gamma for which the solve failed.
  double gamma() const noexcept { return gamma_; }

 private:
  double gamma_;
};

/// A solution P of the game ARE together with the policies and quality / stability diagnostics.
struct GameSolution {
  Eigen::MatrixXd P;    ///< V(x) = -x'Px, symmetric
  Eigen::MatrixXd K_u;  ///< control gain, u = K_u x, K_u = -R^-1 B1' P (eq. 3.25)
  Eigen::MatrixXd K_w;  ///< disturbance gain, w = K_w x, K_w = gamma^-2 B2' P (eq. 3.26)
  /// Relative residual ||Res||_F / (||A'P||_F + ||PA||_F + ||PSP||_F + ||Q||_F + ||P/tau||_F)
  /// with Res = A'P + PA - PSP + Q - P/tau (eq. 3.24); equal to ||Res||_F when the
  /// denominator is zero.
  double residual = 0.0;
  /// ||P - P'||_F / ||P||_F (0 when P = 0). analyse_game_solution: of the P it is given;
  /// solve_game_riccati: of X2 X1^-1 before symmetrisation (the returned P is exactly symmetric).
  double symmetry_error = 0.0;
  double min_eig_P = 0.0;             ///< smallest eigenvalue of (P + P') / 2
  double max_re_game_shifted = 0.0;   ///< max Re eig(A_s + B1 K_u + B2 K_w) = max Re eig(A_s - SP)
  double max_re_game = 0.0;           ///< max Re eig(A + B1 K_u + B2 K_w)
  double max_re_control = 0.0;        ///< max Re eig(A + B1 K_u) (disturbance absent)
  bool game_shifted_hurwitz = false;  ///< max_re_game_shifted < 0
  bool game_hurwitz = false;          ///< max_re_game < 0
  bool control_hurwitz = false;       ///< max_re_control < 0
};

/// Res = A'P + PA - P S P + Q - P/tau, the residual of the corrected eq. 3.24.
Eigen::MatrixXd game_riccati_residual(const GameProblem& problem, const Eigen::MatrixXd& P);

/// The gains (eqs. 3.25, 3.26) and all diagnostics of GameSolution for a given P. Does not
/// throw on a bad P (only on an invalid problem or a P of the wrong size).
GameSolution analyse_game_solution(const GameProblem& problem, const Eigen::MatrixXd& P);

/// Stabilising PSD solution of the corrected eq. 3.24 by the Hamiltonian (Laub) method:
/// ordered complex Schur form of H = [A_s, -S; -Q, -A_s'], P = X2 X1^-1 from the stable
/// invariant subspace [X1; X2], then up to 4 Newton (Kleinman) polishing steps on the ARE, each
/// kept only if it lowers the residual and changes P by at most 1e-12 relative (a larger step
/// is rounding noise: it is what the residual's floor gives when P is large). P is accepted if
/// PSD, A_s - SP is Hurwitz and ||Res||_F <= 1e-8 (||Q|| + 2||A|| ||P|| + ||S|| ||P||^2 +
/// ||P||/tau) (the rounding floor of evaluating Res; GameSolution::residual is much larger
/// than that floor when P is large).
/// Throws std::invalid_argument for an invalid problem and NoStabilisingSolution when gamma is
/// at or below gamma* (never returns a matrix then). Near a gamma* at which P grows without
/// bound (||P|| ~ 1/(gamma - gamma*)), P's own rounding error (~eps ||S|| ||P||^2) makes the
/// computed A_s - SP unreliable, and gammas within about 1e-6 (relative) above gamma* may be
/// refused (mostly as "not Hurwitz"); tests/hinf_reference solved every gamma >= gamma* (1 + 1e-6)
/// (docs/LINEAR.md, "The solver against an outside reference").
GameSolution solve_game_riccati(const GameProblem& problem);

/// The same P by an independent method: matrix sign function of H (determinant-scaled Newton
/// iteration Z <- (cZ + (cZ)^-1)/2), then P from the least-squares system
/// [W12; W22] P = -[W11; W21] with W = sign(H) + I. No Newton polishing. Same error behaviour as
/// solve_game_riccati.
Eigen::MatrixXd solve_game_riccati_sign(const GameProblem& problem);

/// gamma*, the infimum of the gammas for which the game ARE has a stabilising PSD solution
/// (problem.gamma is ignored), by bisection on "the Hamiltonian has an n-dimensional stable
/// subspace (no eigenvalue within 1e-9 ||H||_F of the imaginary axis), Lagrangian to rounding,
/// whose P = X2 X1^-1 is finite and PSD". That is solve_game_riccati's test without its
/// accuracy checks on P, which fail first near a gamma* at which P grows without bound
/// (bisecting on them was up to 1.3e-3 off; docs/LINEAR.md).
/// Bracketing: `hi` is doubled (up to 60 times) until it is solvable, otherwise
/// std::runtime_error is thrown (e.g. (A_s, B1) not stabilisable); `lo` (>= 0, < hi) is halved
/// (up to 60 times) while it is solvable; lo = 0 is taken as unsolvable without being tried.
/// Bisection then runs until hi - lo <= tol * hi. Returns the final `hi`: within relative tol
/// above gamma*, up to rounding of the data (rounding S moves gamma* by about
/// eps gamma*^2 ||B1 R^-1 B1'|| / ||B2 B2'|| relative, large when the disturbance channel is
/// weak). If P grows without bound at gamma*, solve_game_riccati may refuse this gamma.
double critical_gamma(const GameProblem& problem, double lo = 0.0, double hi = 1.0,
                      double tol = 1e-9);

/// H-infinity norm sup_w sigma_max(C (jwI - A)^-1 B + D) of a stable system, by the
/// Boyd-Balakrishnan-Kabamba two-step bisection: gamma is a singular value of G(jw) iff jw is an
/// eigenvalue of the Hamiltonian M(gamma); the lower bound is raised to the largest sigma_max at
/// the midpoints of the imaginary-eigenvalue frequencies of M((1 + 2 tol) lower bound) until
/// there are none. Returns the final lower bound (an attained sigma_max, relative accuracy tol).
/// Eigenvalues count as imaginary when |Re| <= 1e-8 ||M||_F; where that is coarser than the
/// slowest pole of A (badly scaled systems, e.g. huge gains from a large P) the eigenvalues that
/// mark the peak can be lost and the result can be low by more than tol (3e-9 with tol = 1e-10
/// in tests/hinf_reference), never high.
/// D may be a zero matrix (or empty: then it is taken as zero). Throws std::invalid_argument
/// on inconsistent sizes or if A is not Hurwitz.
double hinf_norm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                 const Eigen::MatrixXd& D, double tol = 1e-10);

/// H-infinity norm from w to z = (Q^1/2 x, R^1/2 u) of the SHIFTED closed loop
/// xdot = (A_s + B1 K_u) x + B2 w, u = K_u x (the discounted game seen undiscounted). For the
/// analytic K_u of solve_game_riccati it is <= gamma. Throws std::invalid_argument if K_u has
/// the wrong size or A_s + B1 K_u is not Hurwitz.
double closed_loop_hinf_norm(const GameProblem& problem, const Eigen::MatrixXd& K_u,
                             double tol = 1e-10);

}  // namespace rrl::hinf
