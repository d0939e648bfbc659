#!/usr/bin/env bash
# Smoke version of studies/fig8: spheres and disks (L/d = 0.5) in a tiny fixed-pressure cell (60
# particles, a fifth of a strain unit) through the study's sweep and plot.py. A sphere's branch
# vector joins the centres along the contact normal, so its tangential branch length and a_lt vanish
# exactly; a disk's does not.
here=$(cd "$(dirname "$0")/../../studies/fig8" && pwd)
source "$(dirname "$0")/command_test_setup.sh"
small="Particles/Number = 60 & Shear cell/Shear rate = 932.5 & Run/Time step factor = 0.1 & Run/Max strain = 0.2 & \
Run/Min steady strain = 0 & Run/Threads = 1"
expect tiny-sweep 0 "2 finished, 0 failed" -- sweep "$here/sweep.prm" --output f8 \
  --set "Sweep/Points=Particles/Shape = sphere & Particles/Aspect ratio = 1 & $small; Particles/Aspect ratio = 0.5 & $small"
/usr/bin/python3 "$here/plot.py" f8 > plot.txt || { echo "FAIL: plot.py"; cat plot.txt; exit 1; }
for f in fig8.png fig8.pdf fig8.h5 summary.txt; do
  [ -s "f8/$f" ] || { echo "FAIL: f8/$f missing"; exit 1; }
done
/usr/bin/python3 - f8/fig8.h5 <<'PY' || exit 1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    sphere, eta, a_lt = list(f["is_sphere"][:]), f["platyness"][:], f["a_lt"][:]
    lt = f["tangential_branch"][:]
print("sphere", sphere, "eta", eta, "a_lt", a_lt)
assert sphere == [1, 0], sphere
assert abs(eta[1] - 0.5) < 1e-12, eta
assert np.all(np.abs(lt[0]) < 1e-12) and a_lt[0] < 1e-9, (lt[0], a_lt[0])   # spheres: no tangential branch
assert np.any(np.abs(lt[1]) > 1e-3) and a_lt[1] > 1e-3, (lt[1], a_lt[1])      # disks: a tangential branch
PY
[ $fails = 0 ] && echo "fig8 study smoke run passed" || exit 1
