#!/usr/bin/python3
"""rrl's H-infinity game Riccati solver, gamma* and H-infinity norm against scipy.

The program hinf_cases (tests/hinf_reference/hinf_cases.cc) writes what rrl computes for JSON
problems; this test compares it, for SEED's random problems, with references written here:
  P       scipy.linalg.solve_continuous_are(A_s, B, Q, R), the indefinite-R game ARE with
          B = [B1 B2/gamma], R = diag(R, -I) (the same B R^-1 B' as [B1 B2], diag(R, -gamma^2 I),
          better scaled): B R^-1 B' = B1 R^-1 B1' - gamma^-2 B2 B2' = S, so scipy's
          A_s'X + X A_s - XSX + Q = 0 is rrl's equation (include/rrl/hinf/game_riccati.h) and
          rrl's P is scipy's X itself;
  gamma*  a bisection on "scipy finds a stabilising PSD solution" (reference_solvable);
  norm    a frequency sweep of sigma_max(G(jw)) refined at its peaks (sweep_norm);
and, near gamma*, how rrl behaves as P grows without bound (NearCriticalGamma).

Run: /usr/bin/python3 tests/hinf_reference/test_hinf_reference.py --cases BUILD/tests/hinf_cases
 or: RRL_HINF_CASES=BUILD/tests/hinf_cases /usr/bin/python3 -m pytest tests/hinf_reference
(ctest -R HinfReference does the first). Needs numpy and scipy (Debian: python3-scipy).
"""
import functools
import json
import os
import subprocess
import sys
import unittest

try:
    import numpy as np
    import scipy.linalg as sla
    import scipy.optimize
except ImportError as exc:  # fail loudly: the comparison is the point of this test
    raise ImportError("test_hinf_reference.py needs numpy and scipy (Debian: apt-get install "
                      f"python3-scipy); import failed: {exc}") from exc

SEED = 2005
N_PROBLEMS = 300
N_SYSTEMS = 40     # plain stable systems for hinf_norm
N_NEAR = 16        # problems whose gamma -> gamma* regime is tested on its own
NEAR_EPS = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8]  # gamma = gamma*_ref (1 + eps)
EPS = np.finfo(float).eps

