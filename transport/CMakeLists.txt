# transport/: typed DDS writers and readers over Fast DDS or Cyclone DDS, their QoS, the validation of
# every received sample, security and host networking (docs/transport.md); status/ is the
# ProcessStatus publisher built on it.

# flam_transport: typed writers/readers over either vendor, chosen at run time. Executables link it.
flam_library(flam_transport
  SOURCES
    transport.cc
    topics.cc
    validation.cc
    security.cc
    host_network.cc
    fastdds/participant_qos.cc
    fastdds/fastdds_backend.cc
    fastdds/interposer.cc
    fastdds/thread_id_cache.cc
    fastdds/send_timeout_shortcut.cc
    fastdds/flow_controller_backoff.cc
    cyclone/config_xml.cc
    cyclone/convert.cc
    cyclone/cyclone_backend.cc
  DEPS
    flam_msgs flam_common
    flam_wire_types
  PRIVATE_DEPS
    fastrtps CycloneDDS::ddsc nlohmann_json::nlohmann_json
)

# Cyclone's DDS-Security plugins (Debian: libddsc0debian puts them in a folder of their own); the
# Cyclone backend names them by path when transport.security.enable is set (docs/security.md).
find_library(FLAM_CYCLONE_SECURITY_AUTH NAMES dds_security_auth PATH_SUFFIXES libddsc0debian)
set(FLAM_CYCLONE_SECURITY_DIR "")
if(FLAM_CYCLONE_SECURITY_AUTH)
  get_filename_component(FLAM_CYCLONE_SECURITY_DIR ${FLAM_CYCLONE_SECURITY_AUTH} DIRECTORY)
else()
  message(STATUS "Cyclone DDS security plugins not found: secure runs need dds=fastdds")
endif()
set_property(SOURCE cyclone/cyclone_backend.cc APPEND PROPERTY COMPILE_DEFINITIONS
  FLAM_CYCLONE_SECURITY_DIR="${FLAM_CYCLONE_SECURITY_DIR}")

# flam_status: the ProcessStatus publisher every process runs (transport/status/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/status/CMakeLists.txt)
  add_subdirectory(status)
endif()
