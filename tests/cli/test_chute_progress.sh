#!/usr/bin/env bash
# bagnold chute reports its progress on stderr, as plain lines when stderr is not a terminal: the nonlinear
# iterations of a steady solve (residual, tolerance, convergence factor, ETA) and the time steps of the
# start-up (bar, step count, ETA); stdout, the report, carries none of it. bagnold hopper (third argument,
# its example prm) reports the nonlinear iterations of its solve the same way.
example=$(realpath "$2")
hopper_example=$(realpath "$3")
source "$(dirname "$0")/command_test_setup.sh"
small='--set Mesh/Refinement=2'
check_progress() {  # NAME PATTERN...: in err.txt, not in out.txt, and no carriage returns
  local name=$1; shift
  for p in "$@"; do
    grep -qE -- "$p" err.txt || { echo "FAIL $name: no progress line matching \"$p\" on stderr"; cat err.txt; fails=$((fails+1)); }
    ! grep -qE -- "$p" out.txt || { echo "FAIL $name: progress \"$p\" on stdout"; fails=$((fails+1)); }
  done
  ! grep -q $'\r' err.txt || { echo "FAIL $name: carriage returns in a non-terminal stderr"; fails=$((fails+1)); }
}
expect steady 0 'surface velocity' -- chute "$example" $small --output steady
check_progress steady '^bagnold chute: Newton [0-9]+  residual [0-9.e+-]+ \(tolerance [0-9.e+-]+\)  x[0-9.e+-]+ per iteration  elapsed [0-9]+ s  ETA'
expect startup 0 'surface velocity' -- chute "$example" $small --set "Start-up/End time=0.5" --set "Start-up/Time step=0.05" --output startup
check_progress startup '^bagnold chute: \[#{20}\] step 10/10  t 0\.5 of 0\.5 s  .* steps/s  elapsed [0-9]+ s  ETA 0 s$'
expect hopper 0 'discharge rate' -- hopper "$hopper_example" --set "Mesh/Refinement=0" --set "Mesh/Orifice refinement=1" --output hopper
check_progress hopper '^bagnold hopper: Newton [0-9]+  residual [0-9.e+-]+ \(tolerance [0-9.e+-]+\)  x[0-9.e+-]+ per iteration  elapsed [0-9]+ s  ETA'
[ $fails = 0 ] && echo "all chute and hopper progress checks passed" || exit 1
