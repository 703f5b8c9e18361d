"""The game Riccati solver, gamma*, the H-infinity norm and the closed-loop certificate,
against scipy."""

import numpy as np
import pytest
import scipy.linalg

import rrl

RICCATI_TOL = 1e-8  # relative, on P (both solvers are backward stable; well-conditioned cases)
GAMMA_TOL = 1e-6


def random_problem(rng, n, m, l, tau):
    """A random game with a stabilisable (A, B1) and gamma 1.5 gamma*."""
    A = rng.normal(size=(n, n))
    B1, B2 = rng.normal(size=(n, m)), rng.normal(size=(n, l))
    C = rng.normal(size=(n, n))
    Q = C @ C.T + 0.1 * np.eye(n)
    D = rng.normal(size=(m, m))
    R = D @ D.T + 0.5 * np.eye(m)
    p = rrl.GameProblem(A, B1, B2, Q, R, gamma=1.0, tau=tau)
    return p.with_gamma(1.5 * rrl.critical_gamma(p, hi=1.0))


def scipy_game_solution(p):
    """The game ARE as scipy's CARE: B = [B1 B2], R = diag(R, -gamma^2 I), A shifted by tau."""
    B = np.hstack([p.B1, p.B2])
    l = p.B2.shape[1]
    R = scipy.linalg.block_diag(p.R, -p.gamma**2 * np.eye(l))
    return scipy.linalg.solve_continuous_are(p.shifted_A(), B, p.Q, R)


@pytest.mark.parametrize("seed", range(8))
def test_riccati_solution_matches_scipy(seed):
    rng = np.random.default_rng(seed)
    n, m, l = rng.integers(2, 6), rng.integers(1, 3), rng.integers(1, 3)
    tau = np.inf if seed % 2 else rng.uniform(0.5, 5)
    p = random_problem(rng, n, m, l, tau)
    s = rrl.solve_game_riccati(p)
    P = scipy_game_solution(p)
    np.testing.assert_allclose(s.P, P, rtol=RICCATI_TOL, atol=RICCATI_TOL * np.abs(P).max())
    np.testing.assert_allclose(s.K_u, -np.linalg.solve(p.R, p.B1.T @ P),
                               rtol=1e-6, atol=1e-6 * np.abs(s.K_u).max())
    assert s.game_shifted_hurwitz and s.residual < 1e-10
    # The certificate: the closed loop with u = K_u x attenuates w by at most gamma.
    assert rrl.closed_loop_hinf_norm(p, s.K_u) <= p.gamma * (1 + 1e-9)


def test_no_solution_below_gamma_star():
    p = rrl.linear_pendulum_game(gamma=1.0)
    g = rrl.critical_gamma(p)
    rrl.solve_game_riccati(p.with_gamma(g * (1 + GAMMA_TOL)))
    with pytest.raises(rrl.NoStabilisingSolution):
        rrl.solve_game_riccati(p.with_gamma(g * (1 - 1e-3)))
    assert issubclass(rrl.NoStabilisingSolution, RuntimeError)


def test_hinf_norm_is_the_peak_of_the_frequency_response():
    rng = np.random.default_rng(1)
    A = rng.normal(size=(4, 4))
    A -= (np.max(np.linalg.eigvals(A).real) + 0.3) * np.eye(4)  # Hurwitz
    B, C = rng.normal(size=(4, 2)), rng.normal(size=(3, 4))
    norm = rrl.hinf_norm(A, B, C)
    omegas = np.concatenate([[0.0], np.logspace(-3, 3, 4000)])
    peak = max(np.linalg.svd(C @ np.linalg.solve(1j * w * np.eye(4) - A, B), compute_uv=False)[0]
               for w in omegas)
    assert peak <= norm * (1 + 1e-9)
    assert peak >= norm * (1 - 1e-3)  # the grid comes close to the peak


def test_bad_problems_raise_value_errors():
    with pytest.raises(ValueError, match="must be a matrix"):
        rrl.GameProblem("A", [[1]], [[1]], [[1]], [[1]])
    with pytest.raises(ValueError):
        rrl.GameProblem(np.ones((2, 3)), np.ones((2, 1)), np.ones((2, 1)), np.eye(2), np.eye(1))
    with pytest.raises(ValueError):
        rrl.GameProblem(np.eye(2), np.ones((2, 1)), np.ones((2, 1)), np.eye(2), -np.eye(1))
    with pytest.raises(ValueError, match="Hurwitz"):
        rrl.hinf_norm(np.eye(2), np.ones((2, 1)), np.ones((1, 2)))