# --- Named tolerances (all relative) ---------------------------------------------------------
# critical_gamma is asked for tol = 1e-9, the header's default and promise, and (a second run)
# for 1e-12, to show the bisection's test itself is that sharp.
CRITICAL_GAMMA_TOL = 1e-9
CRITICAL_GAMMA_TIGHT_TOL = 1e-12
# The reference bisection's own stopping width.
REFERENCE_GAMMA_TOL = 1e-12
# Rounding S = S1 - gamma^-2 S2 (S1 = B1 R^-1 B1', S2 = B2 B2') moves gamma* by about
# eps (1 + gamma*^2 ||S1|| / ||S2||) / 2 (gamma_condition): no double-precision method can do
# better when the disturbance term is tiny against the control term. Allowed: this many times it.
GAMMA_ROUNDING_FACTOR = 8.0
# P: how far a double-precision solver can be from scipy is measured per problem: the relative
# change of scipy's own X when every entry of A, B1, B2, Q, R and gamma is perturbed by
# SENSITIVITY_ROUNDINGS * eps (rounding_sensitivity). The normwise condition number is useless
# here: it reached 1e16 on problems whose P two solvers agree on to 1e-9 (||P|| ~ 1e7 where
# (A_s, B1) is nearly uncontrollable). rrl may differ from scipy by P_SENSITIVITY_FACTOR times
# the measured change plus P_FLOOR_TOL. Measured: errors up to 0.12 of this tolerance
# (docs/LINEAR.md); before the polishing fix (src/hinf/game_riccati.cc, kMaxPolishStep) up to
# 8.5e3 times it.
SENSITIVITY_ROUNDINGS = 4.0
SENSITIVITY_SAMPLES = 2
P_SENSITIVITY_FACTOR = 100.0
P_FLOOR_TOL = 1e-13
# A tolerance above this would say nothing: P is then checked by its residual only.
P_COMPARABLE_TOL = 1e-3
# rrl's P must satisfy the ARE to this normwise residual (normwise_residual; its backward error:
# a few tens of eps for the products of n <= 6 matrices), on every problem.
P_BACKWARD_TOL = 1e-14
# hinf_norm is asked for tol = 1e-10 and returns an attained sigma_max within (1 + 2 tol) of the
# supremum; the sweep is a lower bound refined to ~1e-13. Allowed disagreement:
NORM_TOL = 1e-9
# ... except where hinf_norm's imaginary-axis test, |Re lambda| <= 1e-8 ||M||_F, is coarser than
# the slowest closed-loop pole (badly_scaled: huge gains, ||P|| ~ 1e6): the eigenvalues of M
# that mark the peak are then lost and the result can be low (measured 3e-9, docs/LINEAR.md).
# It is never high: rrl's value exceeds the sweep by at most NORM_TOL everywhere.
NORM_TOL_BADLY_SCALED = 1e-7
# The game's K_u guarantees ||T_zw|| <= gamma; slack for the norm's accuracy and P's rounding.
NORM_BOUND_SLACK = 1e-8
# gamma = gamma* (1 - BELOW_MARGIN) must be refused by rrl and by the reference.
BELOW_MARGIN = 1e-3
# Main comparison: gamma = gamma*_ref (1 + eps), eps log-uniform in this range.
MAIN_EPS_RANGE = (1e-4, 1e2)
# Near gamma*: rrl must solve every gamma at least this far above gamma*; closer, it may refuse
# because P cannot be computed accurately enough (docs/LINEAR.md, near gamma*).
NEAR_NO_REFUSAL_EPS = 1e-5
# lambda_max(P) may fall by this (relative) from one eps to the next smaller one: ten times the
# worst near-gamma* P error measured (1.1e-6, docs/LINEAR.md).
P_MONOTONE_SLACK = 1e-5
# Reasons rrl may give for refusing a gamma above gamma* (P too ill-conditioned); any other
# reason (imaginary-axis eigenvalues, not PSD) would be a wrong answer.
ACCURACY_REFUSALS = ("not Hurwitz", "not an accurate solution", "X1 is singular",
                     "not symmetric")


# --- Problems ---------------------------------------------------------------------------------
def random_problem(rng):
    """A random game: 1-6 states, 1-3 controls and disturbances, Q of random rank, R > 0,
    half of them discounted (tau log-uniform in [0.2, 20]); gamma is set later."""
    n, m, l = rng.integers(1, 7), rng.integers(1, 4), rng.integers(1, 4)
    M = rng.standard_normal((n, rng.integers(1, n + 1)))
    N = rng.standard_normal((m, m))
    tau = None if rng.random() < 0.5 else float(np.exp(rng.uniform(np.log(0.2), np.log(20))))
    return dict(A=rng.standard_normal((n, n)), B1=rng.standard_normal((n, m)),
                B2=rng.standard_normal((n, l)), Q=M @ M.T, R=N @ N.T + 0.5 * np.eye(m), tau=tau)


def random_system(rng):
    """A stable system whose rightmost poles have real part -0.01 .. -0.1 (a sharp peak), D != 0."""
    n, nu, ny = rng.integers(1, 7), rng.integers(1, 4), rng.integers(1, 4)
    A = rng.standard_normal((n, n))
    A -= (np.linalg.eigvals(A).real.max() + rng.uniform(0.01, 0.1)) * np.eye(n)
    return dict(A=A, B=rng.standard_normal((n, nu)), C=rng.standard_normal((ny, n)),
                D=rng.standard_normal((ny, nu)))


def shifted_A(p):  # A_s = A - I / (2 tau)
    return p["A"] - (0.0 if p["tau"] is None else 0.5 / p["tau"]) * np.eye(len(p["A"]))


def s_parts(p, gamma):
    """S1 = B1 R^-1 B1' and gamma^-2 B2 B2' (S = S1 - the second)."""
    return p["B1"] @ np.linalg.solve(p["R"], p["B1"].T), p["B2"] @ p["B2"].T / gamma**2


def game_case(p, gamma, **extra):
    case = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in p.items()}
    case.update(gamma=float(gamma), **extra)
    return case


