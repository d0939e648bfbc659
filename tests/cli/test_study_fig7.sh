#!/usr/bin/env bash
# Smoke version of studies/fig7 (`bagnold study fig7 --smoke`): disks AR 0.5 and rods AR 2 at
# nu = 0.3, 30 bodies, one strain unit. Checks the pipeline and the data's sanity, not the
# alignment: both bodies share the dimension ratio 2, and S lies in [0, 1] with a positive,
# finite standard error.
source "$(dirname "$0")/command_test_setup.sh"
expect smoke 0 "order parameter S" -- study fig7 --smoke --output f7
for f in fig7.png fig7.pdf fig7.h5 summary.txt sweep/sweep.h5; do
  [ -s "f7/$f" ] || { echo "FAIL: f7/$f missing"; exit 1; }
done
/usr/bin/python3 - f7/fig7.h5 <<'PY' || exit 1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    d = {k: f[k][()] for k in f}
assert sorted(d["aspect_ratio"]) == [0.5, 2], d["aspect_ratio"]
assert np.allclose(d["dimension_ratio"], 2), d["dimension_ratio"]
s, ds = d["order_parameter"], d["order_parameter_stderr"]
assert np.all((s >= 0) & (s <= 1)), s
assert np.all(np.isfinite(ds)) and np.all(ds > 0), ds
print("S =", s, "+-", ds)
PY
[ $fails = 0 ] && echo "fig7 study smoke run passed" || exit 1
