# Transport tests. The multi-process ones start transport_peer (the writing side) so that samples
# cross loopback even between two participants of the same vendor; everything stays on 127.0.0.1.
add_library(flam_transport_test_support STATIC test_samples.cc)
target_include_directories(flam_transport_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flam_transport_test_support PUBLIC flam_transport)
flam_warnings(flam_transport_test_support)

add_executable(transport_peer transport_peer.cc)
target_link_libraries(transport_peer PRIVATE flam_transport_test_support CLI11::CLI11)
set_target_properties(transport_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
flam_warnings(transport_peer)
flam_sanitizer_defaults(transport_peer)

flam_test(transport_unit_tests
  SOURCES
    validation_test.cc
    topics_test.cc
    security_test.cc
    host_network_test.cc
    fastdds/participant_qos_test.cc
    fastdds/thread_id_cache_test.cc
    fastdds/send_timeout_shortcut_test.cc
    fastdds/flow_controller_backoff_test.cc
    cyclone/config_xml_test.cc
    cyclone/convert_test.cc
  DEPS flam_transport_test_support fastrtps CycloneDDS::ddsc
  LABELS unit)

flam_test(transport_tests
  SOURCES transport_test.cc
  DEPS flam_transport_test_support
  LABELS dds
  TIMEOUT 600)
target_compile_definitions(transport_tests PRIVATE
  FLAM_TRANSPORT_PEER="$<TARGET_FILE:transport_peer>")
add_dependencies(transport_tests transport_peer)

# DDS-Security (docs/security.md): the PKI is made by the launcher's script with openssl.
flam_test(transport_secure_tests
  SOURCES secure_transport_test.cc
  DEPS flam_transport_test_support
  LABELS dds
  TIMEOUT 600)
target_compile_definitions(transport_secure_tests PRIVATE
  FLAM_TRANSPORT_PEER="$<TARGET_FILE:transport_peer>"
  FLAM_SECURITY_TOOL="$<TARGET_FILE:flam-security>"
  FLAM_PKI_SCRIPT="${PROJECT_SOURCE_DIR}/deploy/security/pki.sh")
add_dependencies(transport_secure_tests transport_peer flam-security)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/status/CMakeLists.txt)
  add_subdirectory(status)
endif()
