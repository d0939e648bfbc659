#!/usr/bin/env bash
# Particle snapshots of `bagnold shear-cell`: DIR/particles.h5, DIR/particles/NNNNNN.h5 and the
# XDMF sidecar DIR/particles.xmf for spheres (by strain) and cylinders (by steps, with quaternions
# and axes), checked against each other by check_xdmf.py.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/command_test_setup.sh"

write_cell_prm cell.prm 200 0.3 0.1

expect spheres 0 "results" -- shear-cell cell.prm --output spheres --set "Output/Snapshot interval=0.1"
/usr/bin/python3 "$here/check_xdmf.py" spheres sphere 4 || fail "sphere snapshots"
/usr/bin/python3 "$here/check_provenance.py" spheres/results.h5 spheres/particles.h5 || fail "provenance"
expect cylinders 0 "results" -- shear-cell cell.prm --output cylinders --set "Particles/Shape=cylinder" \
  --set "Particles/Aspect ratio=0.5" --set "Run/Max strain=0.05" --set "Run/Min steady strain=0.02" \
  --set "Output/Snapshot interval steps=200"
/usr/bin/python3 "$here/check_xdmf.py" cylinders cylinder 3 || fail "cylinder snapshots"

[ $fails = 0 ] && echo "all snapshot checks passed" || exit 1
