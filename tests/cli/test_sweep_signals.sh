#!/usr/bin/env bash
# A sweep manager killed alone (SIGTERM, SIGINT, SIGHUP; and SIGKILL) leaves none of its point
# processes running: it passes the signal on and waits for them (SIGKILL: the kernel sends them
# SIGTERM), and then dies of the signal itself. A rerun resumes the stopped points.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/command_test_setup.sh"
set -m  # background jobs keep SIGINT (a non-interactive shell would start them ignoring it)

# Points that run until they are stopped.
write_prm base.prm "Particles/Number=200" "Run/Max strain=1e6" "Run/Max steps=1e9" "Run/Target relative error=1e-9"
write_sweep_prm sweep.prm base.prm 2

for signal in TERM INT HUP KILL; do
  rm -rf out
  "$bagnold" sweep sweep.prm --output out > /dev/null 2> err.txt &
  manager=$!
  points=""
  for _ in $(seq 100); do  # until both points run (at most 20 s)
    points=$(pgrep -P $manager | tr '\n' ' ')
    [ $(echo $points | wc -w) = 2 ] && break
    sleep 0.2
  done
  [ $(echo $points | wc -w) = 2 ] || { fail "$signal: the points did not start: $(cat err.txt)"; kill -9 $manager; continue; }
  kill -$signal $manager
  wait $manager
  rc=$?
  left=""
  for _ in $(seq 50); do  # SIGKILL: the points get their SIGTERM from the kernel at once
    left=""
    for p in $points; do kill -0 $p 2> /dev/null && left="$left $p"; done
    [ -z "$left" ] && break
    sleep 0.1
  done
  if [ -n "$left" ]; then
    fail "$signal: point processes$left still run after the manager stopped"
    kill -9 $left 2> /dev/null
  elif [ $rc != $((128 + $(kill -l $signal))) ]; then
    fail "$signal: the manager exited with $rc"
  else
    echo "ok   $signal: manager exit $rc, no point left running"
  fi
done
[ -z "$(ls out/points/*/failed.json 2> /dev/null)" ] || fail "a stopped point was recorded as failed"
exit $((fails > 0))
