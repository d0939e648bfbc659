#!/usr/bin/env bash
# bagnold hopper: bad input gets one message naming the parameter, its value and the allowed range (exit 2,
# nothing written); a run that does not converge exits with 3, gives the residual history and leaves nothing;
# a good run writes summary.h5 with the discharge rate, hopper.vtu and hopper.pvd.
example=$(realpath "$2")
source "$(dirname "$0")/command_test_setup.sh"
cp "$example" run.prm
small=(--set "Mesh/Refinement=0" --set "Mesh/Orifice refinement=1")
expect negative-width 2 'Hopper/Width' '"-1"' '(0, inf)' 'm' -- hopper run.prm --set "Hopper/Width=-1"
expect half-angle 2 'Hopper/Hopper half-angle' '"95"' '(0, 90]' -- hopper run.prm --set "Hopper/Hopper half-angle=95"
expect wide-orifice 2 'Hopper/Orifice width' '"0.2"' 'below Hopper/Width' -- hopper run.prm --set "Hopper/Orifice width=0.2"
expect short-wedge 2 'Hopper/Height' 'wedge height' -- hopper run.prm --set "Hopper/Hopper half-angle=5"
expect wall-law 2 'Hopper/Wall friction' '"slip"' 'no-slip | coulomb' -- hopper run.prm --set "Hopper/Wall friction=slip"
expect law 2 'Rheology/Law' '"kinetic"' 'jop2006 | closure' -- hopper run.prm --set "Rheology/Law=kinetic"
[ ! -e run ] || { echo "FAIL: a rejected run created its output folder"; fails=$((fails+1)); }
expect no-convergence 3 'did not converge' 'residual history: 0: ' 'nothing written' -- hopper run.prm "${small[@]}" --set "Nonlinear solver/Max iterations=2" --output failed
[ ! -e failed ] || { echo "FAIL no-convergence: output left behind: $(ls failed)"; fails=$((fails+1)); }
expect params 0 'Orifice width' 'Hopper half-angle' 'degrees' 'barker-gray-2017' -- params hopper
expect run 0 'discharge rate' -- hopper run.prm "${small[@]}" --set "Hopper/Height=0.15" --output good
for f in summary.h5 hopper.vtu hopper.pvd; do
  [ -s "good/$f" ] || { echo "FAIL run: good/$f missing"; fails=$((fails+1)); }
done
/usr/bin/python3 - good/summary.h5 <<'PY' || fails=$((fails+1))
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    W = f["/summary/discharge_rate"][()]
    assert W > 0 and f["/summary/discharge_rate"].attrs["unit"] in (b"kg/(m s)", "kg/(m s)"), W
    assert abs(f["/summary/inflow_rate"][()] / W - 1) < 1e-8
    assert f["/solver/converged"][()] == 1 and "rheology" in f.attrs
print("ok   summary.h5: discharge rate", W)
PY
/usr/bin/python3 "$(dirname "$0")/check_provenance.py" good/summary.h5 || fails=$((fails+1))
# The command's defaults (Refinement 2, 30 813 unknowns, direct solver) converge. With the former pressure floor
# 1e-4 Newton stalled at a relative residual of 4.6e-3 (exit 3): the floor's curvature at the tensile points of the
# top corners cut the line search's steps to 2^-10 (hopper_parameters.cpp). W must be that of the floor 1e-4
# solved by continuation with the default Mesh/Top cell viscosity 0.1 in the top row of cells: 17.9630445 kg/(m s)
# (every start and both solvers reach it to 2e-16; without that viscosity two roots lay 3.6e-6 apart, and the
# stalled state of the former floor was 2.6e-4 off). About 12 s of CPU time.
: > defaults.prm
expect defaults 0 'discharge rate' -- hopper defaults.prm --output defaults
/usr/bin/python3 - defaults/summary.h5 <<'PY' || fails=$((fails+1))
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    W = f["/summary/discharge_rate"][()]
    assert abs(W / 17.9630445 - 1) < 1e-6, W
print("ok   defaults: discharge rate", W)
PY
[ $fails = 0 ] && echo "all hopper command-line checks passed" || exit 1
