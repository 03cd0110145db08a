# deal.II-style tests: name_NN.cc or name_NN.prm with name_NN[.mpirun=N].output
set(TEST_LIBRARIES gmpm_lib)
set(TEST_TARGET gmpm)
include_directories(${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
deal_ii_pickup_tests()

# Build every test executable up front (scripts/test.sh does), so that
# variants of one test (serial and mpirun=2) running at the same time under
# ctest -j do not both try to link the same executable.
add_custom_target(test_executables)
file(GLOB _test_sources ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(_source ${_test_sources})
  get_filename_component(_name ${_source} NAME_WE)
  string(TOLOWER ${CMAKE_BUILD_TYPE} _build)
  if(TARGET tests.${_name}.${_build})
    add_dependencies(test_executables tests.${_name}.${_build})
  endif()
endforeach()

# deal.II's run_test.cmake deletes a test's guard file (interrupt_guard.cc)
# on its first run after a build, which makes that run rebuild the test
# executable. The serial and mpirun=2 variants of a test share the
# executable, so they must not run at the same time.
file(GLOB _test_inputs ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
                       ${CMAKE_CURRENT_SOURCE_DIR}/*.prm)
foreach(_input ${_test_inputs})
  get_filename_component(_name ${_input} NAME_WE)
  string(TOLOWER ${CMAKE_BUILD_TYPE} _build)
  foreach(_variant tests/${_name}.${_build} tests/${_name}.mpirun=2.${_build})
    if(TEST ${_variant})
      set_tests_properties(${_variant} PROPERTIES RESOURCE_LOCK ${_name})
    endif()
  endforeach()
endforeach()

# The bad-input corpus (issue 14): mutants of every scene in prm/ must be
# refused with a message or run; none may crash, hang, exit without a
# message or write nan or inf (tests/mutants_01.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME tests/mutants_01
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutants_01.py
          $<TARGET_FILE:gmpm> ${PROJECT_SOURCE_DIR}/prm --per-scene 4 --jobs 1)
# It runs for minutes on one core: start it first (COST) under ctest -j.
set_tests_properties(tests/mutants_01 PROPERTIES TIMEOUT 1500 COST 10000)

# The study driver on an analytic case (tests/study_01.py): momentum of a
# box in free flight under gravity, exact in the scheme. It needs numpy and
# matplotlib, which scripts/install_dependencies.sh installs for Debian's
# python3 (another python3 first on the PATH, e.g. pyenv's, may lack them).
find_program(GMPM_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GMPM_DEBIAN_PYTHON3)
  set(GMPM_DEBIAN_PYTHON3 ${Python3_EXECUTABLE})
endif()
add_test(NAME tests/study_01
  COMMAND ${GMPM_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/study_01.py
          $<TARGET_FILE:gmpm>)

# Stability at the extremes (tests/stability_01.py): dt up to 100 dt_exp,
# 1-4 points per cell, a 1000x stiffness contrast, an impact at 0.9 of the
# wave speed, points on cell faces, a periodic crossing; 2D (stability_01)
# and 3D (stability_02). Every case holds or stops with a clear message.
add_test(NAME tests/stability_01
  COMMAND ${GMPM_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/stability_01.py
          $<TARGET_FILE:gmpm> --dim 2)
add_test(NAME tests/stability_02
  COMMAND ${GMPM_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/stability_01.py
          $<TARGET_FILE:gmpm> --dim 3)
set_tests_properties(tests/stability_01 tests/stability_02 PROPERTIES
  LABELS stability)
