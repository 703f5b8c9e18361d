"""Plants: the flow, RK4 and the exact Jacobians against numpy central differences."""

import numpy as np
import pytest

import rrl

# Central differences of step H have error O(H^2 f''') plus rounding O(eps/H).
H = 1e-6
JACOBIAN_TOL = 1e-6


def central_differences(f, x, u, w):
    """df/dx, df/du, df/dw by central differences of f."""
    parts = [np.array(x, float), np.array(u, float), np.array(w, float)]
    out = []
    for k in range(3):
        cols = []
        for i in range(parts[k].size):
            plus = [p.copy() for p in parts]
            minus = [p.copy() for p in parts]
            plus[k][i] += H
            minus[k][i] -= H
            cols.append((f(*plus) - f(*minus)) / (2 * H))
        out.append(np.array(cols).T)
    return out


PLANTS = [
    (rrl.Pendulum(m=1.3, l=0.7, mu=0.05), 2, 1, 1),
    (rrl.LinearPendulum(m=0.8), 2, 1, 1),
    (rrl.CartPole(mp=0.3, mu_c=0.01), 4, 1, 2),
]


@pytest.mark.parametrize("plant,n,m,l", PLANTS, ids=lambda p: getattr(p, "name", ""))
def test_jacobians_match_central_differences(plant, n, m, l):
    rng = np.random.default_rng(7)
    for _ in range(5):
        x = rng.uniform(-2, 2, n)
        if n == 4:
            x[1] = rng.uniform(0.5, 2)  # away from the Coulomb friction's kink at v = 0
        u, w = rng.uniform(-3, 3, m), rng.uniform(-1, 1, l)
        jac = plant.jacobians(x, u, w)
        np.testing.assert_array_equal(jac.f, plant.f(x, u, w))
        dx, du, dw = central_differences(plant.f, x, u, w)
        for exact, approx in ((jac.dfdx, dx), (jac.dfdu, du), (jac.dfdw, dw)):
            assert exact.shape == approx.shape
            np.testing.assert_allclose(exact, approx, rtol=JACOBIAN_TOL, atol=JACOBIAN_TOL)


def test_linear_pendulum_matrices_are_its_jacobians():
    p = rrl.LinearPendulum(m=2.0, l=0.5, mu=0.1)
    jac = p.jacobians([0.1, 0.2], [0.3], [0.0])
    np.testing.assert_array_equal(jac.dfdx, p.A())
    np.testing.assert_array_equal(jac.dfdu[:, 0], p.B1())
    np.testing.assert_array_equal(jac.dfdw[:, 0], p.B2())


def python_rk4(plant, x, u, w, dt):
    """RK4 written in numpy in the order of rrl::plant::rk4_step."""
    k1 = plant.f(x, u, w)
    k2 = plant.f(x + (0.5 * dt) * k1, u, w)
    k3 = plant.f(x + (0.5 * dt) * k2, u, w)
    k4 = plant.f(x + dt * k3, u, w)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def test_rk4_step_is_the_numpy_rk4_to_the_last_bit():
    rng = np.random.default_rng(3)
    for plant, n, m, l in PLANTS:
        x = rng.uniform(-1, 1, n)
        u, w = rng.uniform(-1, 1, m), rng.uniform(-1, 1, l)
        np.testing.assert_array_equal(plant.rk4_step(x, u, w, 0.01),
                                      python_rk4(plant, x, u, w, 0.01))


def test_parameters_are_named_and_validated():
    p = rrl.Pendulum(m=2.0)
    assert p.parameters() == {"m": 2.0, "l": 1.0, "g": 9.8, "mu": 0.01}
    p.l = 0.5
    assert p.l == 0.5
    with pytest.raises(ValueError, match=r"^pendulum: parameter m = -1 kg must be > 0$"):
        rrl.Pendulum(m=-1)
    with pytest.raises(ValueError, match=r"unknown parameter 'mass' \(known: m, l, g, mu\)"):
        rrl.Pendulum(mass=1)
    with pytest.raises(ValueError, match="must be >= 0"):
        p.g = -1.0
    assert p.g == 9.8  # unchanged after the refusal
    with pytest.raises(ValueError, match="must be a number"):
        rrl.CartPole(mc="heavy")
    assert rrl.CartPole.state_names == ("x", "v", "theta", "theta_dot")
    assert (rrl.CartPole.n_states, rrl.CartPole.n_controls, rrl.CartPole.n_disturbances) == (4, 1, 2)


def test_bad_vectors_raise_value_errors():
    p = rrl.Pendulum()
    with pytest.raises(ValueError, match="^x must have 2 entries, not 3$"):
        p.f([0, 0, 0], [0], [0])
    with pytest.raises(ValueError, match="^u must be finite$"):
        p.f([0, 0], [np.nan], [0])
    with pytest.raises(ValueError, match="^w must be an array of 1 numbers$"):
        p.f([0, 0], [0], "strong")
    with pytest.raises(ValueError, match="^dt must be > 0$"):
        p.rk4_step([0, 0], [0], [0], dt=-0.01)