def run_rrl(cases):
    """hinf_cases on the given cases: its list of results."""
    out = subprocess.run([cases_program()], input=json.dumps({"cases": cases}),
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout)["results"]


def cases_program():
    path = os.environ.get("RRL_HINF_CASES") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "tests", "hinf_cases")
    if not os.access(path, os.X_OK):
        raise FileNotFoundError(f"hinf_cases not found at {path}: build the target hinf_cases "
                                "and pass --cases PATH (or set RRL_HINF_CASES)")
    return path


# --- References -------------------------------------------------------------------------------
def reference_P(p, gamma):
    """scipy's stabilising solution of the game ARE (None if it finds none), with B2/gamma and -I
    rather than B2 and -gamma^2 I: its extended pencil stays well scaled for large gamma (normwise
    residual up to 3e-14 on these problems instead of 7e-12)."""
    l = p["B2"].shape[1]
    try:
        return sla.solve_continuous_are(shifted_A(p), np.hstack([p["B1"], p["B2"] / gamma]),
                                        p["Q"], sla.block_diag(p["R"], -np.eye(l)))
    except (np.linalg.LinAlgError, ValueError):
        return None


def normwise_residual(p, gamma, X):
    """||Res||_F over the rounding scale of evaluating it from A_s, S1, S2, Q (not from S:
    S = S1 - S2/gamma^2 cancels near a gamma* where P blows up)."""
    a = shifted_A(p)
    s1, s2 = s_parts(p, gamma)
    res = a.T @ X + X @ a - X @ (s1 - s2) @ X + p["Q"]
    nx = np.linalg.norm(X)
    scale = np.linalg.norm(p["Q"]) + 2 * np.linalg.norm(a) * nx + \
        (np.linalg.norm(s1) + np.linalg.norm(s2)) * nx**2
    return np.linalg.norm(res) / scale


def reference_solvable(p, gamma):
    """The game ARE has a stabilising PSD solution: no Hamiltonian eigenvalue within
    1e-10 ||H||_F of the imaginary axis (numpy), scipy's X an accurate (normwise residual
    <= 1e-8) PSD solution. No test of the computed A_s - SX: near a gamma* where X blows up it
    is inaccurate, and without imaginary-axis eigenvalues scipy's lhp subspace is stabilising."""
    a = shifted_A(p)
    s1, s2 = s_parts(p, gamma)
    H = np.block([[a, s2 - s1], [-p["Q"], -a.T]])
    if np.abs(np.linalg.eigvals(H).real).min() <= 1e-10 * np.linalg.norm(H):
        return False
    X = reference_P(p, gamma)
    if X is None or not np.all(np.isfinite(X)) or normwise_residual(p, gamma, X) > 1e-8:
        return False
    return np.linalg.eigvalsh(X).min() >= -1e-9 * max(1.0, np.linalg.norm(X, 2))


def reference_gamma_star(p, guess):
    """gamma* by bisection on reference_solvable to REFERENCE_GAMMA_TOL. The bracket
    guess (1 -+ 1e-6) (guess = rrl's value) is used only if reference_solvable confirms it;
    otherwise it is found from scratch by doubling and halving."""
    hi, lo = guess * (1 + 1e-6), guess * (1 - 1e-6)
    if not (reference_solvable(p, hi) and not reference_solvable(p, lo)):
        hi = 1.0
        while not reference_solvable(p, hi):
            hi *= 2
        lo = hi / 2
        while reference_solvable(p, lo):
            hi, lo = lo, lo / 2
    while hi - lo > REFERENCE_GAMMA_TOL * hi:
        mid = 0.5 * (lo + hi)
        hi, lo = (mid, lo) if reference_solvable(p, mid) else (hi, mid)
    return hi


def gamma_condition(p, gamma):
    """(1 + gamma^2 ||S1|| / ||B2 B2'||) / 2: relative shift of gamma* per relative rounding
    of S."""
    s1, s2 = s_parts(p, gamma)
    return 0.5 * (1 + np.linalg.norm(s1) / np.linalg.norm(s2))


