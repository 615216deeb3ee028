# Project-wide target helpers: warnings, include root, test registration.

# flam_warnings(<target>): the warning set every project target compiles with.
function(flam_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  if(FLAM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# flam_library(<name> SOURCES ... [DEPS ...]): a component library; includes are from the repo root
# ("common/log.h", "actors/sim/env.h").
function(flam_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  flam_warnings(${name})
endfunction()

# flam_executable(<name> SOURCES ... [DEPS ...]): a thin main; the binary lands in <build>/bin.
function(flam_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  flam_warnings(${name})
  flam_sanitizer_defaults(${name})
endfunction()

# flam_test(<name> SOURCES ... [DEPS ...] [LABELS ...] [TIMEOUT s]): one gtest binary, registered
# with ctest test by test. Tests run from the build dir with FLAM_BIN_DIR and FLAM_SHARED_DIR set.
function(flam_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  flam_warnings(${name})
  flam_sanitizer_defaults(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # A sanitized build's runtime options are linked in (cmake/sanitizer_options.cc), not set here.
  set(env "FLAM_BIN_DIR=${PROJECT_BINARY_DIR}/bin;FLAM_SHARED_DIR=${FLAM_SHARED_DIR}")
  include(GoogleTest)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}" ENVIRONMENT "${env}")
endfunction()
