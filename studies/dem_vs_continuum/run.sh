#!/usr/bin/env bash
# Driver of `bagnold study dem-vs-continuum`: one particle set (cell.prm) in three geometries.
#   1. shear cells over I -> fitted mu(I) (and phi(I)) with standard errors, mu = tau/p against I on p,
#      and mu = tau/sigma_yy against I on sigma_yy (what an inclined layer's weight balances),
#   2. the DEM chute at two or three inclinations -> the continuum chute on each fitted closure at the
#      same slope, depth and bulk density (and the exact Bagnold profile of the fitted law),
#   3. the DEM slot silo at three or more orifice widths -> the continuum silo on the fitted closure
#      in the same geometry, with the DEM walls' friction,
# then plot.py: the figure, the ratios with their errors, summary.txt. The three DEM parts do not
# depend on each other and run side by side; each run's output is kept, so a rerun resumes.
study_modes="quick full smoke"
source "$(dirname "$0")/../study_driver.sh"
sweep_set=() fit_set=() chute_dem_set=() chute_set=() hopper_dem_set=() hopper_set=()
case $mode in
  full)
    # As committed: nine shear rates (I = 0.005-1, 500 spheres, 3% errors), the chute 20 d deep on
    # 10 d x 10 d (Silbert et al.'s size, steady after 400 sqrt(d/g)), the silo 20 d wide filled 24 d.
    angles="22 24 26" widths="4 5 6 7 8" ;;
  quick)
    # About 25 CPU minutes: six shear rates (I = 0.008-0.8) of 500 spheres to 10 strain units; the
    # chute 10 d deep on 8 d x 8 d for 300 sqrt(d/g) (averaged over the last 100); the silo 16 d wide
    # filled 16 d high, 30 sqrt(d/g) of discharge.
    angles="23 25" widths="4 5 6"
    sweep_set=(--set "Sweep/Axes=Shear cell/Shear rate = 1.6, 4, 10, 25, 63, 160; Run/Max strain = 10; \
Run/Min steady strain = 4")
    chute_dem_set=(--set "Chute/Depth=10" --set "Chute/Length=8" --set "Chute/Width=8" --set "Run/Flow time=300"
                   --set "Run/Average time=100")
    hopper_dem_set=(--set "Hopper/Width=16" --set "Hopper/Height=22" --set "Hopper/Fill height=16"
                    --set "Discharge/Discharge time=30") ;;
  smoke)
    # Seconds (ctest studies.dem_vs_continuum): the pipeline and the data's sanity, not the physics.
    angles="25" widths="4"
    sweep_set=(--set "Sweep/Axes=Shear cell/Shear rate = 4, 20, 60, 200; Particles/Number = 150; \
Run/Max strain = 3; Run/Min steady strain = 1; Run/Target relative error = 0.1")
    fit_set=(--set "Fit/Bootstrap samples=20")
    chute_dem_set=(--set "Chute/Depth=6" --set "Chute/Length=6" --set "Chute/Width=6" --set "Run/Settle time=2"
                   --set "Run/Flow time=20" --set "Run/Average time=10" --set "Run/Sample interval=0.5")
    chute_set=(--set "Mesh/Refinement=3")
    hopper_dem_set=(--set "Hopper/Width=10" --set "Hopper/Height=15" --set "Hopper/Fill height=8"
                    --set "Discharge/Settle time=10" --set "Discharge/Discharge time=6"
                    --set "Discharge/Sample interval=0.05")
    hopper_set=(--set "Mesh/Refinement=0" --set "Mesh/Orifice refinement=1") ;;
