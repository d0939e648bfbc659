#!/usr/bin/env bash
# Smoke version of studies/dem_vs_continuum (`bagnold study dem-vs-continuum --smoke`): four shear
# rates of 150 spheres -> mu(I) and phi(I) fits -> a 6 d DEM chute and a small DEM silo -> the
# continuum chute and silo on the fitted closure -> the comparison. It asserts that the pipeline
# ran and its outputs are finite and sane, not the physics (the quick run's numbers are in the
# study's README): the fitted mu_s in [0.2, 0.7], both discharge rates positive, the continuum
# chute on its own Bagnold profile to 1%, every reported ratio finite and within a factor 10 of 1;
# the closure fitted on tau/sigma_yy differs from the one on tau/p by the cells' sigma_yy/p, and its
# chute has its own ratio.
source "$(dirname "$0")/command_test_setup.sh"
expect smoke 0 "study finished" -- study dem-vs-continuum --smoke --output loop
for f in dem_vs_continuum.png dem_vs_continuum.h5 summary.txt sweep/sweep.h5 fit_mu/closure.json fit_phi/closure.json \
         fit_mu_yy/closure.json chute_dem/theta_25/results.h5 chute/theta_25/summary.h5 chute_yy/theta_25/summary.h5 \
         hopper_dem/D_4/results.h5 hopper/D_4/summary.h5; do
  [ -s "loop/$f" ] || { echo "FAIL: loop/$f missing"; cat out.txt err.txt; exit 1; }
done
/usr/bin/python3 - loop <<'PY' || exit 1
import json, sys
import h5py, numpy as np
out = sys.argv[1]
mu_s = json.load(open(out + "/fit_mu/closure.json"))["parameters"]["mu_s"]["value"]
assert 0.2 <= mu_s <= 0.7, mu_s
yy = json.load(open(out + "/fit_mu_yy/closure.json"))
assert yy["options"]["response"] == "friction_coefficient_yy", yy["options"]
assert "inertial_number_yy" in yy["validity"], yy["validity"]
assert 0.2 <= yy["parameters"]["mu_s"]["value"] <= 0.7 and yy["parameters"]["mu_s"]["value"] != mu_s, yy["parameters"]
with h5py.File(out + "/dem_vs_continuum.h5", "r") as f:
    c = {k: f["chute/theta_25/" + k][()] for k in f["chute/theta_25"].keys()}
    W_dem, W_cont, ratio = f["silo/W_dem"][:], f["silo/W_cont"][:], f["silo/ratio"][:]
assert c["cont_error"] < 0.01, c["cont_error"]
for k in ("ratio", "ratio_se_dem", "ratio_se_fit", "profile_error", "us_dem", "us_cont", "H", "phi_b", "ratio_yy",
          "ratio_yy_se_fit", "us_cont_yy"):
    assert np.isfinite(c[k]), (k, c[k])
assert 0.3 < c["phi_b"] < 0.7 and c["us_cont"] > 0, (c["phi_b"], c["us_cont"])
assert len(W_dem) == 1 and W_dem[0] > 0 and W_cont[0] > 0 and np.isfinite(ratio[0]), (W_dem, W_cont)
# Units and matching geometry: DEM and continuum within an order of magnitude of each other (the
# quick run's ratios are 1.4 and 0.4-0.5; a depth or a slot length in the wrong unit is off by 1e3).
assert 0.1 < c["ratio"] < 10 and 0.1 < ratio[0] < 10 and 0.1 < c["ratio_yy"] < 10, (c["ratio"], ratio[0], c["ratio_yy"])
print("mu_s = %.3f; chute u_s DEM/continuum %.3f, continuum against Bagnold %.1e; silo W DEM/continuum %.3f"
      % (mu_s, c["ratio"], c["cont_error"], ratio[0]))
PY
[ $fails = 0 ] && echo "dem-vs-continuum study smoke run passed" || exit 1
