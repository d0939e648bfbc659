#!/usr/bin/env bash
# Driver of `bagnold study fig5`: dilute shear stress against A_eff^-2 with the fitted law (Guo &
# Curtis 2015, Fig. 5): a sweep, two `bagnold fit` runs of the A_eff law (all points of
# nu <= 0.1 together, and each solid fraction on its own), then plot.py.
study_modes="quick full smoke"
source "$(dirname "$0")/../study_driver.sh"
source "$here/../shape_sweep.sh"
fit_options=()
case $mode in
  full)
    sweep_allowing_failures "$here/sweep.prm" --output "$out/sweep" \
      --set "Sweep/Points=$(sphere_points "0.05 0.1 0.2" 0)" ;;
  quick)
    # About half an hour on 2 shared cores: disks AR 0.5, rods AR 2 and 4 and spheres at nu = 0.1
    # and 0.2, 100 bodies, 40 strain units at 25 steps per contact. The cold start heats up for some
    # 20 strain units (longer at nu = 0.05, hence not here: after 20 strain units its spheres were
    # still colder than those at nu = 0.1, and their stress 8 times below Lun's). The runs stop before their 1% error target, so the fits take the
    # unconverged points, weighted by their standard errors.
    nus="0.1 0.2"
    small="Particles/Number = 100; Run/Time step factor = 0.04; Run/Max strain = 40; Run/Min steady strain = 15"
    sweep_allowing_failures "$here/sweep.prm" --output "$out/sweep" --set "Sweep/Axes=Shear cell/Solid fraction = \
$(comma_list "$nus"); Particles/Aspect ratio = 0.5, 2, 4; $small" --set "Sweep/Points=$(sphere_points "$nus" 0 "$small")"
    fit_options=(--set "Fit/Use unconverged points=true") ;;
  smoke)
    # Seconds (ctest studies.fig5): disks AR 0.5, rods AR 2 and spheres at nu = 0.1, 30 bodies, two
    # strain units (still heating up: the pipeline and the data's sanity, not the law).
    small="Particles/Number = 30; Run/Max strain = 2; Run/Min steady strain = 1"
    "$bagnold" sweep "$here/sweep.prm" --output "$out/sweep" --set "Sweep/Axes=Shear cell/Solid fraction = 0.1; \
Particles/Aspect ratio = 0.5, 2; $small" --set "Sweep/Points=$(sphere_points 0.1 0 "$small")"
    fit_options=(--set "Fit/Use unconverged points=true" --set "Fit/Bootstrap samples=20") ;;
esac
# Fit/Plot draws each fit's own report figure; plot.py draws the study's.
"$bagnold" fit "$here/fit.prm" --set "Fit/Sweep file=$out/sweep" --set "Fit/Plot=false" "${fit_options[@]}" \
  --output "$out/fit_dilute"
"$bagnold" fit "$here/fit.prm" --set "Fit/Sweep file=$out/sweep" --set "Fit/Plot=false" "${fit_options[@]}" \
  --set "Fit/Filter=" --set "Fit/Group by=shear_cell.solid_fraction" --output "$out/fit_by_solid_fraction"
"$python" "$here/plot.py" "$out"
finish
