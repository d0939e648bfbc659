#!/usr/bin/env bash
# Smoke version of studies/chute_dem: a thin, narrow layer (6 d deep, 6 d wide) flowing for 20
# sqrt(d/g); `bagnold dem` must write results.h5 and, where h5py and matplotlib are installed, the
# plot script must produce the figure and the comparison table. Bad chute parameters exit with 2.
source "$(dirname "$0")/command_test_setup.sh"
study=$2
small=(--set "Chute/Depth=6" --set "Chute/Length=6" --set "Chute/Width=6" --set "Chute/Inclination=26"
       --set "Material/Young modulus=5e6" --set "Run/Settle time=2" --set "Run/Flow time=20"
       --set "Run/Average time=10" --set "Run/Sample interval=0.5")
expect narrow_chute 2 "Chute/Length" "twice the pair range" -- dem "$study/base.prm" --set "Chute/Length=2" --output bad
expect long_window 2 "Run/Average time" -- dem "$study/base.prm" --set "Run/Average time=1000" --output bad
expect params 0 "Inclination" "deg" -- params dem
[ ! -e bad ] || { echo "FAIL: bad input wrote output"; fails=$((fails+1)); }
expect smoke 0 "results" -- dem "$study/base.prm" "${small[@]}" --output chute
[ -s chute/results.h5 ] || { echo "FAIL: no results.h5"; exit 1; }
if /usr/bin/python3 -c "import h5py, matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$study/plot.py" chute > plot.txt 2>&1 || { echo "FAIL plot: $(cat plot.txt)"; exit 1; }
  [ -s chute/chute_dem.png ] && grep -q "Bagnold fit" chute/comparison.txt || { echo "FAIL: no figure or table"; exit 1; }
fi
[ $fails = 0 ] || exit 1
echo "DEM chute study smoke run passed"
