#!/usr/bin/env bash
# `bagnold dem` with non-spherical particles (issue 7): a small slot hopper of rods (true cylinders
# of aspect ratio 3) pours, settles and discharges, with the rods touching the silo's plane and
# rectangle walls, and conserves mass: inserted = in the silo + removed, to round-off; so does a
# conical cylindrical silo (cylinder and cone walls), and both write their walls' force and torque. Scenes whose
# walls rigid bodies cannot take exit with 2, naming the parameter and what is allowed (sizes:
# test_dem_sized_rod_hopper.sh). The
# rods are three times stiffer than tiny_hopper.prm's spheres: their overlaps are measured on their
# diameter (0.6 d), and the limit of 5% of it is crossed at the pouring impacts of the softer material.
source "$(dirname "$0")/command_test_setup.sh"
prm=$2
rods=(--set "Material/Young modulus=3e7" --set "Particles/Shape=cylinder" --set "Particles/Aspect ratio=3"
      --set "Insertion/Diameter spread=0" --set "Hopper/Width=12" --set "Hopper/Depth=5" --set "Hopper/Height=9"
      --set "Hopper/Orifice width=7" --set "Hopper/Fill height=3" --set "Discharge/Discharge time=6")
expect thin_slot 2 "Hopper/Depth" "pair range" -- dem "$prm" "${rods[@]}" --set "Hopper/Depth=4" --output bad
[ ! -e bad ] || { echo "FAIL: bad input wrote output"; fails=$((fails+1)); }
expect rods 0 "on cylinders" "discharge rate" "mass balance" -- dem "$prm" "${rods[@]}" --output rods
[ -s rods/results.h5 ] || { echo "FAIL: no results.h5"; exit 1; }
# The conical silo (a cylinder wall and a cone of half-angle 30 degrees: cone walls, rims).
expect cone_silo 0 "on cylinders" "discharge rate" "mass balance" -- dem "$prm" "${rods[@]}" \
  --set "Hopper/Geometry=cylinder" --set "Hopper/Hopper half-angle=30" --set "Hopper/Width=10" \
  --set "Hopper/Fill height=2" --set "Discharge/Discharge time=3" --output cone_silo
if /usr/bin/python3 -c "import h5py" 2>/dev/null; then
  PYTHONPATH="$(dirname "$0")" /usr/bin/python3 - rods/results.h5 cone_silo/results.h5 <<'PY' || fails=$((fails+1))
import sys, numpy as np
from check_rigid_discharge import check_rigid_discharge
for name in sys.argv[1:]:
    with check_rigid_discharge(name) as f:
        m = f["timeseries/discharged_mass"][()]
        force, torque = f["timeseries/wall_force"][()], f["timeseries/wall_torque"][()]
        assert force.shape == torque.shape == (len(m), f["walls/reference_point"].shape[0], 3), (name, force.shape)
        assert np.all(np.isfinite(force)) and np.all(np.isfinite(torque)) and np.abs(force).max() > 0, name
print("ok   rods discharged from the slot and the conical silo, mass balanced, wall loads written")
PY
fi
[ $fails = 0 ] || exit 1
echo "rigid hopper command tests passed"
