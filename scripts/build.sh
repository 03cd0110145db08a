#!/usr/bin/env bash
# Configure and build gmpm (Release) in build/ (or $GMPM_BUILD_DIR), with
# Ninja where it is installed (a build directory keeps the generator it was
# configured with).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
build="${GMPM_BUILD_DIR:-$top/build}"
"$top/scripts/install_dependencies.sh"
source "$top/scripts/configure.sh"
configure "$build" Release
cmake --build "$build" --target gmpm --parallel "${GMPM_JOBS:-2}"
