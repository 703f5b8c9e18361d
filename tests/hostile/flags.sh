# shellcheck shell=bash
# Class "flags" of tests/hostile_test.sh (sourced; uses its helpers): no flag is silently
# ignored or overridden, and every numeric error names its flag, found before the work
# (docs/RELIABILITY.md#every-flag-is-used-or-refused, #numbers-and-names; issue 31, item 13).
#   - a plant parameter both swept (evaluate_grid --grid, map --x/--y) and held (--set) is
#     refused; so is --set or --setting of the same NAME twice (the last would win);
#   - --global-evaluations above --max-evaluations (given or the default) is refused, and so are
#     the boundary's flags in a map without boundaries (--no-boundary);
#   - a list with an empty element ('1,,2', a trailing or leading comma) is refused;
#   - a number that the flag's validator lets through but the work cannot use (γ = 1e-320,
#     whose γ² is 0; a bound 1e308 that --xtol cannot resolve; a subnormal --xtol; a --lower or
#     --set value the plant refuses) is refused naming the flag, up front: never "unit ...:",
#     never a message of the library naming no flag.

# named DESCRIPTION PATTERN PROGRAM ARG...: exit 2 up front, one line matching PATTERN (the
# flag), not an error from inside a work unit; @C@ a controller copy, @D@ a fresh folder (not
# left behind), @G@ the folder of the real controller (a map's group).
named() {
  local pattern=$2
  begin "$1"
  shift 2
  local args
  placeholders "$@" || return
  run -t $fast_timeout "${args[@]}"
  expect_refusal "$pattern" "error: unit |^[^-]*: error: [a-z]+: parameter"
  expect_fast
  expect_absent "$c_dir/D"
  finish
}

