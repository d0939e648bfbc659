#!/usr/bin/env bash
# Solve time of the continuum chute and hopper versus the number of unknowns, on 1 and on 2 MPI processes
# (PROCESSES="1" for the single-process scaling alone).
# On a shared machine only ratios measured under the same load mean anything, so the runs are interleaved: for
# each size, REPEATS rounds of one 1-process and one 2-process run back to back, the order alternating from round
# to round (1 2, 2 1, 1 2, ...) so that a drift of the load does not favour either. Each run records the solve
# time (/solver/solve_time of summary.h5: the nonlinear solve with its assembly and linear solves, not the start
# of MPI or the output), the CPU time of all its processes (user + system, /usr/bin/time of mpirun) and the load
# average before it. The processes yield the core while they wait for messages (mpi_yield_when_idle), without
# which, on a loaded machine, two processes busy-wait for each other.
#   Chute (studies/continuum/chute.prm, 2D, period twice the depth, 2^r cells across it): ~18 * 4^r unknowns.
#   Hopper (studies/continuum_hopper/hopper.prm, D = 38 d, Orifice refinement 3, with grid sequencing): Refinement r
#   gives 3.1e3, 8.8e3, 3.1e4, 1.2e5, 4.7e5 unknowns for r = 0 ... 4.
#
#   studies/performance/continuum_parallel.sh OUT [BAGNOLD-CONTINUUM]
#     environment: CHUTE_R ("3 4 5 6 7"), HOPPER_R ("0 1 2 3"), REPEATS (3), PROCESSES ("1 2"), METHOD
#     (iterative | direct; default iterative)
# Each row also records the FGMRES iterations per linear system (/solver/linear_iteration_history: median and
# largest), which a mesh-independent preconditioner keeps bounded as the mesh is refined.
# Writes OUT/runs.csv (one row per run) and, through plot_continuum_parallel.py, prints the table (unknowns,
# median times on 1 and 2 processes, their ratio with its spread over the rounds, the exponent of time against
# unknowns) and draws OUT/continuum_parallel.png.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:?usage: continuum_parallel.sh OUT [BAGNOLD-CONTINUUM]}
continuum=${2:-$here/../../build/bagnold-continuum}
repeats=${REPEATS:-3}
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 OMPI_MCA_mpi_yield_when_idle=1
csv=$out/runs.csv
echo "scene,r,processes,round,unknowns,solve_s,cpu_s,linear_iterations,newton_iterations,systems,median_per_system,max_per_system,load" > "$csv"
field() {  # field FILE DATASET
  /usr/bin/python3 -c "import h5py, sys; print(h5py.File(sys.argv[1], 'r')[sys.argv[2]][()])" "$1" "$2"
}
per_system() {  # per_system FILE: systems, median and largest FGMRES iterations per linear system
  /usr/bin/python3 -c "import h5py, sys, numpy as np; h = h5py.File(sys.argv[1], 'r')['/solver/linear_iteration_history'][()]
print(f'{len(h)},{np.median(h):g},{h.max():g}')" "$1"
}
run() {  # run SCENE R NP ROUND
  local scene=$1 r=$2 np=$3 round=$4 dir=$out/$1-r$2-np$3 load
  local args=(--set "Mesh/Refinement=$r" --set "Linear solver/Method=${METHOD:-iterative}")
  if [ "$scene" = chute ]; then
    args+=(--set "Mesh/Periodic cells=$((2 * 2**r))"); prm=$here/../continuum/chute.prm
  else
    args+=(--set "Mesh/Grid sequencing=true"); prm=$here/../continuum_hopper/hopper.prm
  fi
  load=$(cut -d' ' -f1 /proc/loadavg)
  rm -rf "$dir"
  /usr/bin/time -f "%U %S" -o "$dir.time" mpirun -np "$np" --oversubscribe --bind-to none "$continuum" "$scene" "$prm" \
    --output "$dir" "${args[@]}" > "$dir.log" 2>&1 || { echo "FAILED: $scene r = $r on $np processes (see $dir.log)" >&2; return 1; }
  local h5=$dir/summary.h5
  echo "$scene,$r,$np,$round,$(field "$h5" /solver/dofs),$(field "$h5" /solver/solve_time),$(awk '{print $1 + $2}' "$dir.time"),$(field "$h5" /solver/linear_iterations),$(field "$h5" /solver/newton_iterations),$(per_system "$h5"),$load" >> "$csv"
}
for scene in chute hopper; do
  sizes=${CHUTE_R-3 4 5 6 7}
  [ "$scene" = hopper ] && sizes=${HOPPER_R-0 1 2 3}
  for r in $sizes; do
    for round in $(seq 1 "$repeats"); do
      order=${PROCESSES-1 2}
      [ $((round % 2)) = 0 ] && order=$(echo "$order" | tr ' ' '\n' | tac | tr '\n' ' ')
      for np in $order; do run "$scene" "$r" "$np" "$round" || true; done
    done
    echo "done: $scene r = $r ($(date -u +%H:%M:%S))" >&2
  done
done
/usr/bin/python3 "$here/plot_continuum_parallel.py" "$csv" "$out/continuum_parallel.png"
