#!/usr/bin/env bash
# Driver of `bagnold study fig4`: normalized shear stress against solid fraction for cylinders of
# several aspect ratios and spheres, frictionless and with friction 0.5 (Guo & Curtis 2015, Fig. 4).
study_modes="quick full smoke"
source "$(dirname "$0")/../study_driver.sh"
source "$here/../shape_sweep.sh"
case $mode in
  full)
    sweep_allowing_failures "$here/sweep.prm" --output "$out/sweep" \
      --set "Sweep/Points=$(sphere_points "0.05 0.1 0.2 0.3 0.4 0.5 0.55" "0 0.5")" ;;
  quick)
    # About half an hour on 2 shared cores: rods AR 2 and disks AR 0.5 beside spheres at three solid
    # fractions, 100 bodies, 6 strain units, 25 steps per contact (0.04 t_c: studies/speed_accuracy
    # resolves no stress error up to 0.1 t_c for spheres).
    nus="0.1 0.3 0.5"
    small="Particles/Number = 100; Run/Time step factor = 0.04; Run/Max strain = 6; Run/Min steady strain = 3"
    sweep_allowing_failures "$here/sweep.prm" --output "$out/sweep" --set "Sweep/Axes=Material/Friction = 0, 0.5; \
Shear cell/Solid fraction = $(comma_list "$nus"); Particles/Aspect ratio = 0.5, 2; $small" \
      --set "Sweep/Points=$(sphere_points "$nus" "0 0.5" "$small")" ;;
  smoke)
    # Seconds (ctest studies.fig4): rods AR 2 and spheres at nu = 0.2, both frictions, 30 bodies, one
    # strain unit: the pipeline and the data's sanity, not the physics.
    small="Particles/Number = 30; Run/Max strain = 1; Run/Min steady strain = 0.5"
    "$bagnold" sweep "$here/sweep.prm" --output "$out/sweep" --set "Sweep/Axes=Material/Friction = 0, 0.5; \
Shear cell/Solid fraction = 0.2; Particles/Aspect ratio = 2; $small" \
      --set "Sweep/Points=$(sphere_points 0.2 "0 0.5" "$small")" ;;
esac
"$python" "$here/plot.py" "$out"
finish
