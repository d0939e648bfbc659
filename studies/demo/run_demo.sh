#!/usr/bin/env bash
# The end-to-end demo: DEM shear-cell sweep -> mu(I) fit with uncertainties -> continuum chute on the
# fitted law -> one figure. Usage: studies/demo/run_demo.sh [OUTPUT_DIR] (default out/demo).
# Reruns resume: finished sweep points are kept.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-out/demo}
bagnold=${BAGNOLD:-$root/build/bagnold}
mkdir -p "$out"
start=$(date +%s)
step() { echo; echo "==== demo $1 ($(($(date +%s) - start)) s) ===="; }

step "1/4: shear-cell sweep over the inertial number (9 points, 2 at a time)"
"$bagnold" sweep "$here/sweep.prm" --output "$out/sweep"

step "2/4: fit mu(I) with standard errors"
"$bagnold" fit "$here/fit.prm" --set "Fit/Sweep file=$out/sweep" --output "$out/fit"

step "3/4: continuum chute flow on the fitted law"
"$bagnold" chute "$here/chute.prm" --set "Rheology/Closure file=$out/fit/closure.json" --output "$out/chute"

step "4/4: figure"
if /usr/bin/python3 -c "import h5py, matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$here/plot_demo.py" "$out"
else
  echo "python3-h5py / python3-matplotlib missing: figure skipped (the data are in $out)"
fi
echo
echo "demo finished in $(($(date +%s) - start)) s: $out/demo.png"
