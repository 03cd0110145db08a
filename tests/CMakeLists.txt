# gmpm's tests, numbered as deal.II's are:
#   NAME.cc with NAME.output [NAME.mpirun=2.output]  a compiled test, which
#       writes the file 'output' (tests.h);
#   applications/NAME.prm with NAME.output [...]      an application test: a
#       gmpm run, reduced to 'output' by reduce.py ('#@' lines of the .prm);
#   a few Python-driven tests at the end of this file.
# run_test.py runs a test in build/tests/NAME[.mpirun=N].BUILD and compares
# 'output' by numdiff with deal.II's tolerances. The tests' programs and
# gmpm are built by the first test, tests/build (a fixture every test
# requires), so that 'ctest -R NAME' rebuilds what changed.
#
# Tiers (ctest labels; scripts/test.sh TIER): every test is 'fast' (under
# 20 s here) or 'slow', declared in the test itself by a line
# '//@ label slow' (.cc) or '#@ label slow' (.prm); 'debug' in that line
# also runs it in the Debug build of scripts/test.sh; the .mpirun=N
# variants are labelled 'mpi', the Python-driven tests 'python'.

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Debian's python3 (another python3 first on the PATH, e.g. pyenv's, may
# lack numpy, which the Python-driven tests need; run_test.py needs only
# the standard library).
find_program(GMPM_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GMPM_DEBIAN_PYTHON3)
  set(GMPM_DEBIAN_PYTHON3 ${Python3_EXECUTABLE})
endif()
find_program(NUMDIFF_EXECUTABLE numdiff)
if(NOT NUMDIFF_EXECUTABLE)
  message(FATAL_ERROR "The tests need numdiff (scripts/install_dependencies.sh).")
