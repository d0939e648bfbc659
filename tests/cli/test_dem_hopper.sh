#!/usr/bin/env bash
# `bagnold dem` with Scene/Preset = hopper on a tiny silo (tiny_hopper.prm, about 120 spheres):
# it pours, settles and discharges, writes results.h5 with the discharge rate and its time series,
# and conserves mass: inserted = in the silo + removed, to round-off. A binary mix of two labels
# of the same sphere writes a segregation index; an assembled funnel (Scene/Preset = none) empties. Bad hopper and scene parameters exit with 2,
# naming the parameter; a malformed STL wall names the file and line; a wall overlap beyond 5% of a
# diameter between two samples stops the run (exit 3).
source "$(dirname "$0")/command_test_setup.sh"
prm=$2
expect wide_orifice 2 "Hopper/Orifice width" "below Hopper/Width" -- dem "$prm" --set "Hopper/Orifice width=9" --output bad
expect high_fill 2 "Hopper/Fill height" "Height - 6" -- dem "$prm" --set "Hopper/Fill height=12" --output bad
expect thin_slot 2 "Hopper/Depth" "pair range" -- dem "$prm" --set "Hopper/Depth=2.6" --output bad
expect bad_mix 2 "Insertion/Mix volume fractions" "sum to 1" -- dem "$prm" --set "Insertion/Size distribution=mix" \
  --set "Insertion/Mix diameters=1, 1.5" --set "Insertion/Mix volume fractions=0.5, 0.6" --output bad
printf 'solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0\n' > broken.stl
expect bad_stl 2 "Parts/Walls" "broken.stl line 5" -- dem "$prm" --set "Scene/Preset=none" \
  --set "Parts/Walls=stl $PWD/broken.stl" --output bad
expect bad_wall 2 "Parts/Walls" "plane, rectangle, cylinder, cone or stl" -- dem "$prm" --set "Scene/Preset=none" \
  --set "Parts/Walls=sphere 1 2 3" --output bad
expect params 0 "Hopper half-angle" "Orifice width" "Outflow regions" -- params dem
[ ! -e bad ] || { echo "FAIL: bad input wrote output"; fails=$((fails+1)); }
# Wall overlaps are watched at every step, not only at the samples: grains 50x softer than the file's
# press 8% of a diameter into the gate as the first ones land (the pour's impacts), then recoil long
# before the first sample (5 tau); watched at the samples only, this run passed with 4.2%.
expect wall_kick 3 "overlap reached" "limit 5%" -- dem "$prm" --set "Material/Young modulus=2e5" \
  --set "Discharge/Sample interval=5" --output kick
expect smoke 0 "discharge rate" "mass balance" -- dem "$prm" --output hopper
[ -s hopper/results.h5 ] || { echo "FAIL: no results.h5"; exit 1; }
/usr/bin/python3 "$(dirname "$0")/check_provenance.py" hopper/results.h5 || fails=$((fails+1))
expect funnel 0 "discharge rate" -- dem "$(dirname "$prm")/tiny_funnel.prm" --output funnel
expect mix 0 "discharge rate" -- dem "$prm" --set "Insertion/Size distribution=mix" --set "Insertion/Mix diameters=1, 1" \
  --set "Insertion/Mix volume fractions=0.5, 0.5" --output mix
if /usr/bin/python3 -c "import h5py" 2>/dev/null; then
  /usr/bin/python3 - hopper/results.h5 mix/results.h5 <<'PY' || fails=$((fails+1))
import sys, h5py, numpy as np
with h5py.File(sys.argv[1]) as f:
    s = f["summary"]
    inserted, inside, removed = s["inserted_mass"][()], s["mass_in_scene"][()], s["removed_mass"][()]
    assert abs(inserted - inside - removed) <= 1e-12 * inserted, (inserted, inside, removed)
    assert s["inserted_particles"][()] >= 100, s["inserted_particles"][()]
    m = f["timeseries/discharged_mass"][()]
    assert np.all(np.diff(m) >= 0) and m[-1] > 0.3 * s["fill_mass"][()], "the silo did not discharge"
    assert s["discharge_rate"][()] > 0 and s["discharge_rate_stderr"][()] > 0
    scene = f.attrs["scene"]
    assert (scene.decode() if isinstance(scene, bytes) else scene) == "hopper", scene
with h5py.File(sys.argv[2]) as f:
    # Two labels of the same sphere: the stream has the feed's composition. Per bin (5 samples)
    # only a few spheres leave this tiny silo, so the check pools the whole discharge: S = c/c0 - 1
    # within 4 binomial standard errors of 0, and the per-bin index is written for every bin.
    by_type = f["timeseries/discharged_mass_by_type"][()][:, -1]
    fed = f["summary/inserted_mass_by_type"][()]
    n = f["summary/removed_particles"][()]
    c, c0 = by_type[1] / by_type.sum(), fed[1] / fed.sum()
    assert abs(c / c0 - 1) < 4 * np.sqrt(c * (1 - c) / n) / c0, (c, c0, n)
    assert len(f["segregation/index"]) == len(f["segregation/time"]) >= 3
with h5py.File("funnel/results.h5") as f:  # the assembled funnel empties completely
    s = f["summary"]
    assert s["mass_in_scene"][()] == 0 and s["removed_particles"][()] == s["inserted_particles"][()] == 150
print("ok   mass balance, discharge and segregation checks")
PY
fi
[ $fails = 0 ] || exit 1
echo "hopper command tests passed"
