"""Task constants that the programs' outputs do not carry, each copied from the C++ source
named next to it. Where an output carries a constant (summary.json "parameters": the cart-pole's
track and training mass; evaluate's result: θ(0), the trial length), it is read from there."""

import math


def linear_pendulum(m=1.0, l=1.0, g=9.8, mu=0.01):
    """A, B1 of the linear pendulum (appendix B, B.1), as include/rrl/plant/pendulum.h's
    LinearPendulum (defaults m = l = 1, g = 9.8, μ = 0.01; linear_hinf's summary.json has no
    "parameters"): A = [[0, 1], [g/l, -μ/(m l²)]], B1 = (0, 1/(m l²))."""
    return [[0.0, 1.0], [g / l, -mu / (m * l * l)]], [0.0, 1.0 / (m * l * l)]


# include/rrl/problem/pendulum_swing_up.h, PendulumSwingUp
PENDULUM_TRIAL = 20.0               # trial_duration [s]
PENDULUM_SUCCESS_TIME = 5.0         # success_time: a test succeeds when t_up > 5 s
PENDULUM_UP_ANGLE = math.pi / 4     # up_angle: "up" is |θ wrapped| < π/4

# experiments/search_table1.cc, table1: the masses are searched from the training m = 1 kg up
# to 10 m; a value at the top end (status passes_to_bound) is a lower bound only.
TABLE1_SEARCH_UPPER = 10.0
