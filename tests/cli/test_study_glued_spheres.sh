#!/usr/bin/env bash
# Smoke version of studies/glued_spheres: a flat-ended cylinder, a spherocylinder and a 2-sphere
# glued rod of L/d = 2 at nu = 0.1 (50 rods, a tenth of a strain unit) through the study's sweep and
# plot.py: the glued rod's error against both references and its cost are written and finite.
here=$(cd "$(dirname "$0")/../../studies/glued_spheres" && pwd)
source "$(dirname "$0")/command_test_setup.sh"
small="Particles/Number = 50 & Run/Time step factor = 0.1 & Run/Max strain = 0.1 & Run/Min steady strain = 0"
points="Particles/Shape = cylinder & $small; Particles/Shape = spherocylinder & $small; \
Particles/Shape = glued spheres & Particles/Spheres per particle = 2 & $small"
expect tiny-sweep 0 "3 finished, 0 failed" -- sweep "$here/sweep.prm" --output gs --set "Sweep/Axes=" --set "Sweep/Points=$points"
/usr/bin/python3 "$here/plot.py" gs > plot.txt || { echo "FAIL: plot.py"; cat plot.txt; exit 1; }
for f in glued_spheres.png glued_spheres.pdf glued_spheres.h5 summary.txt; do
  [ -s "gs/$f" ] || { echo "FAIL: gs/$f missing"; exit 1; }
done
/usr/bin/python3 - gs/glued_spheres.h5 <<'PY' || exit 1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    n, cost = list(f["spheres_per_rod"][:]), f["cost_over_cylinder"][:]
    e_c, e_s = f["error_vs_cylinder"][:], f["error_vs_spherocylinder"][:]
print("n", n, "cost", cost, "error vs cylinder", e_c, "vs spherocylinder", e_s)
assert n == [2], n
assert np.all(np.isfinite(cost)) and np.all(cost > 0), cost
assert np.all(np.isfinite(e_c)) and np.all(np.isfinite(e_s)), (e_c, e_s)
PY
[ $fails = 0 ] && echo "glued-spheres study smoke run passed" || exit 1
