#!/usr/bin/env bash
# `bagnold dem` with rigid bodies of several sizes (each body the shape scaled, RigidBodyStore::scale):
# a small slot hopper of rods (true cylinders of aspect ratio 3) poured from a two-size mix (d and
# 0.8 d by volume half and half, particle types 0 and 1) and from a uniform spread of +-10%, pours,
# settles and discharges, conserving mass (inserted = in the silo + removed, to round-off) and writing
# the mass fed and discharged by type; the mix pours both sizes (by volume within the draw's noise)
# and discharges both. A mix of densities, which one scaled shape cannot hold, exits with 2 naming
# the parameter. Settings as test_dem_rigid_hopper.sh's rods, with a shallower fill (about 200 rods).
source "$(dirname "$0")/command_test_setup.sh"
prm=$2
rods=(--set "Material/Young modulus=3e7" --set "Particles/Shape=cylinder" --set "Particles/Aspect ratio=3"
      --set "Hopper/Width=12" --set "Hopper/Depth=5" --set "Hopper/Height=9"
      --set "Hopper/Orifice width=7" --set "Hopper/Fill height=2" --set "Discharge/Discharge time=4")
mix=(--set "Insertion/Size distribution=mix" --set "Insertion/Mix diameters=1, 0.8"
     --set "Insertion/Mix volume fractions=0.5, 0.5")
expect densities 2 "Insertion/Mix densities" "one density" -- dem "$prm" "${rods[@]}" "${mix[@]}" \
  --set "Insertion/Mix densities=2500, 3000" --output bad
[ ! -e bad ] || { echo "FAIL: bad input wrote output"; fails=$((fails+1)); }
expect two_sizes 0 "on cylinders" "discharge rate" "mass balance" -- dem "$prm" "${rods[@]}" "${mix[@]}" --output mix
expect spread 0 "on cylinders" "discharge rate" "mass balance" -- dem "$prm" "${rods[@]}" \
  --set "Insertion/Diameter spread=0.1" --set "Hopper/Depth=5.5" --set "Discharge/Discharge time=3" \
  --output spread
if /usr/bin/python3 -c "import h5py" 2>/dev/null; then
  PYTHONPATH="$(dirname "$0")" /usr/bin/python3 - mix/results.h5 spread/results.h5 <<'PY' || fails=$((fails+1))
import sys
import numpy as np
from check_rigid_discharge import check_rigid_discharge
for name in sys.argv[1:]:
    with check_rigid_discharge(name) as f:
        s = f["summary"]
        inserted, m = s["inserted_mass"][()], f["timeseries/discharged_mass"][()]
        assert s["max_overlap"][()] < 0.05, (name, s["max_overlap"][()])
        by_type = f["timeseries/discharged_mass_by_type"][()]
        assert abs(by_type[:, -1].sum() - m[-1]) <= 1e-12 * m[-1], (name, by_type[:, -1], m[-1])
        fed = s["inserted_mass_by_type"][()]
        assert abs(fed.sum() - inserted) <= 1e-12 * inserted, (name, fed, inserted)
        if name.startswith("mix"):
            assert len(fed) == 2 and 0.3 < fed[1] / fed.sum() < 0.7, (name, "the mix did not pour both sizes", fed)
            assert np.all(by_type[:, -1] > 0), (name, "a size did not discharge", by_type[:, -1])
print("ok   two-size and spread rod hoppers discharged, mass balanced, masses by type written")
PY
fi
[ $fails = 0 ] || exit 1
echo "sized rod hopper command tests passed"