class_flags() {
  local swing=(--scheme vg-robust --controllers 1 --trials 1 --threads 1 --quiet)
  local budget=(--max-evaluations 2 --global-evaluations 1)
  local mg=(min-gamma --scheme vg-robust --controllers 1 --trials 1 --required 1 --threads 1 --quiet)

  # overridden: a swept parameter held by --set, a NAME given twice
  named "evaluate_grid --grid m=1,2 --set m=3: exit 2 (the grid sets m in every cell)" \
    "--set m.*--grid|--grid.*--set m" \
    evaluate_grid --controller @C@ --grid m=1,2 --set m=3 --threads 1 --quiet --out @D@
  named "robustness_search map --x m=... --set m=2: exit 2 (the map sets m at every point)" \
    "--set m.*--x|--x.*--set m" \
    robustness_search map --group a=@G@ --x m=1:2:2 --y mu=0:0.1:2 --set m=2 --no-boundary \
    --threads 1 --quiet --out @D@
  named "robustness_search map --y mu=... --set mu=0.2: exit 2" "--set mu.*--y|--y.*--set mu" \
    robustness_search map --group a=@G@ --x m=1:2:2 --y mu=0:0.1:2 --set mu=0.2 --no-boundary \
    --threads 1 --quiet --out @D@
  named "evaluate --set m=2 --set m=3: exit 2 naming m (not last-wins)" "--set m.*(twice|again)" \
    evaluate --controller @C@ --set m=2 --set m=3
  named "evaluate_grid --set mu=0.1 --set mu=0.2: exit 2 naming mu" "--set mu.*(twice|again)" \
    evaluate_grid --controller @C@ --grid m=1 --set mu=0.1 --set mu=0.2 --threads 1 --quiet --out @D@
  named "pendulum_swingup --setting eta=1 --setting eta=2: exit 2 naming eta" \
    "--setting eta.*(twice|again)" pendulum_swingup "${swing[@]}" --setting eta=1 --setting eta=2 --out @D@
  named "robustness_search table1 --setting eta=1 --setting eta=2: exit 2 naming eta" \
    "--setting eta.*(twice|again)" robustness_search table1 --controllers 1 --trials 1 --threads 1 \
    --quiet "${budget[@]}" --setting eta=1 --setting eta=2

  # budgets
  named "max-param --global-evaluations 50 --max-evaluations 4: exit 2 naming both" \
    "--global-evaluations.*--max-evaluations" \
    robustness_search max-param --controller @C@ --param m --global-evaluations 50 --max-evaluations 4
  named "max-param --global-evaluations 100 (above the default --max-evaluations 60): exit 2" \
    "--global-evaluations.*--max-evaluations" \
    robustness_search max-param --controller @C@ --param m --global-evaluations 100
  named "min-gamma --global-evaluations 5 --max-evaluations 3: exit 2" \
    "--global-evaluations.*--max-evaluations" \
    robustness_search "${mg[@]}" --global-evaluations 5 --max-evaluations 3

  named "map --no-boundary --xtol 0.1: exit 2 (the boundary's budget is not used)" \
    "--xtol.*--no-boundary" robustness_search map --group a=@G@ --x m=1:2:2 --y mu=0:0.1:2 \
    --no-boundary --xtol 0.1 --threads 1 --quiet --out @D@
  named "map --no-boundary --tests 2 --theta0 1: exit 2 (no trial starts at --theta0)" \
    "--theta0.*--no-boundary" robustness_search map --group a=@G@ --x m=1:2:2 --y mu=0:0.1:2 \
    --no-boundary --tests 2 --theta0 1 --threads 1 --quiet --out @D@

  # lists
  local list
  for list in '1,,2' '1,10,' ',1,10'; do
    named "cartpole_swingup --w-max '$list': exit 2 naming --w-max" "--w-max" \
      cartpole_swingup "${swing[@]}" --w-max "$list" --out @D@
  done
  for list in '1,,2' '1,2,'; do
    named "evaluate_grid --grid 'm=$list': exit 2 naming --grid m" "--grid m" \
      evaluate_grid --controller @C@ --grid "m=$list" --threads 1 --quiet --out @D@
  done

  # numbers the validator lets through, refused by the work: named, up front
  named "pendulum_swingup --gamma 1e-320: exit 2 naming --gamma (γ² is 0)" "--gamma" \
    pendulum_swingup "${swing[@]}" --gamma 1e-320 --out @D@
  named "max-param --upper 1e308: exit 2 naming --upper (not 'unit ...: xtol too small')" \
    "--upper" robustness_search max-param --controller @C@ --param m --upper 1e308 "${budget[@]}"
  named "max-param --xtol 1e-320: exit 2 naming --xtol" "--xtol" \
    robustness_search max-param --controller @C@ --param m --xtol 1e-320 "${budget[@]}"
  named "min-param --lower 0: exit 2 naming --lower" "--lower" \
    robustness_search min-param --controller @C@ --param m --lower 0 "${budget[@]}"
  named "max-param --set m=1e308: exit 2 naming --set m (its default --upper is not finite)" \
    "--set m" robustness_search max-param --controller @C@ --param m --set m=1e308 "${budget[@]}"
  named "evaluate --set m=0: exit 2 naming --set m" "--set m" evaluate --controller @C@ --set m=0
  named "pendulum_swingup --set mu=-1: exit 2 naming --set mu" "--set mu" \
    pendulum_swingup "${swing[@]}" --set mu=-1 --out @D@
  named "min-gamma --gamma-lo 1e308: exit 2 naming --gamma-lo and --gamma-hi" \
    "--gamma-lo.*--gamma-hi|--gamma-hi.*--gamma-lo" robustness_search "${mg[@]}" "${budget[@]}" \
    --gamma-lo 1e308
  named "min-gamma --gamma-lo 1e-320: exit 2 naming --gamma-lo (γ² is 0)" "--gamma-lo" \
    robustness_search "${mg[@]}" "${budget[@]}" --gamma-lo 1e-320
  named "min-gamma --method sweep --gamma-lo 1e-320: exit 2 naming --gamma-lo" "--gamma-lo" \
    robustness_search "${mg[@]}" --method sweep --gamma-lo 1e-320
  named "table1 --xtol 1e-320: exit 2 naming --xtol" "--xtol" \
    robustness_search table1 --controllers 1 --trials 1 --threads 1 --quiet "${budget[@]}" --xtol 1e-320
  named "map --x m=1:0:2: exit 2 naming --x (not --grid)" "--x m" \
    robustness_search map --group a=@G@ --x m=1:0:2 --y mu=0:0.1:2 --threads 1 --quiet --out @D@
  named "map --y mu=-1: exit 2 naming --y (not --grid)" "--y" \
    robustness_search map --group a=@G@ --x m=1:2:2 --y mu=-1 --threads 1 --quiet --out @D@
  named "map --x m=1:1e308:2: exit 2 naming --x (its boundary search cannot resolve it)" "--x" \
    robustness_search map --group a=@G@ --x m=1:1e308:2 --y mu=0:0.1:2 --threads 1 --quiet \
    "${budget[@]}" --out @D@
  named "map --xtol 1e-320: exit 2 naming --xtol" "--xtol" \
    robustness_search map --group a=@G@ --x m=1:3:2 --y mu=0:0.1:2 --threads 1 --quiet \
    "${budget[@]}" --xtol 1e-320 --out @D@
}
