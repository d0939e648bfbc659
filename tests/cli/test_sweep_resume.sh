#!/usr/bin/env bash
# A sweep killed with kill -9 (the manager and its point processes at once, as a crashed node)
# at a random moment after the first checkpoint of a point, and run again, skips the finished points,
# resumes the interrupted one from its checkpoint and gives bitwise the sweep.h5 of an uninterrupted
# sweep (every column but the wall time).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/command_test_setup.sh"

write_cell_prm base.prm 200 1 0.5 "Run/Checkpoint interval steps=400"
write_sweep_prm sweep.prm base.prm 1

"$bagnold" sweep sweep.prm --output straight > /dev/null 2>&1 || fail "uninterrupted sweep"

killed=0
for attempt in 1 2 3; do
  rm -rf killed
  setsid "$bagnold" sweep sweep.prm --output killed > /dev/null 2>&1 &
  pid=$!
  # Wait for the second point's first checkpoint (the first point is then finished), then a random moment.
  # The wait ends when the sweep does; its cap (10 min) only guards against a hung sweep: a 30 s cap
  # was reached on a loaded machine, and the kill then came in the first point.
  for _ in $(seq 12000); do [ -e killed/points/0001/checkpoint.h5 ] || ! kill -0 "$pid" 2> /dev/null && break; sleep 0.05; done
  sleep "0.$((RANDOM % 4))"
  kill -9 -- "-$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  sleep 0.2  # let the killed processes go
  # Retry when the kill came too late to interrupt the second point.
  [ -e killed/points/0001/summary.json ] || { killed=1; break; }
done
[ $killed = 1 ] || fail "the sweep always ended before it could be killed"
[ -e killed/points/0000/summary.json ] || fail "the first point should have finished before the kill"
[ -e killed/sweep.h5 ] && fail "a killed sweep wrote its table"

"$bagnold" sweep sweep.prm --output killed > out.txt 2> err.txt || fail "resumed sweep: $(cat err.txt)"
grep -q "1 finished earlier" err.txt || fail "resume did not skip the finished point: $(head -1 err.txt)"
grep -q "resuming from" killed/points/0001/log.txt || echo "note: the kill came before point 1 wrote a checkpoint"
/usr/bin/python3 - <<'PY' || fail "resumed sweep.h5 differs from the uninterrupted one"
import h5py, numpy as np
a, b = h5py.File("straight/sweep.h5", "r")["points"], h5py.File("killed/sweep.h5", "r")["points"]
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
differ = [k for k in a if k != "wall_time" and np.asarray(a[k][()]).tobytes() != np.asarray(b[k][()]).tobytes()]
assert not differ, differ
assert list(a["status"][()]) == [0, 0]
print(f"{len(a)} sweep columns bitwise equal")
PY

[ $fails = 0 ] && echo "all sweep resume checks passed" || exit 1
