#!/usr/bin/env bash
# Two-disk collision: benchmarks/two_disks.prm (320 x 320 cells, 102 936
# points, dt = 5e-4 s) run through the collision to t = 3.5 s on one rank.
# Prints particle-steps/s, the share of the time loop spent in grain
# contact, and the total energy at maximum compression (the row of largest
# strain energy) and at the end, relative to the start.
#
#   bash benchmarks/collision.sh [volume weighting: true|false, default true]
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
weighting="${1:-true}"
"$top/scripts/build.sh" > /dev/null
gmpm="${GMPM_BUILD_DIR:-$top/build}/gmpm"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"

sed -e 's/set End time *= .*/set End time = 3.5/' \
    -e 's/set Statistics interval *= .*/set Statistics interval = 10/' \
    -e 's|set Directory *= .*|set Directory = collision|' \
    "$top/benchmarks/two_disks.prm" > collision.prm
printf 'subsection Contact\n  set Volume weighting = %s\nend\n' "$weighting" >> collision.prm
"$gmpm" collision.prm > log

rate=$(sed -n 's/.*; \([0-9.e+]*\) particle-steps\/s.*/\1/p' log)
total=$(sed -n 's/^| Total wallclock time elapsed since start *| *\([0-9.e+]*\)s.*/\1/p' log)
contact=$(sed -n 's/^| grain contact *| *[0-9]* *| *\([0-9.e+]*\)s.*/\1/p' log)
# Columns (0-based): 1 time, 5 strain energy, 7 (E - E0) / E0.
awk -v rate="$rate" -v total="$total" -v contact="$contact" -v vw="$weighting" '
  NR > 1 { if ($6 > max_s) { max_s = $6; t_c = $2; e_c = $8 } t_end = $2; e_end = $8 }
  END {
    printf "volume weighting %s: %.3g particle-steps/s, grain contact %.1f %% of %.0f s\n", vw, rate, 100 * contact / total, total
    printf "max compression at t = %.3f s: (E - E0)/E0 = %+.2f %%\n", t_c, 100 * e_c
    printf "end, t = %.3f s: (E - E0)/E0 = %+.2f %%\n", t_end, 100 * e_end
  }' FS=, collision/statistics.csv
