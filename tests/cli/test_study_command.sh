#!/usr/bin/env bash
# `bagnold study`: an unknown or missing name is bad input (exit 2) naming the known studies; every
# registered study has its folder with the driver, README, parameter files and plot script.
source "$(dirname "$0")/command_test_setup.sh"
studies=$2
expect unknown 2 'unknown study "fig9"' 'kinetic-theory' 'stability' 'speed-accuracy' 'demo' -- study fig9
expect no-name 2 'no study name' 'kinetic-theory' -- study
expect bad-option 2 'unknown option "--fast"' -- study demo --fast
expect two-names 2 'one study name expected' -- study demo stability
expect help 0 'study NAME [--quick|--full|--smoke]' -- --help
[ ! -e out ] || { echo "FAIL: bad input wrote output"; fails=$((fails+1)); }
for folder in demo kinetic_theory stability speed_accuracy fig4 fig5 fig6 fig7 fig8 glued_spheres stability/maps; do
  for f in run.sh base.prm; do
    [ -s "$studies/$folder/$f" ] || { echo "FAIL: $folder/$f missing"; fails=$((fails+1)); }
  done
  [ -s "$studies/${folder%%/*}/README.md" ] || { echo "FAIL: ${folder%%/*}/README.md missing"; fails=$((fails+1)); }
  ls "$studies/$folder"/*.py > /dev/null 2>&1 || { echo "FAIL: $folder has no plot script"; fails=$((fails+1)); }
done
[ $fails = 0 ] && echo "study command checks passed" || exit 1