def rounding_sensitivity(p, gamma, X, seed):
    """Largest relative change of scipy's X over SENSITIVITY_SAMPLES random perturbations of
    every entry of A, B1, B2, Q, R (Q, R kept symmetric) and of gamma by a relative
    SENSITIVITY_ROUNDINGS * eps * u, u uniform in [-1, 1]: what rounding the data does."""
    rng, worst = np.random.default_rng(seed), 0.0
    size = SENSITIVITY_ROUNDINGS * EPS
    for _ in range(SENSITIVITY_SAMPLES):
        q = dict(p)
        for key in ("A", "B1", "B2", "Q", "R"):
            u = rng.uniform(-1, 1, p[key].shape)
            q[key] = p[key] * (1 + size * (0.5 * (u + u.T) if key in ("Q", "R") else u))
        Xq = reference_P(q, gamma * (1 + size * rng.uniform(-1, 1)))
        worst = max(worst, np.inf if Xq is None else rel(Xq, X))
    return worst


def p_tolerance(p, gamma, X, seed):
    """Allowed relative difference of rrl's P from the reference X."""
    return P_FLOOR_TOL + P_SENSITIVITY_FACTOR * rounding_sensitivity(p, gamma, X, seed)


def sigma_max(A, B, C, D, w):
    """sigma_max(C (jwI - A)^-1 B + D) for each frequency in the array w."""
    M = 1j * np.asarray(w)[:, None, None] * np.eye(len(A)) - A
    G = C @ np.linalg.solve(M, np.broadcast_to(B, (len(M),) + B.shape)) + D
    return np.linalg.svd(G, compute_uv=False)[:, 0]


def sweep_norm(A, B, C, D):
    """max sigma_max over a log grid (1e-3 min|pole| .. 1e3 max|pole|, 3000 points), 33 extra
    points around each pole's frequency (+-4 |Re pole|), w = 0 and sigma_max(D); the 6 best
    local maxima refined by bounded Brent search."""
    poles = np.linalg.eigvals(A)
    mags = np.abs(poles)
    grid = [np.logspace(np.log10(1e-3 * mags.min()), np.log10(1e3 * mags.max()), 3000), [0.0]]
    grid += [abs(q.imag) + abs(q.real) * np.linspace(-4, 4, 33) for q in poles]
    w = np.unique(np.clip(np.concatenate(grid), 0.0, None))
    s = sigma_max(A, B, C, D, w)
    best = max(s.max(), np.linalg.svd(D, compute_uv=False)[0])
    peaks = [i for i in range(1, len(w) - 1) if s[i] >= s[i - 1] and s[i] >= s[i + 1]]
    for i in sorted(peaks, key=lambda i: -s[i])[:6]:
        r = scipy.optimize.minimize_scalar(
            lambda x: -sigma_max(A, B, C, D, [x])[0], bounds=(w[i - 1], w[i + 1]),
            method="bounded", options={"xatol": 1e-10 * w[i + 1]})
        best = max(best, -r.fun)
    return best


def badly_scaled(A, B, C, norm):
    """1e-8 ||M(norm)||_F > min |Re pole| for hinf_norm's Hamiltonian M (D = 0)."""
    M = np.block([[A, B @ B.T / norm], [-C.T @ C / norm, -A.T]])
    return 1e-8 * np.linalg.norm(M) > np.abs(np.linalg.eigvals(A).real).min()


def psd_sqrt(M):
    d, V = np.linalg.eigh(0.5 * (M + M.T))
    return V @ np.diag(np.sqrt(np.clip(d, 0, None))) @ V.T


def closed_loop(p, K_u):
    """(A_s + B1 K_u, B2, [Q^1/2; R^1/2 K_u], 0): w -> z of the shifted closed loop."""
    C = np.vstack([psd_sqrt(p["Q"]), psd_sqrt(p["R"]) @ K_u])
    return shifted_A(p) + p["B1"] @ K_u, p["B2"], C, np.zeros((C.shape[0], p["B2"].shape[1]))


def rel(x, y):  # relative Frobenius distance of x from y
    return np.linalg.norm(np.asarray(x) - np.asarray(y)) / np.linalg.norm(y)


