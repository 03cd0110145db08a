#!/usr/bin/env bash
# Explicit MPM speed: particle-steps per second (points x steps / wall
# seconds of the time loop, no VTU output) of benchmarks/two_disks.prm on
# one core and on 2 MPI ranks; median of N runs (default 5).
#
#   bash benchmarks/explicit_speed.sh [N]
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-5}"
"$top/scripts/build.sh" > /dev/null
gmpm="${GMPM_BUILD_DIR:-$top/build}/gmpm"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]) }'; }

for ranks in 1 2; do
  : > rates
  for ((i = 0; i < runs; ++i)); do
    if [ "$ranks" -eq 1 ]; then
      "$gmpm" "$top/benchmarks/two_disks.prm" > log
    else
      mpirun --oversubscribe -np "$ranks" "$gmpm" "$top/benchmarks/two_disks.prm" > log
    fi
    sed -n 's/.*; \([0-9.e+]*\) particle-steps\/s.*/\1/p' log >> rates
  done
  printf "%d rank(s): median %.3g particle-steps/s over %d runs (all: %s)\n" \
    "$ranks" "$(median < rates)" "$runs" "$(sort -g rates | tr '\n' ' ')"
done
