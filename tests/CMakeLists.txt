# deal.II-style tests: name_NN.cc or name_NN.prm with name_NN[.mpirun=N].output
set(TEST_LIBRARIES gmpm_lib)
set(TEST_TARGET gmpm)
include_directories(${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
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
