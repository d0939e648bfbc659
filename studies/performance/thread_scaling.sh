#!/usr/bin/env bash
# Thread scaling of the sphere shear cell: 1 and 2 threads run alternately, REPEATS times each, on
# the peer benchmark case (shear_N10000_nu0.5.prm), and the median particle-steps/s of each and
# their ratio are printed. Alternating the runs lets a change of machine load hit both alike.
#   studies/performance/thread_scaling.sh [N] [NU] [STEPS] [REPEATS]    defaults: 10000 0.5 15000 3
# Run it on an otherwise idle machine: spinning OpenMP threads lose most of their speed when
# another process holds a core.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
N=${1:-10000}; NU=${2:-0.5}; STEPS=${3:-15000}; REPEATS=${4:-3}
work=$(mktemp -d)
for r in $(seq "$REPEATS"); do
  for T in 1 2; do
    "$root/build/bagnold" shear-cell "$root/studies/performance/shear_N10000_nu0.5.prm" --output "$work/T$T.$r" \
      --set "Particles/Number=$N" --set "Shear cell/Solid fraction=$NU" --set "Run/Threads=$T" \
      --set "Run/Max steps=$STEPS" > /dev/null 2>&1
  done
done
/usr/bin/python3 - "$work" "$REPEATS" "$N" "$NU" <<'PY'
import sys, statistics, h5py
work, repeats, n, nu = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
rate = {t: [h5py.File(f"{work}/T{t}.{r}/results.h5", "r")["summary/particle_steps_per_second"][()]
            for r in range(1, repeats + 1)] for t in (1, 2)}
m1, m2 = statistics.median(rate[1]), statistics.median(rate[2])
print(f"N = {n}, nu = {nu}: 1 thread {m1:.3g} particle-steps/s, 2 threads {m2:.3g}; ratio {m2 / m1:.2f}")
print("  runs:", " ".join(f"{a:.3g}/{b:.3g}" for a, b in zip(rate[1], rate[2])))
PY
rm -rf "$work"
