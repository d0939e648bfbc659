#!/usr/bin/env bash
# Driver of `bagnold study fig7`: the order parameter S against max(L/d, d/L) at nu = 0.5, mu = 0
# (Guo & Curtis 2015, Fig. 7).
study_modes="quick full smoke"
source "$(dirname "$0")/../study_driver.sh"
case $mode in
  full) sweep_allowing_failures "$here/sweep.prm" --output "$out/sweep" ;;
  quick)
    # About 25 minutes on 2 shared cores: disks AR 0.5, cylinders AR 1, rods AR 2 and 4, 120 bodies
    # (the fewest whose box holds an AR 4 rod's pair range twice), 8 strain units at 25 steps per
    # contact.
    sweep_allowing_failures "$here/sweep.prm" --output "$out/sweep" --set "Sweep/Axes=Particles/Aspect ratio = \
0.5, 1, 2, 4; Particles/Number = 120; Run/Time step factor = 0.04; Run/Max strain = 8; Run/Min steady strain = 4" ;;
  smoke)
    # Seconds (ctest studies.fig7): disks AR 0.5 and rods AR 2 at nu = 0.3 (packing to 0.5 takes
    # longer than the smoke run may), 30 bodies, one strain unit.
    "$bagnold" sweep "$here/sweep.prm" --output "$out/sweep" --set "Sweep/Axes=Particles/Aspect ratio = 0.5, 2; \
Shear cell/Solid fraction = 0.3; Particles/Number = 30; Run/Max strain = 1; Run/Min steady strain = 0.5" ;;
esac
"$python" "$here/plot.py" "$out"
finish
