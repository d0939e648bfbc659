#!/usr/bin/env bash
# Thread scaling of the sphere shear cell on the peer benchmark case (shear_N10000_nu0.5.prm):
# per repeat, one run on 1 thread, one on 2 threads, and two independent 1-thread runs at the same
# time. The last gives the machine's own ceiling for this workload: two copies that never
# synchronize still share the caches, the memory bus and, on a virtual machine, the host's cores,
# so their summed speed over one copy's is the most 2 threads can give. Prints the medians of the
# particle-steps/s, the 2-thread ratio, the ceiling ratio, and the 2-thread ratio over the ceiling.
#   studies/performance/thread_scaling.sh [N] [NU] [STEPS] [REPEATS]    defaults: 10000 0.5 15000 3
#   BAGNOLD=path/to/bagnold overrides the executable (to compare two builds).
# Run it on an otherwise idle machine: spinning OpenMP threads lose most of their speed when
# another process holds a core. Also prints the cores' cache-line round trip (core_round_trip, built
# beside bagnold): the threads exchange their blocks' border particles every step, so a machine whose
# two cores are far apart (on a virtual machine this can change from minute to minute) scales less
# than its ceiling.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
N=${1:-10000}; NU=${2:-0.5}; STEPS=${3:-15000}; REPEATS=${4:-3}
bagnold=${BAGNOLD:-$root/build/bagnold}
round_trip=$(dirname "$bagnold")/studies/core_round_trip
work=$(mktemp -d)
latency() { if [ -x "$round_trip" ]; then "$round_trip"; else echo "?"; fi; }
before=$(latency)
run() {  # run OUTPUT THREADS
  "$bagnold" shear-cell "$root/studies/performance/shear_N10000_nu0.5.prm" --output "$1" \
    --set "Particles/Number=$N" --set "Shear cell/Solid fraction=$NU" --set "Run/Threads=$2" \
    --set "Run/Max steps=$STEPS" > /dev/null 2>&1
}
for r in $(seq "$REPEATS"); do
  run "$work/T1.$r" 1
  run "$work/T2.$r" 2
  run "$work/A.$r" 1 & run "$work/B.$r" 1; wait
done
after=$(latency)
/usr/bin/python3 - "$work" "$REPEATS" "$N" "$NU" "$before" "$after" <<'PY'
import sys, statistics, h5py
work, repeats, n, nu = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
before, after = sys.argv[5], sys.argv[6]
def rate(name, r):
    with h5py.File(f"{work}/{name}.{r}/results.h5", "r") as f:
        return f["summary/particle_steps_per_second"][()]
runs = range(1, repeats + 1)
one = [rate("T1", r) for r in runs]
two = [rate("T2", r) for r in runs]
pair = [rate("A", r) + rate("B", r) for r in runs]
m1, m2, mp = statistics.median(one), statistics.median(two), statistics.median(pair)
print(f"N = {n}, nu = {nu}: 1 thread {m1:.3g} particle-steps/s, 2 threads {m2:.3g}, "
      f"two 1-thread copies {mp:.3g} together")
print(f"  2 threads / 1 thread {m2 / m1:.2f}; machine ceiling (two copies / one) {mp / m1:.2f}; "
      f"2 threads / ceiling {m2 / mp:.2f}")
print(f"  core-to-core cache-line round trip: {before} ns before, {after} ns after")
print("  runs (1 thread / 2 threads / two copies):",
      "  ".join(f"{a:.3g}/{b:.3g}/{c:.3g}" for a, b, c in zip(one, two, pair)))
PY
rm -rf "$work"
