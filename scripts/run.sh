#!/usr/bin/env bash
# Build gmpm if needed and run a scene: scripts/run.sh [scene.prm] [ranks]
# (default prm/rebounding_grain_implicit.prm, the grain of Table III with
# the implicit theta scheme, on 1 rank). Output goes to output/<scene>/
# relative to the repository root; the run ends by stating its energy
# error and what the energy ledger attributes it to.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/build.sh"
scene="${1:-$top/prm/rebounding_grain_implicit.prm}"
ranks="${2:-1}"
scene="$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")"
cd "$top"
if [ "$ranks" -gt 1 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  mpirun --oversubscribe -np "$ranks" "${GMPM_BUILD_DIR:-$top/build}/gmpm" "$scene"
else
  "${GMPM_BUILD_DIR:-$top/build}/gmpm" "$scene"
fi
