#!/usr/bin/env bash
# Side-by-side benchmark of the DEM hopper: bagnold's slot silo (studies/hopper_dem/base.prm, no
# refill) against LIGGGHTS (Debian's `liggghts`, hopper_liggghts.in) on the same geometry,
# particles, material, time step and skin, one thread each, in one run on this machine.
#   studies/performance/hopper_benchmark.sh [D] [SETTLE_TAU] [DISCHARGE_TAU]   defaults: 6 40 30
# D is the orifice width in d; the times are in sqrt(d/g). Prints particle-steps/s of each code over
# its whole run (fill, settle and discharge), their ratio, and both discharge rates W (mean mass flow
# over the second half of the discharge, when the start-up transient is over).
# Protocols differ in the fill: bagnold pours from a band under the lid until the fill is placed,
# LIGGGHTS tops up the silo to the same count (insert/pack) during its settling; both settle under a
# gate and then discharge. The geometry differs in the depth: periodic in bagnold, between front
# and back walls in LIGGGHTS (hopper_liggghts.in says why), so LIGGGHTS's W is somewhat lower.
# Needs: apt-get install liggghts; a build of bagnold in ./build.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
D=${1:-6}; SETTLE=${2:-40}; DISCHARGE=${3:-30}
work=$(mktemp -d)
cd "$work"
tau=$(/usr/bin/python3 -c "import math; print(math.sqrt(1e-3 / 9.81))")

# bagnold: its fill count and time step decide LIGGGHTS's.
"$root/build/bagnold" dem "$root/studies/hopper_dem/base.prm" --set "Hopper/Orifice width=$D" \
  --set "Hopper/Refill=false" --set "Discharge/Settle time=$SETTLE" --set "Discharge/Discharge time=$DISCHARGE" \
  --set "Discharge/Sample interval=0.25" --output bagnold > bagnold.log 2>&1
read -r b_rate b_w n dt < <(/usr/bin/python3 - bagnold/results.h5 <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], 'r')
s = f['summary']
t, m = f['timeseries/time'][()], f['timeseries/discharged_mass'][()]
half = t >= 0.5 * t[-1]
w = np.polyfit(t[half], m[half], 1)[0]
print(s['particle_steps_per_second'][()], w, int(s['filled_particles'][()]), s['time_step'][()])
PY
)

# LIGGGHTS: the bottom with its slot as a mesh (two strips at the orifice level, out to the box).
/usr/bin/python3 - "$D" > bottom.stl <<'PY'
import sys
D = float(sys.argv[1]) * 1e-3
xc, y, z0, z1 = 12e-3, 6e-3, 0.0, 3e-3
print("solid bottom")
for a, b in ((0.0, xc - D / 2), (xc + D / 2, 24e-3)):
    for tri in (((a, z0), (b, z0), (b, z1)), ((a, z0), (b, z1), (a, z1))):
        print(" facet normal 0 1 0\n  outer loop")
        for x, z in tri: print(f"   vertex {x:.9g} {y:.9g} {z:.9g}")
        print("  endloop\n endfacet")
print("endsolid bottom")
PY
settle_steps=$(/usr/bin/python3 -c "print(int(round($SETTLE * $tau / $dt)))")
exchange=$(/usr/bin/python3 -c "print(max(1, int(round(0.05 * $tau / $dt))))")
discharge_steps=$(/usr/bin/python3 -c "print(int(round($DISCHARGE * $tau / $dt / $exchange)) * $exchange)")
liggghts -in "$root/studies/performance/hopper_liggghts.in" -var D "$D" -var N "$n" -var dt "$dt" \
  -var settle "$settle_steps" -var discharge "$discharge_steps" -var exchange "$exchange" \
  -var bottom bottom.stl -log liggghts.log -echo none -screen liggghts.screen  # (-screen none: segfault reading the mesh)
read -r l_rate l_w < <(/usr/bin/python3 - liggghts.log "$dt" <<'PY'
import sys, re, numpy as np
dt = float(sys.argv[2])
steps = loop = 0.0
t, m = [], []
rows = None
for line in open(sys.argv[1]):
    w = line.split()
    if w[:2] == ["Step", "Atoms"]: rows = []; continue
    if line.startswith("Loop time"):
        # "Loop time of T on P procs for S steps with A atoms": atoms of the end of the run
        loop += float(w[3])
        steps += sum(rows) / len(rows) * float(w[8]) if rows else float(w[8]) * float(w[11])
        rows = None; continue
    if rows is not None and len(w) == 3 and w[0].isdigit(): rows.append(float(w[1]))
    if w[:1] == ["discharge"]: t.append(float(w[-2])); m.append(float(w[-1]))
t, m = np.array(t) - t[0], m[0] - np.array(m)
half = t >= 0.5 * t[-1]
print(steps / loop, np.polyfit(t[half], m[half], 1)[0])
PY
)
printf "%-10s %14s %10s %14s\n" code "p-steps/s" "ratio" "W (g/s)"
printf "%-10s %14.3g %10.2f %14.3f\n" LIGGGHTS "$l_rate" 1.00 "$(/usr/bin/python3 -c "print($l_w * 1e3)")"
printf "%-10s %14.3g %10.2f %14.3f\n" bagnold "$b_rate" "$(/usr/bin/python3 -c "print($b_rate / $l_rate)")" \
  "$(/usr/bin/python3 -c "print($b_w * 1e3)")"
echo "fill: $n spheres, time step $dt s; logs in $work"
