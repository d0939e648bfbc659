#!/usr/bin/env bash
# `bagnold homogenize` on the snapshots of short shear-cell runs, a snapshot at every sample with
# its contacts: leaving out the one taken at the start, the snapshots are the samples, so the
# homogenized results (every /summary mean and error, the time series, the distributions and the
# coarse-grained fields) equal the on-the-fly ones to round-off (compare_homogenized.py), for
# spheres and for cylinders; and it refuses snapshots without contacts (exit 2).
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

expect without_contacts_run 0 "results" -- shear-cell cell.prm --output bare --set "Output/Snapshot contacts=false" \
  --set "Run/Max strain=0.02" --set "Run/Min steady strain=0.01"
expect without_contacts 2 "holds no contacts" "Output/Snapshot contacts" -- homogenize bare/particles/000001.h5
expect past_the_last 2 "Homogenize/First snapshot" -- homogenize spheres --set "Homogenize/First snapshot=99"
expect params 0 "First snapshot" "Coarse graining" -- params homogenize

[ $fails = 0 ] && echo "all homogenize checks passed" || exit 1
