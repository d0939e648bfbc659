#!/usr/bin/env bash
# Driver of `bagnold study glued-spheres`: glued spheres per rod against true cylinders and
# spherocylinders, error against cost.
source "$(dirname "$0")/../study_driver.sh"
if [ "$mode" = quick ]; then
  # 100 rods, 5 strain units (the last 2.5 averaged) at 20 steps per contact: the same 14 points.
  small="Particles/Number = 100 & Run/Time step factor = 0.05 & Run/Max strain = 5 & Run/Min steady strain = 2.5"
  grid="" points=""
  for nu in 0.1 0.4; do
    for shape in cylinder spherocylinder; do
      points+="${points:+; }Shear cell/Solid fraction = $nu & Particles/Shape = $shape & $small"
    done
    for n in 2 3 5 10 20; do
      points+="; Shear cell/Solid fraction = $nu & Particles/Shape = glued spheres & Particles/Spheres per particle = $n & $small"
    done
  done
  "$bagnold" sweep "$here/sweep.prm" --output "$out" --set "Sweep/Axes=$grid" --set "Sweep/Points=$points"
else
  "$bagnold" sweep "$here/sweep.prm" --output "$out"
fi
"$python" "$here/plot.py" "$out"
finish
