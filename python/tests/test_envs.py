"""The Gymnasium-style environments: seeding, spaces, the paper's reward and termination, and
the adversary channel."""

import numpy as np
import pytest

import rrl

DT = 0.01


def rollout(env, seed, steps, adversary=False):
    """Observations and rewards of `steps` random actions (the spaces seeded with `seed`)."""
    obs, _ = env.reset(seed=seed)
    env.action_space.seed(seed)
    env.adversary_action_space.seed(seed + 1)
    out = [obs]
    rewards = []
    for _ in range(steps):
        u = env.action_space.sample()
        action = (u, env.adversary_action_space.sample()) if adversary else u
        obs, r, terminated, truncated, _ = env.step(action)
        out.append(obs)
        rewards.append(r)
        if terminated or truncated:
            break
    return np.array(out), np.array(rewards)


@pytest.mark.parametrize("make", [rrl.PendulumSwingUpEnv, rrl.CartPoleSwingUpEnv])
def test_seeding_reproduces_trajectories(make):
    a, ra = rollout(make(), 5, 100, adversary=True)
    b, rb = rollout(make(), 5, 100, adversary=True)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(ra, rb)
    c, _ = rollout(make(), 6, 100, adversary=True)
    assert not np.array_equal(a[0], c[0])


def test_spaces_have_the_documented_bounds():
    env = rrl.PendulumSwingUpEnv()
    assert env.action_space.shape == (1,) and env.action_space.dtype == np.float64
    np.testing.assert_array_equal(env.action_space.high, [10.0])
    np.testing.assert_array_equal(env.adversary_action_space.low, [-5.0])
    assert env.observation_space.shape == (2,)
    cart = rrl.make("CartPoleSwingUp-v0")
    np.testing.assert_array_equal(cart.action_space.high, [20.0])
    np.testing.assert_array_equal(cart.adversary_action_space.high, [1.0, 10.0])
    for space in (env.action_space, cart.adversary_action_space):
        space.seed(2)
        first = [space.sample() for _ in range(50)]
        space.seed(2)
        assert all(np.array_equal(x, space.sample()) for x in first)
        assert all(space.contains(x) for x in first)
    obs, _ = rollout(env, 1, 2000)
    assert all(env.observation_space.contains(o) for o in obs)


def test_reward_and_step_are_the_papers():
    env = rrl.PendulumSwingUpEnv(gamma=0.5)
    x, info = env.reset(seed=0)
    assert info == {"t": 0.0, "t_up": 0.0} and x[1] == 0.0 and -np.pi <= x[0] <= np.pi
    u, w = np.array([1.5]), np.array([0.7])
    obs, reward, terminated, truncated, info = env.step((u, w))
    q = np.cos(x[0]) - 1 - 0.05 * u[0] ** 2 + 0.5**2 * w[0] ** 2  # (A.3) with gamma^2 w^2
    assert reward == pytest.approx(q * DT, rel=1e-14)
    np.testing.assert_array_equal(obs, rrl.Pendulum().rk4_step(x, u, w, DT))
    assert not terminated and not truncated and info["t"] == DT


def test_terminated_on_over_rotation_and_truncated_at_twenty_seconds():
    env = rrl.PendulumSwingUpEnv()
    env.reset(options={"theta0": 0.5})
    steps = 0
    while True:  # full torque spins the pendulum past 5 pi
        obs, reward, terminated, truncated, _ = env.step([10.0])
        steps += 1
        if terminated or truncated:
            break
    assert terminated and not truncated and abs(obs[0]) > 5 * np.pi and steps < 2000
    assert reward < -2 * 0.5 + 1e-9  # the terminal reward r = -2 for 0.5 s is paid
    with pytest.raises(RuntimeError, match="episode is over"):
        env.step([0.0])
    env.reset(options={"theta0": np.pi})  # hanging at rest: nothing happens for 20 s
    for k in range(2000):
        _, _, terminated, truncated, info = env.step([0.0])
        assert not terminated and truncated == (k == 1999)
    assert info["t"] == pytest.approx(20.0) and info["t_up"] == 0.0


def test_the_cart_pole_terminates_at_the_track_end():
    env = rrl.CartPoleSwingUpEnv()
    env.reset(options={"theta0": 0.0})
    for _ in range(2000):
        obs, _, terminated, truncated, _ = env.step(([20.0], [1.0, 0.0]))  # clipped inside
        if terminated:
            break
    assert terminated and not truncated and obs[0] > 3.6


def test_the_adversary_changes_the_trajectory():
    env = rrl.PendulumSwingUpEnv()
    env.reset(options={"theta0": 1.0})
    calm = env.step([0.0])[0]
    env.reset(options={"theta0": 1.0})
    pushed = env.step(([0.0], [2.0]))[0]
    assert pushed[1] > calm[1]


def test_bad_actions_raise_value_errors():
    env = rrl.PendulumSwingUpEnv()
    env.reset(seed=1)
    with pytest.raises(ValueError, match="u must have 1 entries, not 2"):
        env.step([1.0, 2.0])
    with pytest.raises(ValueError, match="w must be finite"):
        env.step(([0.0], [np.nan]))
    with pytest.raises(ValueError, match="unknown environment"):
        rrl.make("Pendulum-v1")
    with pytest.raises(ValueError, match="pendulum: parameter m"):
        rrl.PendulumSwingUpEnv(plant={"m": 0})
