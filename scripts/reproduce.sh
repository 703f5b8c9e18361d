#!/usr/bin/env bash
# The main job: installs what is missing, builds, and reproduces the paper's experiments into
# ./results (figures as PNG, data, and report.md). Append --quick for a smoke version.
set -euo pipefail
cd "$(dirname "$0")/.."
RRL_BUILD_TARGET=experiments bash scripts/setup.sh  # the programs only: tests build in test.sh
exec /usr/bin/python3 analysis/reproduce.py --out results "$@"
