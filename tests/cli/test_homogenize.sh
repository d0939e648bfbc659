#!/usr/bin/env bash
# `bagnold homogenize` on the snapshots of short shear-cell runs, a snapshot at every sample with
# its contacts: leaving out the one taken at the start, the snapshots are the samples, so the
# homogenized results (every /summary mean and error, the time series, the distributions and the
# coarse-grained fields) equal the on-the-fly ones to round-off (compare_homogenized.py), for
# spheres and for cylinders; and it refuses snapshots without contacts (exit 2). Cylinders of a
# size spread, and spheres of one: the solid volume (V sum s_k^3, sum 4/3 pi r^3) is summed in tag
# order by both (dem::solid_volume_in_tag_order, dem::sphere_volume_in_tag_order; a snapshot lists
# the particles in the engine's order at that step), so the solid fractions agree bit for bit
# (seed 2: summed in its snapshots' order, the volume differs in the last bit, 2e-16; seed 1's
# orders happen to give the same bits).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/command_test_setup.sh"
fail() { echo "FAIL $*"; fails=$((fails+1)); }

# Time step imposed so that a sample is a whole number of steps: 0.01 / (1000 1/s x 1e-7 s) = 100.
cat > cell.prm <<'PRM'
subsection Particles
  set Number = 200
end
subsection Run
  set Max strain = 0.3
  set Min steady strain = 0.1
  set Time step = 1e-7
end
subsection Output
  set Snapshot interval steps = 100
  set Snapshot contacts = true
  set Coarse graining/Grid = x y
end
PRM

expect spheres 0 "results" -- shear-cell cell.prm --output spheres
expect homogenize_spheres 0 "snapshots        31 (from 1)" -- homogenize spheres --set "Homogenize/First snapshot=1" \
  --output spheres_h
/usr/bin/python3 "$here/compare_homogenized.py" spheres/results.h5 spheres_h/results.h5 || fail "spheres"

expect cylinders 0 "results" -- shear-cell cell.prm --output cylinders --set "Particles/Shape=cylinder" \
  --set "Particles/Aspect ratio=2" --set "Run/Max strain=0.15" --set "Run/Min steady strain=0.05" \
  --set "Run/Time step=5e-8" --set "Output/Snapshot interval steps=200"
expect homogenize_cylinders 0 "(from 1)" -- homogenize cylinders/particles.h5 \
  --set "Homogenize/First snapshot=1" --set "Homogenize/Threads=2" --output cylinders_h
/usr/bin/python3 "$here/compare_homogenized.py" cylinders/results.h5 cylinders_h/results.h5 || fail "cylinders"

# Solid fractions of a run and of its homogenization, bit for bit.
same_solid_fraction() {  # RUN HOMOGENIZED LABEL
  /usr/bin/python3 - "$1/results.h5" "$2/results.h5" "$3" <<'PY' || fail "$3: solid fraction not bitwise"
import sys
import h5py
import numpy as np
run, homogenized = (h5py.File(name, "r") for name in sys.argv[1:3])
for name in ("timeseries/solid_fraction", "summary/solid_fraction"):
    a, b = run[name][()], homogenized[name][()]
    if not np.array_equal(a, b):
        sys.exit(f"{name}: differs by up to {np.max(np.abs(a - b)):.3g} (relative {np.max(np.abs(a / b - 1)):.3g})")
print(f"ok   {sys.argv[3]}: the solid fractions agree bit for bit")
PY
}
for shape in cylinder sphere; do
  aspect=2; [ $shape = sphere ] && aspect=1
  expect sized_$shape 0 "results" -- shear-cell cell.prm --output sized_$shape --set "Particles/Shape=$shape" \
    --set "Particles/Aspect ratio=$aspect" --set "Particles/Size spread=0.3" --set "Run/Max strain=0.05" \
    --set "Run/Min steady strain=0.02" --set "Run/Time step=5e-8" --set "Output/Snapshot interval steps=200" \
    --set "Run/Seed=2"
  expect homogenize_sized_$shape 0 "(from 1)" -- homogenize sized_$shape --set "Homogenize/First snapshot=1" \
    --output sized_${shape}_h
  /usr/bin/python3 "$here/compare_homogenized.py" sized_$shape/results.h5 sized_${shape}_h/results.h5 || fail "sized ${shape}s"
  same_solid_fraction sized_$shape sized_${shape}_h "sized ${shape}s"
done

expect without_contacts_run 0 "results" -- shear-cell cell.prm --output bare --set "Output/Snapshot contacts=false" \
  --set "Run/Max strain=0.02" --set "Run/Min steady strain=0.01"
expect without_contacts 2 "holds no contacts" "Output/Snapshot contacts" -- homogenize bare/particles/000001.h5
expect past_the_last 2 "Homogenize/First snapshot" -- homogenize spheres --set "Homogenize/First snapshot=99"
expect params 0 "First snapshot" "Coarse graining" -- params homogenize

[ $fails = 0 ] && echo "all homogenize checks passed" || exit 1
