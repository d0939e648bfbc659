#!/usr/bin/env bash
# Driver of `bagnold study fig6`: snapshots of sheared disks and rods at nu = 0.5 (the review's Fig. 6).
source "$(dirname "$0")/../study_driver.sh"
if [ "$mode" = quick ]; then
  # Minutes: 150 particles, disks L/d = 0.25 and rods L/d = 4, 3 strain units at 20 steps per contact.
  "$bagnold" sweep "$here/sweep.prm" --output "$out" --set "Sweep/Axes=Particles/Aspect ratio = 0.25, 4; \
Particles/Number = 150; Run/Time step factor = 0.05; Run/Max strain = 3; Run/Min steady strain = 1; Output/Snapshot interval = 3"
else
  "$bagnold" sweep "$here/sweep.prm" --output "$out"
fi
"$python" "$here/render.py" "$out"
finish