esac
step() { echo "==== dem-vs-continuum $1 ($(($(date +%s) - study_start)) s) ===="; }
# A DEM run into $1 unless it finished before (its results.h5 is there).
dem_once() {
  local dir=$1; shift
  [ -s "$dir/results.h5" ] && return 0
  rm -rf "$dir"
  "$bagnold" dem "$@" --output "$dir" > "$dir.log" 2>&1 || { echo "failed: $dir (see $dir.log)" >&2; return 3; }
}
# The continuum run that matches the DEM run in $2 (continuum_inputs.py), into $3, on the closure
# fitted into $4 (fit_mu: tau/p; fit_mu_yy: tau/sigma_yy).
continuum_like() {
  local kind=$1 dem_dir=$2 dir=$3 fit=$4; shift 4
  local sets=()
  while read -r line; do sets+=(--set "$line"); done < <("$python" "$here/continuum_inputs.py" "$kind" "$dem_dir")
  "$bagnold" "$kind" "$here/$kind.prm" --set "Rheology/Closure file=$out/$fit/closure.json" "${sets[@]}" "$@" \
    --output "$dir" > "$dir.log" 2>&1 || { echo "failed: $dir (see $dir.log)" >&2; return 3; }
  grep -E "^(surface velocity|discharge rate)" "$dir.log" | sed "s|^|$(basename "$dir"): |"
}

step "1/4: shear cells, the DEM chutes and the DEM silos, side by side"
mkdir -p "$out/chute_dem" "$out/hopper_dem" "$out/chute" "$out/chute_yy" "$out/hopper"
"$bagnold" sweep "$here/sweep.prm" --output "$out/sweep" "${sweep_set[@]}" > "$out/sweep.log" 2>&1 &
sweep_pid=$!
(for a in $angles; do dem_once "$out/chute_dem/theta_$a" "$here/chute_dem.prm" --set "Chute/Inclination=$a" \
   "${chute_dem_set[@]}"; done) &
chute_pid=$!
(for D in $widths; do dem_once "$out/hopper_dem/D_$D" "$here/hopper_dem.prm" --set "Hopper/Orifice width=$D" \
   "${hopper_dem_set[@]}"; done) &
hopper_pid=$!
rc=0
wait $sweep_pid || { echo "sweep failed: see $out/sweep.log" >&2; rc=3; }
wait $chute_pid || rc=3
wait $hopper_pid || rc=3
[ $rc = 0 ] || exit $rc
for a in $angles; do grep -h "mean velocity" "$out/chute_dem/theta_$a.log" 2>/dev/null | sed "s|^|DEM chute $a deg: |" || true; done
for D in $widths; do grep -h "discharge rate" "$out/hopper_dem/D_$D.log" 2>/dev/null | sed "s|^|DEM silo D = $D d: |" || true; done

step "2/4: mu(I) and phi(I) fitted to the shear cells"
"$bagnold" fit "$here/fit_mu.prm" --set "Fit/Sweep file=$out/sweep" --output "$out/fit_mu" "${fit_set[@]}" > "$out/fit_mu.log"
"$bagnold" fit "$here/fit_mu.prm" --set "Fit/Sweep file=$out/sweep" --set "Fit/Response=friction_coefficient_yy" \
  --output "$out/fit_mu_yy" "${fit_set[@]}" > "$out/fit_mu_yy.log"
"$bagnold" fit "$here/fit_phi.prm" --set "Fit/Sweep file=$out/sweep" --output "$out/fit_phi" "${fit_set[@]}" > "$out/fit_phi.log"
grep -h "^mu_s \|^mu_2 \|^I_0 \|^phi_c \|^a " "$out/fit_mu.log" "$out/fit_phi.log" || true
grep -h "^mu_s \|^mu_2 \|^I_0 " "$out/fit_mu_yy.log" | sed "s|^|on sigma_yy: |" || true

step "3/4: the continuum chutes and silos on the fitted closure"
for a in $angles; do
  continuum_like chute "$out/chute_dem/theta_$a" "$out/chute/theta_$a" fit_mu "${chute_set[@]}"
  continuum_like chute "$out/chute_dem/theta_$a" "$out/chute_yy/theta_$a" fit_mu_yy "${chute_set[@]}"
done
for D in $widths; do continuum_like hopper "$out/hopper_dem/D_$D" "$out/hopper/D_$D" fit_mu "${hopper_set[@]}"; done

step "4/4: comparison"
"$python" "$here/plot.py" "$out"
[ "$mode" = full ] || echo "the full version (bagnold study dem-vs-continuum --full): angles 22 24 26 deg at H = 20 d,"\
  "orifices 4-8 d in a silo 20 d wide, nine shear rates to 3% errors; several CPU hours (README.md)"
finish
