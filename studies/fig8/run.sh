#!/usr/bin/env bash
# Driver of `bagnold study fig8`: branch-length fabric of increasingly flat particles in quasi-static
# shear (the review's Fig. 8). A point that fails (exit 3) is listed in the summary, not drawn.
source "$(dirname "$0")/../study_driver.sh"
if [ "$mode" = quick ]; then
  # Minutes: 150 particles at I = 0.05 (shear rate 932.5 /s at the same pressure), spheres and disks
  # L/d = 1, 0.5, 0.2, 3 strain units (the last 1.5 averaged) at 20 steps per contact. Sweep/Points
  # take no grid constants, so each point carries them.
  small="Particles/Number = 150 & Shear cell/Shear rate = 932.5 & Run/Time step factor = 0.05 & \
Run/Max strain = 3 & Run/Min steady strain = 1.5"
  points="Particles/Shape = sphere & Particles/Aspect ratio = 1 & $small"
  for ar in 1 0.5 0.2; do points+="; Particles/Aspect ratio = $ar & $small"; done
  sweep_allowing_failures "$here/sweep.prm" --output "$out" --set "Sweep/Points=$points"
else
  sweep_allowing_failures "$here/sweep.prm" --output "$out"
fi
"$python" "$here/plot.py" "$out"
finish