endif()
string(TOLOWER ${CMAKE_BUILD_TYPE} GMPM_BUILD)
set(GMPM_RUN_TEST ${GMPM_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_test.py
  --numdiff ${NUMDIFF_EXECUTABLE} --mpiexec ${DEAL_II_MPIEXEC})

add_custom_target(test_executables)
add_dependencies(test_executables gmpm)
add_test(NAME tests/build
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target test_executables)
set_tests_properties(tests/build PROPERTIES FIXTURES_SETUP test_executables)

# The labels of test NAME (and its variants) from the lines of FILE that
# start with MARKER.
function(gmpm_test_labels _name _file _marker)
  file(STRINGS ${_file} _lines REGEX "^${_marker} ")
  set(_labels)
  foreach(_line ${_lines})
    string(REPLACE "${_marker} " "" _line "${_line}")
    separate_arguments(_words UNIX_COMMAND "${_line}")
    list(APPEND _labels ${_words})
  endforeach()
  foreach(_label ${_labels})
    if(NOT _label MATCHES "^(slow|debug)$")
      message(FATAL_ERROR "${_file}: unknown test label '${_label}' "
                          "(expected slow or debug)")
    endif()
  endforeach()
  if(NOT "slow" IN_LIST _labels)
    list(APPEND _labels fast)
  endif()
  set(GMPM_TEST_LABELS ${_labels} PARENT_SCOPE)
endfunction()

# One ctest test per comparison file NAME[.mpirun=N].output in DIRECTORY:
# run_test.py with COMMAND (the program or gmpm and the .prm) and LABELS.
function(gmpm_add_test_variants _directory _name _labels)
  file(GLOB _outputs ${_directory}/${_name}.output
                     ${_directory}/${_name}.mpirun=*.output)
  if(NOT _outputs)
    # run_test.py fails on the missing comparison file.
    set(_outputs ${_directory}/${_name}.output)
  endif()
  foreach(_output ${_outputs})
    get_filename_component(_file ${_output} NAME)
    set(_test tests/${_name})
    set(_ranks 0)
    set(_slots 1)
    set(_variant_labels ${_labels})
    if(_file MATCHES "\\.mpirun=([0-9]+)\\.output$")
      set(_ranks ${CMAKE_MATCH_1})
      set(_slots ${_ranks})
      string(APPEND _test .mpirun=${_ranks})
      list(APPEND _variant_labels mpi)
    elseif(NOT _file STREQUAL "${_name}.output")
      message(FATAL_ERROR "${_output}: expected ${_name}[.mpirun=N].output")
    endif()
    string(REPLACE "tests/" "${CMAKE_CURRENT_BINARY_DIR}/" _dir
      ${_test}.${GMPM_BUILD})
    add_test(NAME ${_test}.${GMPM_BUILD}
      COMMAND ${GMPM_RUN_TEST} ${ARGN} --expected ${_output}
              --directory ${_dir} --ranks ${_ranks})
    # An MPI variant takes as many of ctest's job slots as it has ranks,
    # so that ctest -j2 does not put a third process on two cores.
    set_tests_properties(${_test}.${GMPM_BUILD} PROPERTIES
      LABELS "${_variant_labels}" FIXTURES_REQUIRED test_executables
      TIMEOUT 1500 PROCESSORS ${_slots})
  endforeach()
endfunction()

# Compiled tests: NAME.cc linked to gmpm's library. Nothing of the clone's
# path is compiled in (run_test.py gives the source directory in
# GMPM_SOURCE_DIR), so that ccache shares the objects between clones.
file(GLOB _test_sources ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(_source ${_test_sources})
  get_filename_component(_name ${_source} NAME_WE)
  set(_target tests.${_name}.${GMPM_BUILD})
  add_executable(${_target} EXCLUDE_FROM_ALL ${_source})
  set_target_properties(${_target} PROPERTIES OUTPUT_NAME ${_name}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bin)
  target_include_directories(${_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${_target} gmpm_lib)
  deal_ii_setup_target(${_target})
  add_dependencies(test_executables ${_target})
  gmpm_test_labels(${_name} ${_source} "//@ label")
  gmpm_add_test_variants(${CMAKE_CURRENT_SOURCE_DIR} ${_name}
    "${GMPM_TEST_LABELS}" --program $<TARGET_FILE:${_target}>
    --normalize ${DEAL_II_PATH}/${DEAL_II_SHARE_RELDIR}/scripts/normalize.pl)
endforeach()

# Application tests: applications/NAME.prm run by gmpm.
file(GLOB _test_prms ${CMAKE_CURRENT_SOURCE_DIR}/applications/*.prm)
foreach(_prm ${_test_prms})
  get_filename_component(_name ${_prm} NAME_WE)
  gmpm_test_labels(${_name} ${_prm} "#@ label")
  gmpm_add_test_variants(${CMAKE_CURRENT_SOURCE_DIR}/applications ${_name}
    "${GMPM_TEST_LABELS}" --gmpm $<TARGET_FILE:gmpm> --prm ${_prm})
endforeach()

# The bad-input corpus (issue 14): mutants of every scene in prm/ must be
# refused with a message or run; none may crash, hang, exit without a
# message or write nan or inf (tests/mutants_01.py).
add_test(NAME tests/mutants_01
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutants_01.py
          $<TARGET_FILE:gmpm> ${PROJECT_SOURCE_DIR}/prm --per-scene 4 --jobs 1)
# It runs for minutes on one core: start it first (COST) under ctest -j.
set_tests_properties(tests/mutants_01 PROPERTIES TIMEOUT 1500 COST 10000
  LABELS "python;slow" FIXTURES_REQUIRED test_executables)

# The study driver on an analytic case (tests/study_01.py): momentum of a
# box in free flight under gravity, exact in the scheme. It needs numpy and
# matplotlib, which scripts/install_dependencies.sh installs for Debian's
# python3.
add_test(NAME tests/study_01
  COMMAND ${GMPM_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/study_01.py
          $<TARGET_FILE:gmpm>)
set_tests_properties(tests/study_01 PROPERTIES LABELS "python;fast"
  FIXTURES_REQUIRED test_executables)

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
  LABELS "python;stability;slow" FIXTURES_REQUIRED test_executables)
