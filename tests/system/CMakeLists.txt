# System tests: the real executables started by the real launcher (deploy/flam), on
# loopback or in network namespaces the tests make, watched with `flam-top --once --json`. Each test
# has its own run name, DDS domain (121-125) and run folder, so `ctest -j2` never mixes them.
# foreign_publisher is the "foreign process" of the bad-input check.
add_executable(foreign_publisher foreign_publisher.cc)
target_link_libraries(foreign_publisher PRIVATE
  flam_transport_test_support flam_process_test_support CLI11::CLI11)
set_target_properties(foreign_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
flam_warnings(foreign_publisher)
flam_sanitizer_defaults(foreign_publisher)

add_library(flam_system_test_support STATIC system_run.cc)
target_include_directories(flam_system_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flam_system_test_support PUBLIC
  flam_transport_test_support flam_process_test_support nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(flam_system_test_support PRIVATE FLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flam_warnings(flam_system_test_support)

# What the tests start: every process, the monitor and the foreign publisher.
set(FLAM_SYSTEM_TEST_EXES flam-actor flam-learner flam-reward flam-top flam-security
  foreign_publisher)

flam_test(system_unit_tests
  SOURCES
    launcher_test.cc
    profiles_test.cc
    systemd_units_test.cc
  DEPS flam_system_test_support fastrtps CycloneDDS::ddsc
  LABELS system
  TIMEOUT 120)
add_dependencies(system_unit_tests ${FLAM_SYSTEM_TEST_EXES})

flam_test(system_tests
  SOURCES
    end_to_end_test.cc
    fault_test.cc
    secure_run_test.cc
    two_hosts_test.cc
  DEPS flam_system_test_support flam_checkpoint_store flam_common
  LABELS system
  TIMEOUT 400)
add_dependencies(system_tests ${FLAM_SYSTEM_TEST_EXES})
