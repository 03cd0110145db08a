#!/usr/bin/env bash
# Shear-cell cost against the number of grains at the same grain size:
# prm/shear_cell.prm (R = 40 um, R = 5 cells, 2 x 2 points per cell) with
# 5, 10 and 20 columns of disks in a cell 8 R, 16 R and 32 R high (20, 80
# and 320 grains), 300 explicit steps each, no output. Prints the wall time
# per step of the time loop (median of N runs, default 3) and per grain.
#
#   bash benchmarks/shear_scaling.sh [N]
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-3}"
"$top/scripts/build.sh" > /dev/null
gmpm="${GMPM_BUILD_DIR:-$top/build}/gmpm"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]) }'; }

R=40e-6
printf "%8s %8s %8s %14s %16s\n" columns grains points "ms per step" "us per grain-step"
for columns in 5 10 20; do
  height=$((8 * columns / 5))   # in units of R: 8, 16, 32
  read -r W H nx ny <<< "$(awk -v R=$R -v c=$columns -v h=$height 'BEGIN {
    W = 2 * R + (c - 1) * sqrt(3) * R; H = h * R
    printf "%.15g %.15g %d %d", W, H, int(W / 8e-6 + 0.5), int(H / 8e-6 + 0.5) }')"
  sed -e "s/set Upper corner *= 7.03538290724796e-4, 6.4e-4/set Upper corner = $W, $H/" \
      -e "s/set Number of cells = 88, 80/set Number of cells = $nx, $ny/" \
      -e 's/set Integrator        = explicit/set Integrator = explicit\n  set Maximum number of steps = 300/' \
      -e 's/set Output interval *= 1e-6/set Output interval = 0\n  set Progress interval = 0/' \
      -e 's/set Statistics interval = 10$/set Statistics interval = 1000000/' \
      -e 's/set Interval = 5e-6/set Interval = 0/' \
      "$top/prm/shear_cell.prm" > shear.prm
  : > times
  for ((i = 0; i < runs; ++i)); do
    "$gmpm" shear.prm > log
    grains=$(sed -n 's/.* \([0-9]*\) grain(s), \([0-9]*\) material points.*/\1/p' log)
    points=$(sed -n 's/.* grain(s), \([0-9]*\) material points.*/\1/p' log)
    rate=$(sed -n 's/.*; \([0-9.e+]*\) particle-steps\/s.*/\1/p' log)
    awk -v p="$points" -v r="$rate" 'BEGIN { print 1e3 * p / r }' >> times
  done
  ms=$(median < times)
  printf "%8d %8d %8d %14.3f %16.2f\n" "$columns" "$grains" "$points" "$ms" \
    "$(awk -v ms="$ms" -v g="$grains" 'BEGIN { print 1e3 * ms / g }')"
done
