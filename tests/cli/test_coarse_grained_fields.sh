#!/usr/bin/env bash
# Coarse-grained fields of `bagnold shear-cell`: /fields in DIR/results.h5 and DIR/fields.xmf, on
# the default y grid and on an x-y grid with Lucy's kernel, checked by check_fields_xdmf.py; with
# Grid = none neither is written.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/command_test_setup.sh"

write_cell_prm cell.prm 300 0.3 0.1

expect profile 0 "results" -- shear-cell cell.prm --output profile
/usr/bin/python3 "$here/check_fields_xdmf.py" profile "y" || fail "y profile"
expect plane 0 "results" -- shear-cell cell.prm --output plane --set "Output/Coarse graining/Grid=x y" \
  --set "Output/Coarse graining/Kernel=lucy" --set "Output/Coarse graining/Kernel width=1.5"
/usr/bin/python3 "$here/check_fields_xdmf.py" plane "x y" || fail "x-y plane"
expect none 0 "results" -- shear-cell cell.prm --output none --set "Output/Coarse graining/Grid=none"
[ -e none/fields.xmf ] && fail "fields.xmf written with Grid = none"
/usr/bin/python3 -c "import h5py, sys; sys.exit('fields' in h5py.File('none/results.h5', 'r'))" || fail "/fields written with Grid = none"
expect bad_width 2 "Kernel width" -- shear-cell cell.prm --output bad --set "Output/Coarse graining/Kernel width=0"

[ $fails = 0 ] && echo "all coarse-grained field checks passed" || exit 1