# --- The study: every number computed once, shared by the tests -------------------------------
@functools.lru_cache(maxsize=None)
def study():
    rng = np.random.default_rng(SEED)
    problems = [random_problem(rng) for _ in range(N_PROBLEMS)]
    systems = [random_system(rng) for _ in range(N_SYSTEMS)]
    g_rrl, g_tight = ([r["critical_gamma"] for r in run_rrl(
        [game_case(p, 1.0, critical_gamma={"tol": tol}) for p in problems])]
        for tol in (CRITICAL_GAMMA_TOL, CRITICAL_GAMMA_TIGHT_TOL))
    g_ref = [reference_gamma_star(p, g) for p, g in zip(problems, g_rrl)]
    eps = np.exp(rng.uniform(*np.log(MAIN_EPS_RANGE), N_PROBLEMS))
    gammas = [g * (1 + e) for g, e in zip(g_ref, eps)]
    solved = run_rrl([game_case(p, g) for p, g in zip(problems, gammas)])
    below = run_rrl([game_case(p, g * (1 - BELOW_MARGIN)) for p, g in zip(problems, g_ref)])
    norms = run_rrl([{"system": {k: v.tolist() for k, v in s.items()}} for s in systems])
    return dict(problems=problems, systems=systems, g_rrl=g_rrl, g_tight=g_tight, g_ref=g_ref,
                gammas=gammas,
                eps=eps, solved=solved, below=below, norms=[r["hinf_norm"] for r in norms])


@functools.lru_cache(maxsize=None)
def near_study():
    """gamma = gamma*_ref (1 + eps) for NEAR_EPS, on the first N_NEAR problems with n >= 2."""
    st = study()
    picks = [i for i, p in enumerate(st["problems"]) if len(p["A"]) >= 2][:N_NEAR]
    cases = [(i, e) for i in picks for e in NEAR_EPS]
    out = run_rrl([game_case(st["problems"][i], st["g_ref"][i] * (1 + e)) for i, e in cases])
    return picks, cases, out


def kind_of_gamma_star(p, g_star):
    """'axis' if just below gamma* the Hamiltonian has imaginary-axis eigenvalues, else
    'blow-up' (P grows without bound at gamma*, X1 singular)."""
    a = shifted_A(p)
    s1, s2 = s_parts(p, g_star * (1 - 1e-6))
    H = np.block([[a, s2 - s1], [-p["Q"], -a.T]])
    return "axis" if np.abs(np.linalg.eigvals(H).real).min() <= 1e-8 * np.linalg.norm(H) \
        else "blow-up"


def report(name, worst, where=""):
    print(f"[hinf-reference] {name}: {worst:.3g}{where}")


@functools.lru_cache(maxsize=None)
def main_reference(i):
    """scipy's X for main problem i and the P tolerance there."""
    st = study()
    p, g = st["problems"][i], st["gammas"][i]
    X = reference_P(p, g)
    return X, (None if X is None else p_tolerance(p, g, X, seed=(SEED, i)))


