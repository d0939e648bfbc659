#!/usr/bin/env bash
# `bagnold dem` chute of rigid bodies (issue 7): a thin layer of rods (true cylinders of aspect ratio
# 2) on the rough base of fixed spheres, inclined at 40 degrees where it flows, for 6 sqrt(d/g)
# (seconds): it flows (mean v_x > 0.1 sqrt(g d), the binned v_x growing with height), stays finite,
# keeps its mass (every rod in the layer's bins; the coarse-grained density integrates to the rods'
# and the base's mass within 5%, the rest the kernel's tail below the grid) and writes the depth
# profiles, the order parameter S of the axes among them. Periods too short for the rods' bounding
# diameter exit with 2, naming the parameter and the pair range.
source "$(dirname "$0")/command_test_setup.sh"
prm=$2
rods=(--set "Particles/Shape=cylinder" --set "Particles/Aspect ratio=2" --set "Material/Young modulus=3e6"
      --set "Chute/Length=5" --set "Chute/Width=5" --set "Chute/Depth=3" --set "Chute/Inclination=40"
      --set "Run/Settle time=8" --set "Run/Flow time=6" --set "Run/Average time=3")
expect short_period 2 "Chute/Length" "bounding diameter" -- dem "$prm" "${rods[@]}" --set "Chute/Length=3" --output bad
[ ! -e bad ] || { echo "FAIL: bad input wrote output"; fails=$((fails+1)); }
expect rods 0 "flowing cylinders" "mean velocity" -- dem "$prm" "${rods[@]}" --output rods
[ -s rods/results.h5 ] || { echo "FAIL: no results.h5"; exit 1; }
if /usr/bin/python3 -c "import h5py" 2>/dev/null; then
  /usr/bin/python3 - rods/results.h5 <<'PY' || fails=$((fails+1))
import sys, math, h5py, numpy as np
with h5py.File(sys.argv[1]) as f:
    s, p = f["summary"], f["profile"]
    assert f.attrs["shape"] in ("cylinder", b"cylinder"), f.attrs["shape"]
    for name in ("solid_fraction", "velocity", "stress", "contact_stress", "kinetic_stress", "binned/velocity_x",
                 "binned/order_parameter"):
        assert np.all(np.isfinite(p[name][()])), name
    d, g = s["diameter"][()], s["gravity"][()]
    assert s["mean_velocity"][()] > 0.1 * math.sqrt(g * d), ("no flow", s["mean_velocity"][()])
    n, v, S = p["binned/particles"][()], p["binned/velocity_x"][()], p["binned/order_parameter"][()]
    occupied = n > 1
    assert abs(n.sum() - s["flowing_particles"][()]) < 1e-9, ("rods left the layer", n.sum(), s["flowing_particles"][()])
    assert v[occupied][-1] > v[occupied][0] > 0, ("the flow does not shear", v[occupied])
    assert np.all((S[occupied] > 0) & (S[occupied] <= 1)), S
    h, phi, rho = p["height"][()], p["solid_fraction"][()], s["density"][()]
    area = s["period_x"][()] * s["period_z"][()]
    rod = math.pi / 6 * d**3                                    # of equal volume
    base = math.pi / 6 * (2.0 / (3 * 2.0)) * d**3                # spheres of the rod diameter, d_c^3 = d^3 / (1.5 AR)
    mass = rho * (s["flowing_particles"][()] * rod + s["base_particles"][()] * base)
    integral = rho * phi.sum() * (h[1] - h[0]) * area
    assert abs(integral / mass - 1) < 0.05, ("mass", integral, mass)
print("ok   the rods flowed, in the layer, mass kept, profiles and S(y) written")
PY
fi
[ $fails = 0 ] || exit 1
echo "rigid chute command tests passed"
