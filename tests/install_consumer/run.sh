#!/usr/bin/env bash
# Installs the built rrl into a scratch prefix, builds this outside project against it, runs it,
# and checks the installed programs.
# usage: run.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
"$work/build/consumer"
# The programs are installed as rrl-NAME, nothing else is in bin/, and each answers --version
# with its own name and the version of include/rrl/version.h.
version=$(sed -n 's/^#define RRL_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\)$/\2/p' \
          "$here/../../include/rrl/version.h" | paste -sd.)
installed=$(cd "$work/prefix/bin" && ls | sort | paste -sd' ')
expected="rrl-cartpole_swingup rrl-evaluate rrl-evaluate_grid rrl-linear_hinf rrl-pendulum_swingup rrl-robustness_search"
[ "$installed" = "$expected" ] || { echo "installed programs: $installed (expected $expected)"; exit 1; }
for program in $expected; do
  line=$("$work/prefix/bin/$program" --version)
  case "$line" in
    "${program#rrl-} rrl $version (commit "*) ;;
    *) echo "$program --version: unexpected line: $line"; exit 1 ;;
  esac
done
test -f "$work/prefix/share/doc/rrl/LICENSE" || { echo "LICENSE not installed"; exit 1; }
