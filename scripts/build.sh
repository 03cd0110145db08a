#!/usr/bin/env bash
# Configure and build gmpm (Release) in build/ (or $GMPM_BUILD_DIR).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
build="${GMPM_BUILD_DIR:-$top/build}"
"$top/scripts/install_dependencies.sh"
mkdir -p "$build"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$build/cmake.log" \
  || { cat "$build/cmake.log"; exit 1; }
cmake --build "$build" --target gmpm -- -j"${GMPM_JOBS:-2}"
