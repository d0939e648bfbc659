#!/usr/bin/env bash
# Beverloo sweep of the kept-full silo: `bagnold hopper hopper.prm` over the orifice width D at fixed grain
# size d, in geometrically similar silos (width 5 D, top 10 D above the orifice, the mesh scaling with D), so
# that D/d is the only length ratio that changes and the fit of W = C rho_b sqrt(g) (D - k d)^{3/2} measures
# the grain-size correction k alone; then the fill-height check at one D (top 15 D up). Each run writes
# OUT/<name>/summary.h5; plot_beverloo.py OUT fits and plots them.
#
#   studies/continuum_hopper/sweep.sh OUT [BAGNOLD] [EXTRA --set ARGUMENTS...]
#
# About 20 s a run on one core (8800 unknowns); set D_OVER_D="10 20" for a quick look. WIDTH_OVER_D (5),
# HEIGHT_OVER_D (10) and TALL_OVER_D (15) change the silo's proportions (the 3D sweep uses smaller ones).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:?usage: sweep.sh OUT [BAGNOLD] [--set ...]}
bagnold=${2:-$here/../../build/bagnold}
shift 2 || shift $#
d=0.53e-3
mkdir -p "$out"
run() {  # name D height extra...
  local name=$1 D=$2 H=$3
  shift 3
  local width
  width=$(awk -v D="$D" -v w="${WIDTH_OVER_D:-5}" 'BEGIN {print w * D}')
  "$bagnold" hopper "$here/hopper.prm" --output "$out/$name" --set "Granular material/Particle diameter=$d" \
    --set "Hopper/Orifice width=$D" --set "Hopper/Width=$width" --set "Hopper/Height=$H" "$@" \
    > "$out/$name.log" 2>&1 || { echo "FAILED: $name (see $out/$name.log)"; return 1; }
  echo "$name: D = $D m, H = $H m: $(grep '^discharge rate' "$out/$name.log")"
}
for ratio in ${D_OVER_D:-10 14 20 28 40 56}; do
  D=$(awk -v r="$ratio" -v d="$d" 'BEGIN {print r * d}')
  run "D$ratio" "$D" "$(awk -v D="$D" -v h="${HEIGHT_OVER_D:-10}" 'BEGIN {print h * D}')" "${@}"
done
D=$(awk -v d="$d" 'BEGIN {print 20 * d}')
run "D20_tall" "$D" "$(awk -v D="$D" -v h="${TALL_OVER_D:-15}" 'BEGIN {print h * D}')" "${@}"
