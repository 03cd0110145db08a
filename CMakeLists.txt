cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED
  HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

# ccache with paths taken relative to the source tree (base_dir) and the
# working directory left out of the hash (hash_dir), so that a second clone
# of the project (CI's) reuses the objects compiled in the first.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER
    ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
    CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
endif()

project(gmpm CXX)

# Debian's deal.II carries its package's -g in DEAL_II_CXX_FLAGS, for
# every build type. A Release build without it makes the same code,
# compiles in 0.73 of the time and gives a library a tenth of the size;
# Debug keeps its -ggdb.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  string(REGEX REPLACE "(^| )-g( |$)" " " DEAL_II_CXX_FLAGS
    "${DEAL_II_CXX_FLAGS}")
endif()

# A memory-checked build: cmake -DGMPM_SANITIZE=ON (AddressSanitizer and
# UndefinedBehaviorSanitizer on gmpm's code, the executable and the tests).
option(GMPM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(GMPM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

foreach(_feature MPI P4EST TRILINOS HDF5)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "gmpm needs deal.II configured with ${_feature}.")
  endif()
endforeach()

# One library that the executable and every test link to.
file(GLOB_RECURSE GMPM_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/source/*/*.cc)
file(GLOB_RECURSE GMPM_HEADERS CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/include/gmpm/*.h)
add_library(gmpm_lib SHARED ${GMPM_SOURCES} ${GMPM_HEADERS})
set_target_properties(gmpm_lib PROPERTIES OUTPUT_NAME gmpm)
target_include_directories(gmpm_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
deal_ii_setup_target(gmpm_lib)

add_executable(gmpm ${PROJECT_SOURCE_DIR}/source/main.cc)
target_link_libraries(gmpm gmpm_lib)
deal_ii_setup_target(gmpm)

enable_testing()
add_subdirectory(tests)
