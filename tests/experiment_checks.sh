#!/usr/bin/env bash
# Checks of the experiment programs as a user runs them.
#   experiment_checks.sh BIN_DIR linear-targets SEED   Fig. 3 targets (issue 3, item 4) with the defaults
#   experiment_checks.sh BIN_DIR thread-determinism    byte-identical results for any --threads
set -euo pipefail
bin=$1 check=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

case "$check" in
  linear-targets)
    seed=$3
    "$bin/linear_hinf" --out "$work/fig3" --seed "$seed" > /dev/null
    /usr/bin/python3 - "$work/fig3/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
# Issue 3, item 4: gains within 10%, P within 15%, B1_hat within 2% of (0, 1/ml^2); the
# analytic P solves the game Riccati equation to a relative residual below 1e-10; the learned
# closed loops' H-infinity norms (shifted system) stay below gamma.
limits = {"K_u": 0.10, "K_w": 0.10, "P": 0.15}
bad = []
for learner in ("adc", "value_gradient"):
    for key, limit in limits.items():
        e = s["relative_errors"][learner][key]
        if not e <= limit:
            bad.append(f"{learner} {key} off by {e:.3f} > {limit}")
    norm = s[learner]["hinf_norm_shifted"]
    if norm is None or not norm <= s["gamma"]:
        bad.append(f"{learner} closed-loop H-infinity norm {norm} not <= gamma {s['gamma']}")
if not s["relative_errors"]["value_gradient"]["B1_hat"] <= 0.02:
    bad.append("B1_hat off by more than 2%")
if not s["analytic"]["residual"] < 1e-10:
    bad.append(f"analytic residual {s['analytic']['residual']}")
if not s["analytic"]["hinf_norm_shifted"] <= s["gamma"]:
    bad.append("analytic closed-loop norm above gamma")
if bad:
    print("seed", s["seed"], ":", "; ".join(bad))
    sys.exit(1)
print("seed", s["seed"], "meets the Fig. 3 targets:", json.dumps(s["relative_errors"]))
PY
    ;;
  thread-determinism)
    for t in 1 2; do
      "$bin/pendulum_swingup" --scheme vg-robust --controllers 3 --trials 15 --threads $t --out "$work/t$t" --quiet > /dev/null
      "$bin/pendulum_swingup" --scheme adc --controllers 2 --trials 10 --threads $t --out "$work/a$t" --quiet > /dev/null
    done
    diff -r "$work/t1" "$work/t2" > /dev/null || { echo "vg-robust results differ between --threads 1 and 2"; exit 1; }
    diff -r "$work/a1" "$work/a2" > /dev/null || { echo "adc results differ between --threads 1 and 2"; exit 1; }
    # and a rerun with the same seed is byte-identical too
    "$bin/pendulum_swingup" --scheme vg-robust --controllers 3 --trials 15 --threads 2 --out "$work/again" --quiet > /dev/null
    diff -r "$work/t1" "$work/again" > /dev/null || { echo "a rerun with the same seed differs"; exit 1; }
    echo "identical for --threads 1 and 2, and on a rerun"
    ;;
  *) echo "unknown check $check"; exit 2 ;;
esac
