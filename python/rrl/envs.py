"""Gymnasium-style environments of the paper's swing-up tasks, with an adversary channel.

Each step is one RK4 step of dt = 0.01 s on the C++ plant (the task's transition()), with u and
w held; the reward is the paper's augmented reward q(x, u, w) of (3.15) at the state the step
starts from, times dt: for the pendulum q = cos(theta) - 1 - 0.05 u^2 + gamma^2 w^2 (A.3), for
the cart-pole the saturating costs of (C.7-C.10). `terminated` is the task's failure
(over-rotation |theta| > 5 pi, or the cart beyond the track), which also adds the paper's
terminal reward times its duration (r = -2 for 0.5 s, the cart-pole's -1 for 0.5 s);
`truncated` is the end of the 20 s trial. The disturber (adversary) acts through w:
`step((u, w))`, with `adversary_action_space` its box; `step(u)` means w = 0. The zero-sum
game's adversary receives -reward.

gymnasium.Env is the base class when gymnasium is installed; it is not required.
"""

import numpy as np

from . import _rrl
from .spaces import Box

try:  # pragma: no cover - depends on what is installed
    import gymnasium as _gym

    _Env = _gym.Env
except ImportError:  # pragma: no cover
    _gym = None
    _Env = object


def _vector(value, size, what):
    """value as a float64 vector of `size` finite numbers, or ValueError."""
    try:
        v = np.asarray(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be an array of {size} numbers") from None
    if v.size != size:
        raise ValueError(f"{what} must have {size} entries, not {v.size}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{what} must be finite")
    return v


class _SwingUpEnv(_Env):
    """What both swing-up environments share; see the module docstring."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, task, u_max, w_max, dt):
        self.task = task
        self.dt = float(dt)
        if not (np.isfinite(self.dt) and self.dt > 0):
            raise ValueError("dt must be finite and > 0")
        plant = task.plant
        self._m, self._l = plant.n_controls, plant.n_disturbances
        self.max_steps = int(round(task.trial_duration / self.dt))
        self.action_space = Box(-np.asarray(u_max, float), np.asarray(u_max, float),
                                (self._m,), np.float64)
        self.adversary_action_space = Box(-np.asarray(w_max, float), np.asarray(w_max, float),
                                          (self._l,), np.float64)
        bound = self._observation_bound()
        self.observation_space = Box(-bound, bound, (plant.n_states,), np.float64)
        self.np_random = np.random.default_rng()
        self._x = None
        self._done = True

    def _observation_bound(self):
        raise NotImplementedError

    def reset(self, *, seed=None, options=None):
        """Starts an episode: theta(0) ~ U(-pi, pi) at rest, from np_random (seeded by `seed`);
        options={"theta0": a} starts at rest at angle a. Returns (observation, info)."""
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        options = options or {}
        if "theta0" in options:
            theta0 = float(options["theta0"])
            if not np.isfinite(theta0):
                raise ValueError("theta0 must be finite")
        else:
            theta0 = self.np_random.uniform(-np.pi, np.pi)
        self._x = np.asarray(self.task.start_at(theta0), dtype=np.float64)
        self._steps, self._t_up, self._done = 0, 0.0, False
        return self._x.copy(), {"t": 0.0, "t_up": 0.0}

    def _split(self, action):
        """(u, w) from `action`: a pair (u, w), or u alone (w = 0); clipped to the spaces."""
        if isinstance(action, tuple):
            if len(action) != 2:
                raise ValueError("action must be u or a pair (u, w)")
            u, w = action
            w = _vector(w, self._l, "w")
        else:
            u, w = action, np.zeros(self._l)
        u = _vector(u, self._m, "u")
        return (np.clip(u, self.action_space.low, self.action_space.high),
                np.clip(w, self.adversary_action_space.low, self.adversary_action_space.high))

    def step(self, action):
        """One dt under (u, w): (observation, reward, terminated, truncated, info)."""
        if self._done:
            raise RuntimeError("step: the episode is over (call reset)")
        u, w = self._split(action)
        x, q, failed, up = self.task.transition(self._x, u, w, self.dt)
        self._x = np.asarray(x, dtype=np.float64)
        self._steps += 1
        self._t_up += self.dt if up else 0.0
        reward = q * self.dt
        if failed:
            reward += self.task.terminal_reward * self.task.terminal_duration
        truncated = not failed and self._steps >= self.max_steps
        self._done = failed or truncated
        info = {"t": self._steps * self.dt, "t_up": self._t_up, "up": bool(up), "u": u, "w": w}
        return self._x.copy(), float(reward), bool(failed), bool(truncated), info

    @property
    def state(self):
        """The current state (a copy)."""
        return None if self._x is None else self._x.copy()

    def close(self):
        pass


class PendulumSwingUpEnv(_SwingUpEnv):
    """The pendulum swing-up of section 4.2: observation (theta, theta_dot), theta from
    upright and not wrapped; action u, the torque [N m], in [-u_max, u_max]; adversary w on the
    angular acceleration [rad/s^2], in [-w_max, w_max]. The paper bounds neither: u_max = 10
    (the range of the learners' dynamics model) and w_max = 5 are this environment's choice.
    `plant` sets pendulum parameters (a dict); `gamma` the weight of gamma^2 w^2 in the
    reward (default the task's 0.25)."""

    def __init__(self, plant=None, gamma=None, u_max=10.0, w_max=5.0, dt=0.01):
        task = _rrl.PendulumSwingUpTask(plant)
        if gamma is not None:
            task.gamma = gamma
        super().__init__(task, u_max, w_max, dt)

    def _observation_bound(self):
        # Twice the over-rotation that ends an episode (the last observation lies beyond it).
        return np.array([2 * self.task.over_rotation, np.inf])


class CartPoleSwingUpEnv(_SwingUpEnv):
    """The cart-pole swing-up of section 4.3: observation (x, v, theta, theta_dot); action the
    force u in [-u_max, u_max] = [-20, 20] N; adversary w = (w1, w2) on the cart's and the
    pole's accelerations within w_max = (1, 10), the task's saturating costs (C.9), which are
    infinite at the bounds: actions there are kept just inside."""

    def __init__(self, plant=None, dt=0.01):
        task = _rrl.CartPoleSwingUpTask(plant)
        super().__init__(task, task.u_max, task.w_max, dt)

    def _observation_bound(self):
        t = self.task
        return np.array([2 * t.plant.track, np.inf, 2 * t.over_rotation, np.inf])


_REGISTRY = {"PendulumSwingUp-v0": PendulumSwingUpEnv, "CartPoleSwingUp-v0": CartPoleSwingUpEnv}


def make(env_id, **kwargs):
    """The environment named env_id ("PendulumSwingUp-v0" or "CartPoleSwingUp-v0")."""
    if env_id not in _REGISTRY:
        raise ValueError(f"unknown environment '{env_id}' (known: {', '.join(_REGISTRY)})")
    return _REGISTRY[env_id](**kwargs)


if _gym is not None:  # pragma: no cover
    for _id, _cls in _REGISTRY.items():
        if _id not in _gym.registry:
            _gym.register(id=_id, entry_point=f"{__name__}:{_cls.__name__}")
