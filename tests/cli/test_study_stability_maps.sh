#!/usr/bin/env bash
# Smoke version of studies/stability/maps: a thin-disk (L/d = 0.25) time-step map of two points, the
# reference and a step of two contact times, which must blow up and be detected (exit 3, not a
# crash), and one superquadric point (blockiness 10), through the maps' sweep and plot.py. And the
# Lees-Edwards failure at I ~ 3: glass-like grains at E/p = 1e4 overlap by more than 5% although the
# contacts are resolved in 20 steps, and the message says the grains are too soft, not the step too long.
here=$(cd "$(dirname "$0")/../../studies/stability/maps" && pwd)
source "$(dirname "$0")/command_test_setup.sh"
disk="Particles/Shape = cylinder & Particles/Aspect ratio = 0.25 & Particles/Number = 60 & Shear cell/Solid fraction = 0.2 \
& Run/Max strain = 0.5 & Run/Min steady strain = 0 & Run/Time step factor = 0.1"
"$bagnold" sweep "$here/sweep.prm" --output m/shape --set "Sweep/Points=$disk & Run/Time step = 0; $disk & Run/Time step = 5e-6" \
  > sweep.txt 2>&1
rc=$?
[ $rc = 3 ] || { echo "FAIL: the shape sweep exited with $rc, expected 3 (one point blows up)"; cat sweep.txt; exit 1; }
expect superquadric 0 "1 finished, 0 failed" -- sweep "$here/sweep.prm" --output m/superquadric --set "Sweep/Points=\
Particles/Shape = superquadric & Particles/Blockiness = 10 & Particles/Number = 60 & Shear cell/Solid fraction = 0.5 & \
Run/Max strain = 0.05 & Run/Min steady strain = 0"
/usr/bin/python3 "$here/plot.py" m > plot.txt || { echo "FAIL: plot.py"; cat plot.txt; exit 1; }
for f in stability_maps.png stability_maps.pdf stability_maps.h5 summary.txt; do
  [ -s "m/$f" ] || { echo "FAIL: m/$f missing"; exit 1; }
done
grep -q '"exit code 3: .*became unstable' m/shape/points/0001/failed.json || { echo "FAIL: $(cat m/shape/points/0001/failed.json)"; exit 1; }
/usr/bin/python3 - m/stability_maps.h5 <<'PY' || exit 1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    largest, first = f["shape_largest_stable"][0], f["shape_first_unstable"][0]
    rate, n = f["superquadric_failure_rate"][:], f["superquadric_blockiness"][:]
print("thin disks: largest stable dt/t_c %.3f, first unstable %.3f; superquadric n %s rate %s" % (largest, first, n, rate))
assert 0 < largest < first, (largest, first)
assert list(n) == [10.0] and rate[0] >= 0, (n, rate)
PY
expect too-soft 3 "the grains are too soft" "raise Material/Young modulus" -- shear-cell "$here/base.prm" \
  --set "Shear cell/Control=fixed pressure" --set "Shear cell/Pressure=8.7e5" --set "Shear cell/Solid fraction=0.5" \
  --set "Shear cell/Shear rate=55964" --set "Material/Friction=0.5" --set "Material/Restitution=0.7" \
  --set "Run/Time step factor=0.05" --set "Run/Max strain=1" --set "Run/Min steady strain=0.5" --output soft
[ $fails = 0 ] && echo "stability-maps study smoke run passed" || exit 1
