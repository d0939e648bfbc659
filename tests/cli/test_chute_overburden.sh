#!/usr/bin/env bash
# The DEM chute's depth profile of sigma_yy against the overburden (issue 7): in a layer homogeneous
# along the base and steady on average, the y momentum balance of the coarse-grained fields is
#   sigma_yy(y) = g cos(theta) int_y^top rho(y') dy'
# wherever the kernel reaches no force but gravity and the contacts, i.e. above the base's fixed
# spheres, whose holding forces (at their centres, a quarter of a base diameter or more below the
# base surface) the kernel spreads over 3 widths w. Asserted between h = 3 w and 3 w below the free
# surface (where the solid fraction falls to half its peak), to a fraction of the weight per area
# m g cos(theta) / A of the flowing particles (what each case measured, and the largest blocking
# error of sigma_yy there):
#  * spheres at rest on the base (10 deg), w = 0.5 d and 0.25 d: 1% (0.04% and 0.05%; 0.07%);
#  * spheres flowing (24 deg, 0.2 sqrt(g d)): 3% (0.6%; 1.5%);
#  * rods (true cylinders of aspect ratio 2, on base spheres of their diameter) at rest (20 deg): 3%
#    (1.1%; 1.8%).
# The basal normal stress (/summary/basal_normal_stress: the base's contact forces themselves) is the
# weight per area to the same tolerances (1.0003, 1.0003, 1.006, 1.014), and so it is for spheres
# on a flat base at 10 deg (Chute/Base = flat: the frictional plane under the bed, whose contacts
# were left out of it: 0 before). There the plane's holding forces act on the bottom spheres, whose
# centres lie d/2 above it, and the kernel spreads them over 3 w about those centres: the band
# starts at 3 w + d/2 (at 3 w, the node 1.6 d up was 1.0-1.3% below the overburden, for seeds 1-7,
# where the ones above were 0.51% at most). The spheres roll on the plane and the layer fluctuates
# more than at rest: standard errors up to 0.55% (sigma_yy) and 0.63% (basal); measured, seeds 1-7,
# sigma_yy within 0.51% of the overburden and the basal stress within 0.73% of the weight (seed 1:
# 0.9995 +- 0.005); asserted 2%, over 3 of the largest standard errors (was 3%, the flowing
# layer's, with the kernel's 1.1% at the lowest node inside it).
# Near the base the profile is the kernel's average over the base's holding forces too, and falls
# below the overburden: at the base surface to 0.77 of the weight per area for spheres at rest with
# the default w = 0.5 d, 0.91 with w = 0.25 d (the overburden there 0.97: the kernel spreads 3% of
# the flowing mass below the surface); asserted: the narrower kernel's deficit there is less than
# half the default's. About 8 s of CPU.
# A flat base has no base spheres: a Chute/Base thickness other than its default is refused there
# (exit 2, the message naming both parameters and their values), not ignored.
source "$(dirname "$0")/command_test_setup.sh"
prm=$2
small=(--set "Chute/Length=5" --set "Chute/Width=5" --set "Run/Settle time=8" --set "Run/Average time=3"
       --set "Run/Sample interval=0.1")
spheres=("${small[@]}" --set "Chute/Depth=6" --set "Run/Flow time=5")
expect rest 0 "results" -- dem "$prm" "${spheres[@]}" --set "Chute/Inclination=10" --output rest
expect rest_narrow 0 "results" -- dem "$prm" "${spheres[@]}" --set "Chute/Inclination=10" \
  --set "Profile/Kernel width=0.25" --output rest_narrow
expect flat 0 "results" -- dem "$prm" "${spheres[@]}" --set "Chute/Inclination=10" --set "Chute/Base=flat" \
  --output flat
expect flat_thickness 2 '"Chute/Base thickness" = "1"' '"Chute/Base" = "flat"' -- dem "$prm" "${spheres[@]}" \
  --set "Chute/Base=flat" --set "Chute/Base thickness=1" --output flat_thickness
