#!/usr/bin/env bash
# Damaged input files: truncated and bit-flipped copies of a checkpoint.h5 (shear-cell --resume), of
# a sweep table sweep.h5 (fit), damaged copies of an STL wall (dem) and of a closure.json (chute, when
# bagnold-continuum is built) each stop the command with exit code 2 or 4 and a message naming the
# file: never a crash, never a run on damaged data (the checkpoint carries checksums: a flipped byte is refused, or lies where HDF5
# reads nothing and the resumed run is bitwise the undamaged one).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/command_test_setup.sh"
flips=${2:-12}

# Exit code and message of a command given a damaged file: 2 or 4 and the file named; 0 is allowed
# only where `may_pass` is set (a flipped byte the format does not use).
check() {
  local name=$1 file=$2 may_pass=$3; shift 3
  "$@" > out.txt 2> err.txt
  local rc=$?
  if [ $rc = 0 ] && [ "$may_pass" = yes ]; then echo "ok   $name: accepted (unused byte)"; return; fi
  if [ $rc != 2 ] && [ $rc != 4 ]; then fail "$name: exit $rc: $(tail -3 err.txt)"; return; fi
  grep -qF "$file" err.txt || { fail "$name: the message does not name $file: $(cat err.txt)"; return; }
  echo "ok   $name: exit $rc"
}

# ---- checkpoint.h5, from a run killed after its first checkpoint ----
write_cell_prm cell.prm 200 0.6 0.3 "Run/Checkpoint interval steps=100" "Output/Snapshot interval steps=200"
kill_when_exists run/checkpoint.h5 "$bagnold" shear-cell cell.prm --output run
[ -e run/checkpoint.h5 ] || { fail "no checkpoint to damage"; exit 1; }
/usr/bin/python3 "$here/damage_file.py" run/checkpoint.h5 checkpoint "$flips"
cp -r run reference && "$bagnold" shear-cell cell.prm --output reference --resume > /dev/null 2>&1 || fail "clean resume"
for damaged in checkpoint.trunc* checkpoint.flip*; do
  rm -rf resumed && cp -r run resumed && cp "$damaged" resumed/checkpoint.h5
  case $damaged in *flip*) may_pass=yes ;; *) may_pass=no ;; esac  # a byte HDF5 does not read
  check "checkpoint $damaged" resumed/checkpoint.h5 $may_pass timeout 60 "$bagnold" shear-cell cell.prm --output resumed --resume
  # A resume that was not refused must be the undamaged one, bitwise.
  if [ -e resumed/results.h5 ]; then /usr/bin/python3 "$here/compare_runs.py" reference resumed > /dev/null ||
    fail "checkpoint $damaged: resumed from damaged data"; fi
done

# ---- sweep.h5, read by bagnold fit ----
write_cell_prm base.prm 200 0.4 0.2
write_sweep_prm sweep.prm base.prm 2
write_prm fit.prm "Fit/Law=phi-of-I" "Fit/Sweep file=damaged.h5" "Fit/Plot=false" "Fit/Bootstrap samples=0"
"$bagnold" sweep sweep.prm --output sweep > /dev/null 2>&1 || fail "sweep"
/usr/bin/python3 "$here/damage_file.py" sweep/sweep.h5 table "$flips"
for damaged in table.trunc* table.flip*; do
  cp "$damaged" damaged.h5
  # A flipped byte of the data gives other numbers, which the fit may well accept.
  case $damaged in *flip*) may_pass=yes ;; *) may_pass=no ;; esac
  check "sweep table $damaged" damaged.h5 $may_pass timeout 60 "$bagnold" fit fit.prm --output fitted
done

# ---- an STL wall, read by bagnold dem: truncated, a NaN corner, wrong and huge triangle counts, a
# degenerate triangle (stl_fuzzer mutates many more) ----
/usr/bin/python3 - <<'PY'
import struct
def stl(triangles, count=None):
    count = len(triangles) if count is None else count
    body = b"".join(struct.pack("<12fH", 0, 0, 0, *[c for v in t for c in v], 0) for t in triangles)
    return b"plate".ljust(80, b" ") + struct.pack("<I", count) + body
plate = [((0, 0, 0), (12, 0, 0), (12, 0, 12)), ((0, 0, 0), (12, 0, 12), (0, 0, 12))]
open("plate.stl", "wb").write(stl(plate))
open("wall.nan", "wb").write(stl([((0, 0, 0), (12, float("nan"), 0), (12, 0, 12))] + plate[1:]))
open("wall.count", "wb").write(stl(plate, 3))
open("wall.huge", "wb").write(stl(plate, 0xFFFFFFFF))
open("wall.degenerate", "wb").write(stl([((0, 0, 0), (6, 0, 6), (12, 0, 12))] + plate[1:]))
PY
/usr/bin/python3 "$here/damage_file.py" plate.stl wall 0
for damaged in wall.trunc* wall.nan wall.count wall.huge wall.degenerate; do
  cp "$damaged" damaged.stl
  check "stl wall $damaged" damaged.stl no timeout 60 "$bagnold" dem "$here/tiny_funnel.prm" \
    --set "Parts/Walls=plane 0 0 0 0 1 0; stl $PWD/damaged.stl 1e-3" --output scene
done

# ---- closure.json, read by bagnold chute ----
if [ -x "$(dirname "$bagnold")/bagnold-continuum" ]; then
  write_prm chute.prm "Rheology/Law=closure" "Rheology/Closure file=closure.json"
  bad() { printf '%s' "$2" > closure.json; check "closure $1" closure.json no "$bagnold" chute chute.prm --output chute; }
  bad truncated '{"law": "mu-of-I", "parameters": {"mu_s": {"value": 0.38'
  bad wrong-type '{"law": "mu-of-I", "parameters": {"mu_s": {"value": "0.38"}}}'
  bad missing-key '{"law": "mu-of-I", "parameters": {"mu_s": {"value": 0.38}, "mu_2": {"value": 0.6}}}'
  bad nan '{"law": "mu-of-I", "parameters": {"mu_s": {"value": NaN}, "mu_2": {"value": 0.6}, "I_0": {"value": 0.3}}}'
  bad not-mu-of-I '{"law": "phi-of-I", "parameters": {"phi_c": {"value": 0.6}}}'
  bad unphysical '{"law": "mu-of-I", "parameters": {"mu_s": {"value": 0.6}, "mu_2": {"value": 0.4}, "I_0": {"value": 0.3}}}'
  bad empty ''
else
  echo "skip closure.json: bagnold-continuum is not built (sanitizer build)"
fi

[ $fails = 0 ] && echo "all malformed-input checks passed" || exit 1
