#!/usr/bin/env bash
# Checkpoint and restart of `bagnold shear-cell`: a run killed with kill -9 at a random moment after
# its first checkpoint and resumed with --resume gives bitwise the results and final particles of an
# uninterrupted run; a folder with a checkpoint is not overwritten without --resume; a resume with
# other parameters is refused naming the parameter.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/command_test_setup.sh"
threads=${2:-1}

write_cell_prm cell.prm 200 3 1 "Shear cell/Control=fixed pressure" "Run/Threads=$threads" \
  "Run/Checkpoint interval steps=400" "Output/Snapshot interval=0.5"

"$bagnold" shear-cell cell.prm --output straight > /dev/null 2>&1 || fail "uninterrupted run"

# Kill at a random moment once the first checkpoint exists (within the first 2/3 of the run).
killed_once=0
for attempt in 1 2 3; do
  rm -rf killed
  "$bagnold" shear-cell cell.prm --output killed > /dev/null 2>&1 &
  pid=$!
  for _ in $(seq 600); do [ -e killed/checkpoint.h5 ] || ! kill -0 "$pid" 2> /dev/null && break; sleep 0.05; done
  sleep "0.$((RANDOM % 10))"
  if kill -9 "$pid" 2> /dev/null; then wait "$pid" 2> /dev/null; killed_once=1; break; fi
  wait "$pid"
done
[ $killed_once = 1 ] || fail "the run always ended before it could be killed"
[ -e killed/checkpoint.h5 ] || fail "no checkpoint left by the killed run"
ls killed | grep -q '\.tmp$' && echo "note: the kill interrupted a write; its .tmp file is ignored"

expect refuse_without_resume 2 "holds a checkpoint" "--resume" -- shear-cell cell.prm --output killed
expect refuse_other_parameters 2 "Shear cell/Pressure" "differs from the checkpoint" -- \
  shear-cell cell.prm --output killed --resume --set "Shear cell/Pressure=2000"
expect resume 0 "resuming from" -- shear-cell cell.prm --output killed --resume
[ -e killed/checkpoint.h5 ] && fail "the checkpoint outlived the finished run"
/usr/bin/python3 "$here/compare_runs.py" straight killed || fail "resumed run differs from the uninterrupted one"

# --resume without a checkpoint starts from the beginning.
expect resume_without_checkpoint 0 "starting from the beginning" -- shear-cell cell.prm --output fresh --resume

[ $fails = 0 ] && echo "all checkpoint checks passed" || exit 1
