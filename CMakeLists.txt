cmake_minimum_required(VERSION 3.25)
project(flam_dds VERSION 0.1.0 LANGUAGES C CXX)

# Components can be switched off so that, e.g., the learner and its benchmark build on a GPU machine
# that has a CUDA libtorch but no Debian DDS or MuJoCo packages.
option(FLAM_WITH_DDS "Build the DDS transport and every process that talks DDS" ON)
option(FLAM_WITH_SIM "Build the MuJoCo simulation library (actors/)" ON)
option(FLAM_WITH_TORCH "Build the libtorch components (learner/, reward_service/)" ON)
option(FLAM_BUILD_TESTS "Build the tests under tests/" ON)
option(FLAM_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(FLAM_METRICS_HTTP "Serve --metrics-port over HTTP with cpp-httplib (OFF: the flag is refused)"
       ON)
option(FLAM_WERROR "Treat compiler warnings as errors" OFF)
option(FLAM_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FLAM_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; implies FLAM_SANITIZE)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FlamSanitizers)
include(FlamDependencies)
include(FlamTargets)

# Data files (models, scenes, the default motion prior) are found at run time next to the sources of
# the build that made the executable, or under $FLAM_DATA_DIR (see common/data_path.h).
set(FLAM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

if(FLAM_BUILD_TESTS OR FLAM_FUZZ)
  enable_testing()
endif()

add_subdirectory(common)
add_subdirectory(tasks)
if(FLAM_WITH_DDS)
  add_subdirectory(idl)
  add_subdirectory(transport)
  add_subdirectory(deploy)
endif()
if(FLAM_WITH_SIM)
  add_subdirectory(actors)
  add_subdirectory(render)
endif()
if(FLAM_WITH_TORCH)
  add_subdirectory(learner)
  add_subdirectory(reward_service)
endif()
# Benchmarks before tests: tests/bench tests the benchmarks' analysis code.
if(FLAM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FLAM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FLAM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
