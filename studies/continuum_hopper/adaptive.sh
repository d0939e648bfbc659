#!/usr/bin/env bash
# Adaptive against uniform refinement for the discharge rate of hopper.prm (D = 38 d): uniform meshes
# Refinement 0..3 (Orifice refinement 3), then adaptive meshes from Refinement 0 with 1..4 Kelly steps
# (Mesh/Adaptive refinement steps, fraction 0.3). Prints one line per run: cells, unknowns, W; a run that does
# not converge is reported and the others go on. UNIFORM ("0 1 2 3") and ADAPTIVE ("1 2 3 4") choose the runs.
#
#   studies/continuum_hopper/adaptive.sh OUT [BAGNOLD]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:?usage: adaptive.sh OUT [BAGNOLD]}
bagnold=${2:-$here/../../build/bagnold}
mkdir -p "$out"
run() {  # name --set...
  local name=$1
  shift
  "$bagnold" hopper "$here/hopper.prm" --output "$out/$name" "$@" > "$out/$name.log" 2>&1 ||
    { echo "FAILED: $name (see $out/$name.log)"; return 1; }
  /usr/bin/python3 - "$out/$name/summary.h5" "$name" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    print(f"{sys.argv[2]:12s} cells {int(f['/solver/cells'][()]):6d}  unknowns {int(f['/solver/dofs'][()]):7d}  "
          f"W = {f['/summary/discharge_rate'][()]:.6f} kg/(m s)")
PY
}
for r in ${UNIFORM-0 1 2 3}; do run "uniform$r" --set "Mesh/Refinement=$r" || true; done
for a in ${ADAPTIVE-1 2 3 4}; do
  run "adaptive$a" --set "Mesh/Refinement=0" --set "Mesh/Adaptive refinement steps=$a" || true
done