# --- Tests ------------------------------------------------------------------------------------
class AgreesWithScipy(unittest.TestCase):
    def test_P_and_gains_match_scipy(self):
        st, worst, worst_ratio, worst_res, ill = study(), 0.0, 0.0, 0.0, 0
        for i, (p, g, r) in enumerate(zip(st["problems"], st["gammas"], st["solved"])):
            with self.subTest(problem=i, eps=st["eps"][i]):
                X, tol = main_reference(i)
                self.assertIsNotNone(X, "scipy found no solution above gamma*")
                self.assertTrue(r["solve"]["ok"], r["solve"].get("error"))
                res = normwise_residual(p, g, np.array(r["solve"]["P"]))
                worst_res = max(worst_res, res)
                self.assertLessEqual(res, P_BACKWARD_TOL)
                if tol > P_COMPARABLE_TOL:
                    ill += 1
                    continue
                err = rel(r["solve"]["P"], X)
                worst, worst_ratio = max(worst, err), max(worst_ratio, err / tol)
                self.assertLessEqual(err, tol)
                self.check_gains(p, g, r["solve"], X, tol)
        report(f"P, worst relative error ({N_PROBLEMS - ill} problems compared, {ill} too "
               "ill-conditioned)", worst, f" (worst error/tolerance {worst_ratio:.3g})")
        report("P, worst normwise residual (all problems)", worst_res)

    def check_gains(self, p, gamma, sol, X, p_tol):
        """K_u = -R^-1 B1'P, K_w = gamma^-2 B2'P: within the error P's tolerance induces."""
        map_u = np.linalg.solve(p["R"], p["B1"].T)
        K_u, K_w = -map_u @ X, p["B2"].T @ X / gamma**2
        bound = 2 * p_tol * np.linalg.norm(X)
        self.assertLessEqual(np.linalg.norm(np.array(sol["K_u"]) - K_u),
                             bound * np.linalg.norm(map_u, 2) + 1e-300)
        self.assertLessEqual(np.linalg.norm(np.array(sol["K_w"]) - K_w),
                             bound * np.linalg.norm(p["B2"], 2) / gamma**2 + 1e-300)

    def test_sign_method_agrees(self):
        st = study()
        for i, (p, g, r) in enumerate(zip(st["problems"], st["gammas"], st["solved"])):
            with self.subTest(problem=i):
                if st["eps"][i] < 1e-3:
                    continue  # the sign iteration has no polishing: not that close to gamma*
                X, tol = main_reference(i)
                self.assertTrue(r["sign"]["ok"], r["sign"].get("error"))
                if tol <= P_COMPARABLE_TOL:
                    self.assertLessEqual(rel(r["sign"]["P"], X), tol)

    def test_below_gamma_star_both_refuse(self):
        st = study()
        for i, (p, g, r) in enumerate(zip(st["problems"], st["g_ref"], st["below"])):
            with self.subTest(problem=i):
                self.assertFalse(r["solve"]["ok"])
                self.assertTrue(r["solve"]["refusal"], r["solve"].get("error"))
                self.assertFalse(r["sign"]["ok"])
                self.assertFalse(reference_solvable(p, g * (1 - BELOW_MARGIN)))

    def test_critical_gamma_matches_bisection(self):
        st = study()
        kinds = [kind_of_gamma_star(p, g) for p, g in zip(st["problems"], st["g_ref"])]
        print(f"[hinf-reference] gamma* kinds: {kinds.count('axis')} axis, "
              f"{kinds.count('blow-up')} blow-up")
        for tol, key in ((CRITICAL_GAMMA_TOL, "g_rrl"), (CRITICAL_GAMMA_TIGHT_TOL, "g_tight")):
            worst, worst_at = 0.0, ""
            for i, (p, g_rrl, g_ref) in enumerate(zip(st["problems"], st[key], st["g_ref"])):
                with self.subTest(problem=i, tol=tol, gamma_star=g_ref):
                    rounding = GAMMA_ROUNDING_FACTOR * EPS * gamma_condition(p, g_ref)
                    err = (g_rrl - g_ref) / g_ref
                    if abs(err) > worst:
                        worst, worst_at = abs(err), f" (problem {i}, {kinds[i]}, {g_ref:.4g})"
                    # critical_gamma returns the upper end of its final bracket: not below gamma*.
                    self.assertGreaterEqual(err, -(REFERENCE_GAMMA_TOL + rounding))
                    self.assertLessEqual(err, tol + REFERENCE_GAMMA_TOL + rounding)
            report(f"gamma* (tol {tol:.0e}), worst relative error", worst, worst_at)

    def test_closed_loop_norm_matches_sweep(self):
        st, worst, worst_bad, n_bad = study(), 0.0, 0.0, 0
        for i, (p, g, r) in enumerate(zip(st["problems"], st["gammas"], st["solved"])):
            with self.subTest(problem=i):
                norm = r["closed_loop_hinf_norm"]
                self.assertIsInstance(norm, float, norm)
                A, B, C, D = closed_loop(p, np.array(r["solve"]["K_u"]))
                swept, bad = sweep_norm(A, B, C, D), badly_scaled(A, B, C, norm)
                err = abs(norm - swept) / swept
                n_bad += bad
                worst, worst_bad = (worst, max(worst_bad, err)) if bad else (max(worst, err),
                                                                              worst_bad)
                self.assertLessEqual(norm, swept * (1 + NORM_TOL))
                self.assertLessEqual(err, NORM_TOL_BADLY_SCALED if bad else NORM_TOL)
                self.assertLessEqual(norm, g * (1 + NORM_BOUND_SLACK))
        report("closed-loop H-inf norm vs sweep, worst relative error", worst,
               f" ({N_PROBLEMS - n_bad} loops; {n_bad} badly scaled: worst {worst_bad:.3g})")

    def test_hinf_norm_matches_sweep(self):
        st, worst = study(), 0.0
        for i, (s, norm) in enumerate(zip(st["systems"], st["norms"])):
            with self.subTest(system=i):
                self.assertIsInstance(norm, float, norm)
                swept = sweep_norm(s["A"], s["B"], s["C"], s["D"])
                worst = max(worst, abs(norm - swept) / swept)
                self.assertLessEqual(abs(norm - swept) / swept, NORM_TOL)
        report("plain-system H-inf norm vs sweep, worst relative error", worst)


