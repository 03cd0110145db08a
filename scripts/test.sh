#!/usr/bin/env bash
# Build gmpm and run the whole test suite with ctest (2 jobs), then the fast
# tests again in a Debug build, whose deal.II index checks catch
# out-of-bounds accesses that Release hides (GMPM_DEBUG_TESTS=0 skips it).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/build.sh"
build="${GMPM_BUILD_DIR:-$top/build}"
jobs="${GMPM_JOBS:-2}"
# Open MPI refuses root without these (CI runs as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
cmake --build "$build" --target test_executables -- -j"$jobs"
(cd "$build" && ctest -j"$jobs" --output-on-failure "$@")

[ "${GMPM_DEBUG_TESTS:-1}" = 0 ] && exit 0
# Tests that take under a minute in Debug and cover every module.
debug_tests=(shape_functions_01 transfer_01 footprint_01 theta_residual_01
  theta_residual_02
  multigrid_01 multigrid_02 periodic_01 output_errors_01 nonfinite_01
  bad_input_02
  stress_diagnostics_01 stress_diagnostics_02 explicit_ledger_01 free_flight_01
  contact_01 volume_weighting_01
  implicit_options_01 implicit_momentum_01 bonded_bar_01
  shear_cell_01 plasticity_01 output_format_01 energy_attribution_01
  unused_material_01 implicit_rebuild_01 coarse_particles_01 coarse_particles_02
  gimp_shape_01 gimp_operators_01 implicit_contact_02 implicit_probed_jacobian_01
  implicit_multigrid_04 driven_grain_01)
debug="${GMPM_DEBUG_BUILD_DIR:-$top/build-debug}"
mkdir -p "$debug"
cmake -S "$top" -B "$debug" -DCMAKE_BUILD_TYPE=Debug > "$debug/cmake.log" \
  || { cat "$debug/cmake.log"; exit 1; }
targets=(gmpm)
for t in "${debug_tests[@]}"; do
  [ -f "$top/tests/$t.cc" ] && targets+=("tests.$t.debug")
done
cmake --build "$debug" --target "${targets[@]}" -- -j"$jobs"
pattern="^tests/($(IFS='|'; echo "${debug_tests[*]}"))\\.(mpirun=2\\.)?debug\$"
(cd "$debug" && ctest -j"$jobs" --output-on-failure -R "$pattern")
