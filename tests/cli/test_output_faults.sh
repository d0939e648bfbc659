#!/usr/bin/env bash
# Output faults. An output folder that cannot be created or written to is refused before the run
# starts (exit code 4, the folder named). A disk that fills up in the middle of a run (a tmpfs with
# room for 1.6 checkpoints and the first snapshots, as root; else ulimit -f) stops it with
# exit code 4 and a message, leaves no half-written file, and keeps the last checkpoint valid: the
# run resumes from it on a disk with room.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/command_test_setup.sh"
mounted=""
cleanup() { for m in $mounted; do umount "$m" 2> /dev/null; done; rm -rf "$work"; }
trap cleanup EXIT

write_cell_prm cell.prm 200 0.6 0.3 "Run/Checkpoint interval steps=100" "Output/Snapshot interval steps=40"
write_prm sweep.prm "Sweep/Base=cell.prm" "Sweep/Axes=Shear cell/Solid fraction = 0.2, 0.3"
write_prm fit.prm "Fit/Sweep file=$here/../../studies/fit"
write_prm dem.prm "Chute/Depth=10"

# ---- folders that cannot be created, or written to ----
echo "a file, not a folder" > plain_file
refused() {  # NAME FOLDER COMMAND...: exit 4 naming the folder, before any work
  local name=$1 folder=$2; shift 2
  "$@" --output "$folder" > out.txt 2> err.txt
  local rc=$?
  if [ $rc != 4 ]; then fail "$name: exit $rc, expected 4: $(tail -2 err.txt)"
  elif ! grep -qF "$folder" err.txt; then fail "$name: the message does not name $folder: $(cat err.txt)"
  elif grep -q "^step \|sweep: .* running" err.txt; then fail "$name: the run started before the refusal"
  else echo "ok   $name"; fi
}
for folder in plain_file/out; do
  refused "shear-cell into $folder" $folder "$bagnold" shear-cell cell.prm
  refused "sweep into $folder" $folder "$bagnold" sweep sweep.prm
  refused "dem into $folder" $folder "$bagnold" dem dem.prm
  refused "fit into $folder" $folder "$bagnold" fit fit.prm
done
readonly_folder=""
if [ "$(id -u)" = 0 ]; then
  mkdir -p ro && mount -t tmpfs -o ro,size=64k tmpfs ro 2> /dev/null && mounted="$mounted $work/ro" && readonly_folder=ro
else
  mkdir -p ro && chmod 555 ro && readonly_folder=ro  # root would write into it anyway
fi
if [ -n "$readonly_folder" ]; then
  refused "shear-cell into a read-only folder" ro/out "$bagnold" shear-cell cell.prm
  refused "sweep into a read-only folder" ro/out "$bagnold" sweep sweep.prm
  refused "fit into a read-only folder" ro/out "$bagnold" fit fit.prm
else
  echo "skip read-only folder: cannot mount a read-only tmpfs"
fi

# ---- a disk that fills up in the middle of the run ----
full_disk() {  # runs bagnold with at most $room kB of room in $1
  if [ -n "$small" ]; then "$bagnold" "${@:2}"; else (ulimit -f $room; "$bagnold" "${@:2}"); fi
}
# Room for the first checkpoint and the snapshots before it, not for a second checkpoint beside it.
kill_when_exists probe/checkpoint.h5 "$bagnold" shear-cell cell.prm --output probe
room=$(( ($(du -sb probe | cut -f1) + $(stat -c %s probe/checkpoint.h5) * 6 / 10) / 1024 ))  # kB
small=""
if [ "$(id -u)" = 0 ] && mkdir -p small && mount -t tmpfs -o size=${room}k tmpfs small 2> /dev/null; then
  mounted="$mounted $work/small"
  small=small
  where=small/run
else
  where=run  # ulimit -f limits each file instead: the results outgrow it
  echo "note: no tmpfs (not root or no mount): using ulimit -f"
fi
full_disk "$where" shear-cell cell.prm --output "$where" > out.txt 2> err.txt
rc=$?
if [ $rc != 4 ]; then
  fail "disk full: exit $rc, expected 4: $(tail -3 err.txt)"
else
  grep -q "cannot write" err.txt && echo "ok   disk full: exit 4: $(grep 'cannot write' err.txt | head -1 | cut -c1-160)" ||
    fail "disk full: no message naming the file: $(cat err.txt)"
  ls "$where" "$where/particles" 2> /dev/null | grep -q '\.tmp$' && fail "disk full: a half-written .tmp file is left"
  if [ -e "$where/checkpoint.h5" ]; then
    rm -rf roomy && cp -r "$where" roomy && rm -rf "$where"
    "$bagnold" shear-cell cell.prm --output roomy --resume > out.txt 2> err.txt &&
      grep -q "resuming from" err.txt && echo "ok   disk full: the last checkpoint resumes on a disk with room" ||
      fail "disk full: the checkpoint left behind does not resume: $(tail -3 err.txt)"
  else
    fail "disk full: the disk filled before the first checkpoint"
  fi
fi
[ $fails = 0 ] && echo "all output-fault checks passed" || exit 1