class NearCriticalGamma(unittest.TestCase):
    """gamma -> gamma*: P grows without bound (blow-up kind) or A_s - SP approaches the imaginary
    axis (axis kind); the ARE's condition number grows, and rrl may refuse once P cannot be
    computed accurately enough, but only within NEAR_NO_REFUSAL_EPS of gamma*."""

    def test_P_tracks_scipy_or_refuses_for_accuracy(self):
        st = study()
        picks, cases, out = near_study()
        rows = {e: dict(solved=0, refused=0, ill=0, worst=0.0, ratio=0.0, tol=0.0)
                for e in NEAR_EPS}
        for (i, e), r in zip(cases, out):
            with self.subTest(problem=i, eps=e):
                row = rows[e]
                p, g = st["problems"][i], st["g_ref"][i] * (1 + e)
                if not r["solve"]["ok"]:
                    row["refused"] += 1
                    self.assertLess(e, NEAR_NO_REFUSAL_EPS, r["solve"]["error"])
                    self.assertTrue(any(k in r["solve"]["error"] for k in ACCURACY_REFUSALS),
                                    r["solve"]["error"])
                    continue
                X = reference_P(p, g)
                self.assertIsNotNone(X)
                P = np.array(r["solve"]["P"])
                self.assertLessEqual(normwise_residual(p, g, P), P_BACKWARD_TOL)
                row["solved"] += 1
                tol = p_tolerance(p, g, X, seed=(SEED, i, NEAR_EPS.index(e)))
                row["tol"] = max(row["tol"], tol)
                if tol > P_COMPARABLE_TOL:
                    row["ill"] += 1
                    continue
                row["worst"] = max(row["worst"], rel(P, X))
                row["ratio"] = max(row["ratio"], rel(P, X) / tol)
                self.assertLessEqual(rel(P, X), tol)
        kinds = [kind_of_gamma_star(st["problems"][i], st["g_ref"][i]) for i in picks]
        print(f"[hinf-reference] near gamma*: {len(picks)} problems, "
              f"{kinds.count('blow-up')} blow-up, {kinds.count('axis')} axis")
        for e, row in rows.items():
            print(f"[hinf-reference] near gamma*, eps {e:.0e}: solved {row['solved']} (compared "
                  f"{row['solved'] - row['ill']}), refused {row['refused']}, worst P error "
                  f"{row['worst']:.3g} (error/tolerance {row['ratio']:.3g}, largest tolerance "
                  f"{row['tol']:.3g})")

    def test_P_grows_monotonically(self):
        """P(gamma) decreases (Loewner order) as gamma grows: lambda_max(P) must not fall as
        eps shrinks, by more than P_MONOTONE_SLACK."""
        picks, cases, out = near_study()
        for i in picks:
            with self.subTest(problem=i):
                lams = [np.linalg.eigvalsh(np.array(r["solve"]["P"])).max()
                        for (j, e), r in zip(cases, out) if j == i and r["solve"]["ok"]]
                for bigger_eps, smaller_eps in zip(lams, lams[1:]):
                    self.assertGreaterEqual(smaller_eps, bigger_eps * (1 - P_MONOTONE_SLACK))


def main():
    argv = list(sys.argv)
    if "--cases" in argv:
        k = argv.index("--cases")
        os.environ["RRL_HINF_CASES"] = argv[k + 1]
        del argv[k:k + 2]
    unittest.main(argv=argv, verbosity=2)


if __name__ == "__main__":
    main()
