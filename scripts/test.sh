#!/usr/bin/env bash
# Build gmpm and run the whole test suite with ctest (2 jobs).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/build.sh"
build="${GMPM_BUILD_DIR:-$top/build}"
# Open MPI refuses root without these (CI runs as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
cmake --build "$build" --target test_executables -- -j"${GMPM_JOBS:-2}"
cd "$build"
ctest -j"${GMPM_JOBS:-2}" --output-on-failure "$@"