[ ! -e flat_thickness ] || { echo "FAIL flat_thickness: a refused run created its output folder"; fails=$((fails+1)); }
expect flowing 0 "results" -- dem "$prm" "${spheres[@]}" --set "Chute/Inclination=24" --set "Run/Flow time=12" \
  --set "Run/Average time=10" --output flowing
expect rods 0 "results" -- dem "$prm" "${small[@]}" --set "Particles/Shape=cylinder" --set "Particles/Aspect ratio=2" \
  --set "Material/Young modulus=3e6" --set "Chute/Depth=4" --set "Chute/Inclination=20" --set "Run/Flow time=5" \
  --output rods
if /usr/bin/python3 -c "import h5py" 2>/dev/null; then
  /usr/bin/python3 - <<'PY' || fails=$((fails+1))
import math, h5py, numpy as np

def profile(folder, lowest_centre=0.0):
    with h5py.File(folder + "/results.h5") as f:
        s, p = f["summary"], f["profile"]
        d, g, theta, rho = s["diameter"][()], s["gravity"][()], s["inclination"][()], s["density"][()]
        h, phi = p["height"][()], p["solid_fraction"][()]
        syy = p["stress"][()].reshape(-1, 3, 3)[:, 1, 1]
        w = s["kernel_width"][()]
        error = f["fields/stress_stderr"][()].reshape(-1, 3, 3)[:, 1, 1]
        # Of the flowing particles (a rod has the volume of the sphere of diameter d).
        weight = s["flowing_particles"][()] * rho * math.pi / 6 * d**3 * g * math.cos(theta) / (s["period_x"][()] * s["period_z"][()])
        basal, basal_error = s["basal_normal_stress"][()], s["basal_normal_stress_stderr"][()]
    column = phi * rho * g * math.cos(theta) * (h[1] - h[0])
    overburden = np.cumsum(column[::-1])[::-1] - 0.5 * column  # midpoint rule from the top
    top = h[phi > 0.5 * phi.max()].max()
    band = (h >= 3 * w + lowest_centre * d) & (h <= top - 3 * w)
    assert band.sum() >= 3, (folder, "no nodes away from the base and the surface", band.sum())
    off = np.abs(syy - overburden)[band].max() / weight
    at_base = (np.interp(0.0, h, overburden) - np.interp(0.0, h, syy)) / weight
    print(f"{folder:12s} |sigma_yy - overburden| <= {off:.4f} of the weight per area over [{3 * w / d + lowest_centre:.2f}, {(top - 3 * w) / d:.2f}] d"
          f" (standard error <= {error[band].max() / weight:.4f});"
          f" at the base surface sigma_yy {np.interp(0.0, h, syy) / weight:.3f}, overburden {np.interp(0.0, h, overburden) / weight:.3f}")
    print(f"{folder:12s} basal normal stress {basal / weight:.4f} +- {basal_error / weight:.4f} of the weight per area")
    return off, at_base, abs(basal / weight - 1)

ok = True
# (folder, tolerance, height of the lowest centres above the base surface in d: the flat base's spheres)
for folder, tolerance, lowest in (("rest", 0.01, 0.0), ("rest_narrow", 0.01, 0.0), ("flat", 0.02, 0.5),
                                  ("flowing", 0.03, 0.0), ("rods", 0.03, 0.0)):
    off, _, basal_off = profile(folder, lowest)
    if not off < tolerance:
        print(f"FAIL {folder}: sigma_yy misses the overburden by {off:.4f} of the weight per area (tolerance {tolerance})")
        ok = False
    if not basal_off < tolerance:
        print(f"FAIL {folder}: the basal normal stress misses the weight per area by {basal_off:.4f} (tolerance {tolerance})")
        ok = False
deficit, narrow = profile("rest")[1], profile("rest_narrow")[1]
if not 0 < narrow < 0.5 * deficit:
    print(f"FAIL: the deficit at the base, {deficit:.3f} (w = 0.5 d) and {narrow:.3f} (w = 0.25 d), is not the kernel's")
    ok = False
assert ok
print("ok   sigma_yy is the overburden away from the base and the free surface; the base's deficit is the kernel's")
PY
fi
[ $fails = 0 ] || exit 1
echo "chute overburden tests passed"
