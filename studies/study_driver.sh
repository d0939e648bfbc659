# Sourced by each studies/<name>/run.sh, the drivers of `bagnold study NAME`: reads the arguments
# `quick|full OUTPUT`, and sets $here (the study's folder), $mode, $out, $bagnold (the executable
# `bagnold study` exported, else the build folder's) and $python (matplotlib + h5py + numpy).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)
mode=${1:?usage: run.sh quick|full|smoke OUTPUT}
out=${2:?usage: run.sh quick|full|smoke OUTPUT}
# A driver that has a seconds-long smoke version besides its quick one sets study_modes to "quick
# full smoke" before sourcing this file; for the others the smoke version is the quick one.
case $mode in
  quick|full) ;;
  smoke) [[ " ${study_modes:-quick full} " == *" smoke "* ]] || mode=quick ;;
  *) echo "run.sh: mode must be quick, full or smoke, not \"$mode\"" >&2; exit 2 ;;
esac
bagnold=${BAGNOLD:-$here/../../build/bagnold}
python=${BAGNOLD_PYTHON:-/usr/bin/python3}
mkdir -p "$out"
study_start=$(date +%s)

# Runs `bagnold sweep` and accepts failed points (exit 3) when the study records failures as data.
sweep_allowing_failures() {
  local rc=0
  "$bagnold" sweep "$@" || rc=$?
  [ $rc = 0 ] || [ $rc = 3 ] || { echo "sweep failed with exit code $rc" >&2; exit $rc; }
}

finish() { echo "study finished in $(($(date +%s) - study_start)) s: $out (summary.txt)"; }
