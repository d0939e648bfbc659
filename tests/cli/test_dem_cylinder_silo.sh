#!/usr/bin/env bash
# Regression test of the flat-bottomed cylindrical silo (issue 7): tiny_hopper.prm as a cylinder of
# 10 d with a round orifice of 4 d in a flat ring (half-angle 90), about 620 spheres. With the ring
# a half-space (before edca3cf), spheres that spread under the orifice's rim were pushed back up
# through it and the run stopped with an overlap of 10.4% of d; it must discharge for
# 25 sqrt(d/g) with every overlap (pairs and walls) under 3% of d, as the slot silo does, and keep
# its mass balance. The conical bottom (half-angle 30) runs the same check.
source "$(dirname "$0")/command_test_setup.sh"
prm=$2
cylinder=(--set "Hopper/Geometry=cylinder" --set "Hopper/Width=10" --set "Hopper/Fill height=7"
          --set "Discharge/Discharge time=25")
expect flat 0 "discharge rate" "mass balance" -- dem "$prm" "${cylinder[@]}" --output flat
expect cone 0 "discharge rate" "mass balance" -- dem "$prm" "${cylinder[@]}" --set "Hopper/Hopper half-angle=30" --output cone
if /usr/bin/python3 -c "import h5py" 2>/dev/null; then
  /usr/bin/python3 - flat/results.h5 cone/results.h5 <<'PY' || fails=$((fails+1))
import sys, h5py
for name in sys.argv[1:]:
    with h5py.File(name) as f:
        s = f["summary"]
        assert s["max_overlap"][()] < 0.03, (name, s["max_overlap"][()])
        inserted, inside, removed = s["inserted_mass"][()], s["mass_in_scene"][()], s["removed_mass"][()]
        assert abs(inserted - inside - removed) <= 1e-12 * inserted, (name, inserted, inside, removed)
        assert removed > 0.3 * s["fill_mass"][()], (name, removed, s["fill_mass"][()])
print("ok   overlaps under 3% of d, mass balance, discharge")
PY
fi
[ $fails = 0 ] || exit 1
echo "cylindrical silo tests passed"
