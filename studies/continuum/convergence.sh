#!/usr/bin/env bash
# Convergence of the chute solution to the exact Bagnold profile: error versus cell size and the observed
# order, from `bagnold chute` runs on 4 ... 128 cells across the depth (a few seconds in all).
#
#   studies/continuum/convergence.sh [BAGNOLD] [EXTRA --set ARGUMENTS...]
#
# The regularisation is made negligible (gamma_r = 1e-7 sqrt(g/d), p_min = 1e-9 phi rho_s g h) so that the
# error is the discretisation error; with the defaults it levels off near 4e-5 from 32 cells on. Expected:
# order 2 in L2 and 3/2 at the surface, set by the (h - z)^{3/2} singularity of the profile at the free
# surface (see tests/continuum/test_chute.cpp).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bagnold=${1:-$here/../../build/bagnold}
shift || true
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "%6s %12s %8s %12s %8s %12s %8s\n" cells cell_size dofs L2_error order surface_err order
previous=""
for r in 2 3 4 5 6 7; do
  "$bagnold" chute "$here/chute.prm" --output "$work/r$r" --set "Mesh/Refinement=$r" \
    --set "Rheology/Regularization strain rate=1e-7" --set "Rheology/Pressure floor=1e-9" "$@" \
    > "$work/out.txt" 2> /dev/null
  l2=$(awk '/^velocity L2 error/ {print $4}' "$work/out.txt")
  surface=$(awk '/^surface velocity/ {gsub(/\)/, "", $NF); print $NF}' "$work/out.txt")
  dofs=$(awk '/^solver/ {for (k = 1; k <= NF; ++k) if ($k == "dofs,") print $(k-1)}' "$work/out.txt")
  h=$(awk -v r=$r 'BEGIN {print 0.01 / 2^r}')
  if [ -n "$previous" ]; then
    read -r h0 l20 s0 <<< "$previous"
    orders=$(awk -v h0=$h0 -v h=$h -v a=$l20 -v b=$l2 -v c=$s0 -v d=$surface \
      'BEGIN {printf "%8.3f %12.3e %8.3f", log(a/b)/log(h0/h), d, log(c/d)/log(h0/h)}')
  else
    orders=$(awk -v d=$surface 'BEGIN {printf "%8s %12.3e %8s", "-", d, "-"}')
  fi
  printf "%6d %12.4e %8d %12.3e %s\n" $((2**r)) "$h" "$dofs" "$l2" "$orders"
  previous="$h $l2 $surface"
done
