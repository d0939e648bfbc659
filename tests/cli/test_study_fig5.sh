#!/usr/bin/env bash
# Smoke version of studies/fig5 (`bagnold study fig5 --smoke`): disks AR 0.5, rods AR 2 and spheres
# at nu = 0.1, 30 bodies, two strain units, then the two `bagnold fit` runs of the A_eff law and the
# plot. Checks the pipeline and the data's sanity, not the law: three points with positive stresses,
# A_eff^-2 = 1 for the spheres and below 1 for the cylinders, and finite fitted c > 0 and n with
# their standard errors in the study's data file.
source "$(dirname "$0")/command_test_setup.sh"
expect smoke 0 "fits of sigma* = sigma*_sphere,Lun" -- study fig5 --smoke --output f5
for f in fig5.png fig5.pdf fig5.h5 summary.txt fit_dilute/closure.json fit_by_solid_fraction/groups.csv; do
  [ -s "f5/$f" ] || { echo "FAIL: f5/$f missing"; exit 1; }
done
/usr/bin/python3 - f5/fig5.h5 <<'PY' || exit 1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    d = {k: f[k][()] for k in f}
assert len(d["solid_fraction"]) == 3, d["solid_fraction"]
assert np.all(d["normalized_shear_stress"] > 0) and np.all(np.isfinite(d["normalized_shear_stress_stderr"]))
x = d["a_eff_inverse_square"]
assert np.allclose(x[d["sphere"] == 1], 1) and np.all(x[d["sphere"] == 0] < 1), x
assert len(d["fit_n"]) == 2, d["fit_names"]  # nu <= 0.1 together, and nu = 0.1 on its own
for key in ("fit_c", "fit_c_stderr", "fit_n", "fit_n_stderr"):
    assert np.all(np.isfinite(d[key])), (key, d[key])
assert np.all(d["fit_c"] > 0) and np.all(d["fit_n_stderr"] > 0), (d["fit_c"], d["fit_n_stderr"])
print("n =", d["fit_n"], "+-", d["fit_n_stderr"])
PY
[ $fails = 0 ] && echo "fig5 study smoke run passed" || exit 1
