# libFuzzer harnesses under ASan + UBSan for what a run reads from outside: every wire type (through
# the deserialization and validation every reader uses), run files, BVH and ASF/AMC mocap, the
# motion prior's model file, replay-buffer files and checkpoint manifests. Only with FLAM_FUZZ
# (clang; cmake/FlamSanitizers.cmake shows the configure line). The readers under test are plain
# C++ and compile into the harnesses from their sources, so that a fuzz build needs neither libtorch
# nor MuJoCo.
#
# ctest -L fuzz runs each fuzzer for FLAM_FUZZ_SECONDS from the committed seed corpus (corpus/<name>,
# made by make_seeds); inputs it finds go to <build>/tests/fuzz/corpus/<name>, crashes to
# <build>/tests/fuzz/artifacts/.
set(FLAM_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzzer runs under ctest -L fuzz")
set(FLAM_FUZZ_RSS_MB 2048 CACHE STRING "memory limit of each fuzzer (libFuzzer -rss_limit_mb)")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/artifacts)

function(flam_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${name}.cc ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  flam_warnings(${name})
  flam_sanitizer_defaults(${name})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  add_test(NAME fuzz.${name}
    COMMAND ${name} -max_total_time=${FLAM_FUZZ_SECONDS} -rss_limit_mb=${FLAM_FUZZ_RSS_MB}
            -timeout=10 -print_final_stats=1
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
            ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  math(EXPR timeout "${FLAM_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endfunction()

set(src ${PROJECT_SOURCE_DIR})
flam_fuzzer(wire_fuzzer DEPS flam_transport)
flam_fuzzer(mocap_fuzzer
  SOURCES ${src}/reward_service/motion/bvh.cc ${src}/reward_service/motion/asf_amc.cc
          ${src}/reward_service/skeleton/rotation.cc
  DEPS flam_common)
flam_fuzzer(model_file_fuzzer
  SOURCES ${src}/reward_service/prior/model_file.cc ${src}/reward_service/skeleton/skeleton.cc
          ${src}/reward_service/skeleton/rotation.cc
  DEPS flam_common nlohmann_json::nlohmann_json)
flam_fuzzer(replay_fuzzer SOURCES ${src}/learner/tdmpc2/replay_buffer.cc DEPS flam_common)
flam_fuzzer(checkpoint_fuzzer SOURCES ${src}/learner/service/checkpoint_store.cc DEPS flam_common)
flam_fuzzer(run_file_fuzzer
  SOURCES ${src}/learner/service/learner_config.cc ${src}/learner/tdmpc2/config.cc
  DEPS flam_transport flam_common)

# The seed corpus maker (not a fuzzer): make_seeds DIR.
add_executable(make_seeds make_seeds.cc ${src}/tests/transport/test_samples.cc
  ${src}/reward_service/prior/model_file.cc ${src}/reward_service/skeleton/skeleton.cc
  ${src}/reward_service/skeleton/rotation.cc ${src}/learner/tdmpc2/replay_buffer.cc
  ${src}/learner/service/checkpoint_store.cc)
target_include_directories(make_seeds PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(make_seeds PRIVATE flam_transport flam_common nlohmann_json::nlohmann_json
 )
set_target_properties(make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
