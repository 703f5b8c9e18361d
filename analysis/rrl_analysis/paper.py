"""What Morimoto & Doya (2005) print: the numbers and the reported facts the report compares
with, and the conditions of its figures that our runs repeat.

Not here, because the programs' outputs carry them: the learning settings as printed (each
summary.json's "printed_settings", next to our "settings") and Table 1's masses (table1.json's
"paper", from experiments/robustness_search.cc).
"""

import math

# --- 4.1, Fig. 3: the linear pendulum (the paper prints curves only) ---------------------------
FIG3_P = "converged close to the analytic solution (Fig. 3A/C; no numbers printed)"
FIG3_K = "converged close to (3.25), (3.26) (Fig. 3B; no numbers printed)"
FIG3_B = "converged to the exact model (A.2) (Fig. 3D; no numbers printed)"
FIG3_OFFSET = "none: V = -x'Px (4.2)"

# --- 4.2, Figs. 4-7: the pendulum swing-up ----------------------------------------------------
FIG4_LEARNS = {"adc": "learns the swing-up (Fig. 4A; no number printed)",
               "ac": "learns, faster than ADC (Fig. 4B; no number printed)",
               "vg-robust": "learns (Fig. 4C; no number printed)",
               "vg-standard": "learns, faster than VG robust (Fig. 4D; no number printed)"}
FIG5_VALUES = "not printed (Fig. 5 shows the surfaces)"
FIG5_RIDGE = "robust has the sharper ridge around (0, 0)"
FIG5_SLOPE = "robust has the smoother slope around (π, 0)"
FIG6_DISTURBER = "mainly disturbs around (0, 0)"
# Fig. 7: greedy swing-ups from θ(0) = 5π/6 for 20 s, (A) the training pendulum and (B) a
# heavier one with more friction.
FIG7_CONDITIONS = (("A", {"m": 1.0, "mu": 0.01}), ("B", {"m": 3.0, "mu": 0.5}))
FIG7_THETA0 = 5 * math.pi / 6
FIG7_DURATION = 20.0
FIG7_A = "both swing up (Fig. 7A, one pair)"
FIG7_B = "robust succeeds, standard fails (Fig. 7B, one pair)"

# 4.2.1: the smallest γ with which the scheme acquired the swing-up, found by hand by the sweep
# 1.0, 0.95, 0.90, ...
MIN_GAMMA = {"vg-robust": 0.25, "adc": 0.45}

# --- 4.3, Figs. 8-9: the cart-pole swing-up ---------------------------------------------------
FIG8_MASSES = (0.10, 0.15, 0.20, 0.25, 0.30, 0.35)    # kg, the x axis of Fig. 8
FIG8_AT_035 = {"vg-robust": 0.80, "vg-standard": 0.30}  # "about 80 %" and "about 30 %"
FIG8_PRINTED = {0.35: "robust about 80 %, standard about 30 %"}
FIG8_OTHER = "drawn only (Fig. 8)"
FIG8_TARGETS = "robust above standard; 80 % vs 30 % at 0.35 kg"
# Fig. 9: the changed cart-pole, from rest at the bottom.
FIG9_CONDITION = {"mp": 0.35, "mu_p": 0.005, "mc": 1.5}
FIG9_THETA0 = math.pi
FIG9_DURATION = 20.0
FIG9_PAIR = "robust swings up, standard fails (Fig. 9, one pair)"
