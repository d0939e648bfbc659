#!/usr/bin/env bash
# Smoke version of studies/fig6: a tiny sweep (50 cylinders, disks L/d = 0.5 and rods L/d = 2, a
# twentieth of a strain unit) through the study's own sweep and render.py: both panels are drawn,
# one cylinder is 20 side facets and 2 caps, and the order parameter lies in [0, 1].
here=$(cd "$(dirname "$0")/../../studies/fig6" && pwd)
source "$(dirname "$0")/command_test_setup.sh"
expect tiny-sweep 0 "2 finished, 0 failed" -- sweep "$here/sweep.prm" --output f6 --set "Sweep/Axes=Particles/Aspect ratio = 0.5, 2; \
Particles/Number = 50; Run/Time step factor = 0.1; Run/Max strain = 0.05; Run/Min steady strain = 0; Run/Threads = 1; \
Output/Snapshot interval = 0.05"
/usr/bin/python3 "$here/render.py" f6 > render.txt || { echo "FAIL: render.py"; cat render.txt; exit 1; }
for f in fig6.png fig6.pdf fig6.h5 summary.txt; do
  [ -s "f6/$f" ] || { echo "FAIL: f6/$f missing"; exit 1; }
done
/usr/bin/python3 - f6/fig6.h5 "$here" <<'PY' || exit 1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    ar, s, facets = list(f["aspect_ratio"][:]), f["order_parameter"][:], list(f["facets"][:])
print("L/d", ar, "S", s, "facets", facets)
assert ar == [0.5, 2.0], ar
assert np.all((0 <= s) & (s <= 1)), s
assert facets == [50 * 22, 50 * 22], facets   # every cylinder: 20 side facets and 2 end caps
PY
[ $fails = 0 ] && echo "fig6 study smoke run passed" || exit 1
