#!/usr/bin/env bash
# Every subcommand answers --help with its usage (exit 0); `bagnold params SUB` lists the declared
# parameters of every subcommand that reads a parameter file (chute and hopper when bagnold-continuum
# is built); `bagnold --help` documents the exit codes, and a wrong command line exits with 2.
source "$(dirname "$0")/command_test_setup.sh"
continuum=no
[ -x "$(dirname "$bagnold")/bagnold-continuum" ] && continuum=yes

for sub in shear-cell sweep advise shape fit dem study params; do
  expect "$sub --help" 0 "usage" -- "$sub" --help
done
expect "--help" 0 "exit codes: 0 ok, 2 bad input, 3 numerical failure, 4 I/O failure" -- --help
expect "study --help lists the studies" 0 "demo" "kinetic-theory" -- study --help
# Each parameter is printed with its default, its allowed values and its documentation.
expect "params shear-cell" 0 "Number" "default" -- params shear-cell
for sub in advise shape; do expect "params $sub" 0 "Shear cell" "Particles" -- params "$sub"; done
expect "params sweep" 0 "Axes" -- params sweep
expect "params fit" 0 "Sweep file" -- params fit
expect "params dem" 0 "Preset" "Walls" -- params dem
if [ $continuum = yes ]; then
  for sub in chute hopper; do expect "$sub --help" 0 "usage" -- "$sub" --help; done
  expect "params chute" 0 "Inclination" "degrees" -- params chute
  expect "params hopper" 0 "Orifice width" -- params hopper
else
  echo "skip chute, hopper: bagnold-continuum is not built (sanitizer build)"
fi
expect "params of a command without parameters" 2 "no parameters for \"version\"" -- params version
expect "unknown command" 2 "unknown command" -- frobnicate
expect "study, unknown option" 2 "unknown option" -- study --fast
exit $((fails > 0))
