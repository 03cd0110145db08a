#!/usr/bin/env bash
# Build gmpm if needed and run a scene: scripts/run.sh [scene.prm] [ranks]
# (default prm/rebounding_grain.prm on 1 rank). Output goes to
# output/<scene>/ relative to the repository root.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/build.sh"
scene="${1:-$top/prm/rebounding_grain.prm}"
ranks="${2:-1}"
scene="$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")"
cd "$top"
if [ "$ranks" -gt 1 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  mpirun --oversubscribe -np "$ranks" "${GMPM_BUILD_DIR:-$top/build}/gmpm" "$scene"
else
  "${GMPM_BUILD_DIR:-$top/build}/gmpm" "$scene"
fi
