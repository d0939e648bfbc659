#!/usr/bin/env bash
# Smoke version of studies/fig4 (`bagnold study fig4 --smoke`): rods AR 2 and spheres at nu = 0.2,
# frictionless and mu = 0.5, 30 bodies, one strain unit. Checks the pipeline (sweep, plot, data
# files) and the data's sanity, not the physics: every point finished with a positive, finite
# normalized shear stress and standard error, both frictions in both shapes, A_eff = 1 for the
# spheres and above 1 for the rods (a rod presents more area across the flow than its sphere).
source "$(dirname "$0")/command_test_setup.sh"
expect smoke 0 "tau*/tau*_spheres at mu = 0, nu = 0.2" -- study fig4 --smoke --output f4
for f in fig4.png fig4.pdf fig4.h5 summary.txt sweep/sweep.h5; do
  [ -s "f4/$f" ] || { echo "FAIL: f4/$f missing"; exit 1; }
done
/usr/bin/python3 - f4/fig4.h5 <<'PY' || exit 1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    d = {k: f[k][()] for k in f}
assert len(d["friction"]) == 4, d["friction"]
tau, dtau = d["normalized_shear_stress"], d["normalized_shear_stress_stderr"]
assert np.all(np.isfinite(tau)) and np.all(tau > 0), tau
assert np.all(np.isfinite(dtau)) and np.all(dtau > 0), dtau
for sphere in (0, 1):
    assert sorted(d["friction"][d["sphere"] == sphere]) == [0, 0.5], (sphere, d["friction"])
assert np.allclose(d["a_eff"][d["sphere"] == 1], 1), d["a_eff"]
assert np.all(d["a_eff"][d["sphere"] == 0] > 1), d["a_eff"]
assert np.allclose(d["solid_fraction"], 0.2), d["solid_fraction"]
print("tau* =", tau, "+-", dtau)
PY
[ $fails = 0 ] && echo "fig4 study smoke run passed" || exit 1
