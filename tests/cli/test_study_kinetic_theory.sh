#!/usr/bin/env bash
# Smoke version of studies/kinetic_theory: two dense solid fractions (they reach a steady state within a few strain units), 300 spheres, 5 strain units; the sweep
# and, where h5py and matplotlib are installed, the plot script must run and produce the figure.
source "$(dirname "$0")/command_test_setup.sh"
study=$2
"$bagnold" sweep "$study/sweep.prm" --output kt \
  --set "Sweep/Axes=Shear cell/Solid fraction = 0.3, 0.4; Particles/Number = 300; Run/Max strain = 5; Run/Min steady strain = 1" \
  > out.txt 2> err.txt || { echo "FAIL sweep: $(cat err.txt)"; exit 1; }
grep -q "2 points: 2 finished" out.txt || { echo "FAIL: $(cat out.txt)"; exit 1; }
if /usr/bin/python3 -c "import h5py, matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$study/plot.py" kt > plot.txt 2>&1 || { echo "FAIL plot: $(cat plot.txt)"; exit 1; }
  [ -s kt/kinetic_theory.png ] || { echo "FAIL: no figure"; exit 1; }
  # The ratios DEM / Lun are printed for both points and are of order one (a smoke bound, not the validation).
  /usr/bin/python3 - plot.txt <<'PY' || exit 1
import sys
rows = [l.split() for l in open(sys.argv[1]) if l[:1].isdigit()]
assert len(rows) == 2, rows
for r in rows:
    assert all(0.5 < float(x) < 1.5 for x in r[1:]), r
PY
fi
echo "kinetic-theory study smoke run passed"
