# deal.II-style tests: name_NN.cc or name_NN.prm with name_NN[.mpirun=N].output
set(TEST_LIBRARIES gmpm_lib)
set(TEST_TARGET gmpm)
include_directories(${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
deal_ii_pickup_tests()
