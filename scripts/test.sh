#!/usr/bin/env bash
# Build gmpm and run a tier of the test suite with ctest (2 jobs):
#
#   scripts/test.sh [TIER] [CTEST ARGUMENTS]
#
#   all     (default; what CI runs) every test in the Release build, then
#           the tier 'debug'
#   fast    the tests under 20 s each (ctest label fast)
#   slow    the others
#   mpi     the .mpirun=2 variants
#   python  the Python-driven tests (mutants, stability, study)
#   debug   the tests labelled debug, in a Debug build (build-debug/), whose
#           deal.II index checks catch out-of-bounds accesses that Release
#           hides (GMPM_DEBUG_TESTS=0 leaves it out of 'all')
#
# Only the compiled tests of the tier are built. Further arguments go to
# ctest (e.g. -R NAME).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
tier=all
case "${1:-}" in
  all | fast | slow | mpi | python | debug) tier="$1"; shift ;;
  -* | "") ;;
  *) echo "scripts/test.sh: unknown tier '$1' (all, fast, slow, mpi, python, debug)" >&2
     exit 2 ;;
esac
jobs="${GMPM_JOBS:-2}"
# Open MPI refuses root without these (CI runs as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1

"$top/scripts/install_dependencies.sh"
source "$top/scripts/configure.sh"

# run_tier BUILD_DIRECTORY LABEL [CTEST ARGUMENTS]: build gmpm and the
# compiled tests labelled LABEL (every test for 'all'), then run those tests.
run_tier() {
  local dir="$1" label="$2" select=()
  shift 2
  [ "$label" = all ] || select=(-L "^$label\$")
  local targets=(gmpm) name suffix
  suffix="$(echo "$build_type" | tr '[:upper:]' '[:lower:]')"
  while read -r name; do
    name="${name#tests/}"
    name="${name%.*}"
    name="${name%.mpirun=*}"
    [ -f "$top/tests/$name.cc" ] && targets+=("tests.$name.$suffix")
  done < <(cd "$dir" && ctest -N "${select[@]}" "$@" | sed -n 's/^ *Test *#[0-9]*: //p' | sort -u)
  cmake --build "$dir" --parallel "$jobs" --target $(printf '%s\n' "${targets[@]}" | sort -u)
  (cd "$dir" && ctest -j"$jobs" --output-on-failure -FS test_executables \
    "${select[@]}" "$@")
}

if [ "$tier" != debug ]; then
  build="${GMPM_BUILD_DIR:-$top/build}"
  build_type=Release
  configure "$build" Release
  run_tier "$build" "$tier" "$@"
fi
if [ "$tier" = debug ] || { [ "$tier" = all ] && [ "${GMPM_DEBUG_TESTS:-1}" != 0 ]; }; then
  debug="${GMPM_DEBUG_BUILD_DIR:-$top/build-debug}"
  build_type=Debug
  configure "$debug" Debug
  run_tier "$debug" debug "$@"
fi
