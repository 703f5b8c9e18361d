# Sourced by the script tests (cli_errors_test.sh, hostile_test.sh): what a refusal's stderr
# must be, checked in one place.
#
# error_line_problems PROGRAM PATTERN FILE [ANTI]: appends to the array `problems` what is
# wrong with FILE as the stderr of a refusal by PROGRAM: exactly one line, ended by a newline,
# "PROGRAM: error: ...", matching the extended regex PATTERN and not ANTI (both case-
# insensitive). Sets `error_line` to the line (empty when stderr is not one line). Bash builtins only: forks are slow on a loaded
# CI machine.
error_line_problems() {
  local prog=$1 pattern=$2 file=$3 anti=${4:-} err=""
  IFS= read -r -d '' err < "$file"
  local body=${err%$'\n'}
  error_line=""
  if [ -z "$err" ]; then
    problems+=("nothing on stderr")
    return
  fi
  if [[ "$body" == *$'\n'* ]]; then
    problems+=("more than one line on stderr")
    return
  fi
  error_line=$body
  [ "$body" != "$err" ] || problems+=("the stderr line does not end with a newline")
  [[ "$body" == "$prog: error: "* ]] ||
    problems+=("the stderr line does not start with '$prog: error: '")
  shopt -s nocasematch
  [[ "$body" =~ $pattern ]] || problems+=("the error line does not match /$pattern/")
  if [ -n "$anti" ] && [[ "$body" =~ $anti ]]; then problems+=("the error line matches /$anti/"); fi
  shopt -u nocasematch
}
