#!/usr/bin/env bash
# bagnold chute: bad input gets one message naming the parameter, its value and the allowed range (exit 2,
# nothing written); a run that does not converge exits with 3, gives the residual history and leaves nothing;
# a good run writes summary.h5, chute.vtu and chute.pvd.
example=$(realpath "$2")
source "$(dirname "$0")/command_test_setup.sh"
cp "$example" run.prm
small='--set Mesh/Refinement=3'
expect negative-depth 2 'Chute/Depth' '"-1"' '(0, inf)' 'm' -- chute run.prm --set "Chute/Depth=-1"
expect dimension 2 'Dimension' '"4"' '[2, 3]' -- chute run.prm --set "Dimension=4"
expect law 2 'Rheology/Law' '"kinetic"' 'jop2006 | closure' -- chute run.prm --set "Rheology/Law=kinetic"
expect below-repose 2 'Chute/Inclination' '"15"' 'no steady flow' -- chute run.prm --set "Chute/Inclination=15"
expect mu2-below-mus 2 'Rheology/mu_2' 'must exceed' -- chute run.prm --set "Rheology/mu_2=0.3"
expect no-closure 2 'Rheology/Closure file' -- chute run.prm --set "Rheology/Law=closure" --set "Rheology/Closure file=missing.json"
expect closure-and-mu 2 'Rheology/mu_s' 'closure file' -- chute run.prm --set "Rheology/Law=closure" --set "Rheology/mu_s=0.4"
[ ! -e run ] || { echo "FAIL: a rejected run created its output folder"; fails=$((fails+1)); }
expect no-convergence 3 'did not converge' 'residual history: 0: ' 'nothing written' -- chute run.prm $small --set "Nonlinear solver/Max iterations=2" --output failed
[ ! -e failed ] || { echo "FAIL no-convergence: output left behind: $(ls failed)"; fails=$((fails+1)); }
expect params 0 'Particle diameter' 'kg/m^3' 'Inclination' 'degrees' -- params chute
expect run 0 'surface velocity' -- chute run.prm $small --output good
for f in summary.h5 chute.vtu chute.pvd; do
  [ -s "good/$f" ] || { echo "FAIL run: good/$f missing"; fails=$((fails+1)); }
done
expect startup 0 'surface velocity' -- chute run.prm $small --set "Start-up/End time=0.5" --set "Start-up/Time step=0.05" --output startup
[ -s startup/summary.h5 ] || { echo "FAIL startup: no summary.h5"; fails=$((fails+1)); }
/usr/bin/python3 "$(dirname "$0")/check_provenance.py" good/summary.h5 || fails=$((fails+1))
expect startup-step 2 'Start-up/Time step' 'must not exceed' -- chute run.prm --set "Start-up/End time=0.5" --set "Start-up/Time step=1"
[ $fails = 0 ] && echo "all chute command-line checks passed" || exit 1
