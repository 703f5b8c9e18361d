#!/usr/bin/env bash
# The C++ files are as clang-format makes them (.clang-format: Google style, 100 columns).
# Checks every *.h and *.cc file git tracks with Debian 12's clang-format 14 (installed when
# missing) and lists the files that differ; exit 1 if any does. Another clang-format version may
# format a few constructs otherwise: the reference is 14.
#   fix:   git ls-files '*.h' '*.cc' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
install_missing "rrl: format" clang-format git
version=$(clang-format --version)
case $version in
  *" version 14."*) ;;
  *) echo "rrl: format: warning: $version is not the reference clang-format 14" >&2 ;;
esac
differ=()
while IFS= read -r f; do
  clang-format --style=file --dry-run -Werror "$f" > /dev/null 2>&1 || differ+=("$f")
done < <(git ls-files '*.h' '*.cc')
if [ ${#differ[@]} -gt 0 ]; then
  echo "rrl: format: ${#differ[@]} files differ from clang-format's layout:" >&2
  printf '  %s\n' "${differ[@]}" >&2
  echo "rrl: format: fix with: git ls-files '*.h' '*.cc' | xargs clang-format -i" >&2
  exit 1
fi
echo "rrl: format: $(git ls-files '*.h' '*.cc' | wc -l) C++ files as clang-format lays them out"
