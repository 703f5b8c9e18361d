#!/usr/bin/env bash
# DcMotorExample.LearnsSwingUpWithDefaultRate (tests/CMakeLists.txt): examples/dc_motor built
# against an installed copy of rrl (its run.sh) learns one standard controller, seed 1, 1000
# trials, with the recipe's LearnerSettings{} (the default rate rule, no hand-tuned η), and that
# controller must swing up greedily from rest at 5π/6 (dc_motor evaluate: t_up > 5 s).
# usage: dc_motor_example.sh BUILD_DIR WORK_DIR. Exit 0 when it does, 4 when not, else the
# failing step's code.
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
bash "$here/../examples/dc_motor/run.sh" "$build" "$work" learn --scheme vg-standard \
  --controllers 1 --trials 1000 --seed 1 --threads 2 --quiet --out "$work/learn"
"$work/build/dc_motor" evaluate --controller "$work/learn/controller-0.json" > "$work/evaluate.json"
if ! grep -q '"success":true' "$work/evaluate.json"; then
  echo "dc_motor_example: no greedy swing-up from 5π/6: $(cat "$work/evaluate.json")" >&2
  exit 4
fi
