# idl/: the wire types generated from flam.idl, and the transport library over Fast DDS or Cyclone DDS.
#
# Both code generators run at build time into the build tree (never committed):
#   <build>/idl/fastdds/  fastddsgen: the C++ message classes (flam::msg::...) and their PubSubTypes
#   <build>/idl/cyclone/  idlc: the C structs and topic descriptors (flam_msg_...)
# No type objects are generated (fastddsgen without -typeobject): Cyclone rejects Fast DDS 2.9's
# TypeInformation (docs/transport.md §8).

set(FLAM_IDL ${CMAKE_CURRENT_SOURCE_DIR}/flam.idl)
set(FLAM_IDL_FASTDDS_DIR ${PROJECT_BINARY_DIR}/idl/fastdds)
set(FLAM_IDL_CYCLONE_DIR ${PROJECT_BINARY_DIR}/idl/cyclone)

set(FLAM_IDL_FASTDDS_OUTPUTS
  ${FLAM_IDL_FASTDDS_DIR}/flam.h
  ${FLAM_IDL_FASTDDS_DIR}/flam.cxx
  ${FLAM_IDL_FASTDDS_DIR}/flamPubSubTypes.h
  ${FLAM_IDL_FASTDDS_DIR}/flamPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${FLAM_IDL_FASTDDS_OUTPUTS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FLAM_IDL_FASTDDS_DIR}
  COMMAND ${FLAM_FASTDDSGEN} -replace -d ${FLAM_IDL_FASTDDS_DIR} ${FLAM_IDL}
  DEPENDS ${FLAM_IDL}
  COMMENT "fastddsgen: generating the Fast DDS C++ types from idl/flam.idl"
  VERBATIM)

set(FLAM_IDL_CYCLONE_OUTPUTS ${FLAM_IDL_CYCLONE_DIR}/flam.h ${FLAM_IDL_CYCLONE_DIR}/flam.c)
add_custom_command(
  OUTPUT ${FLAM_IDL_CYCLONE_OUTPUTS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FLAM_IDL_CYCLONE_DIR}
  COMMAND ${FLAM_IDLC} -o ${FLAM_IDL_CYCLONE_DIR} ${FLAM_IDL}
  DEPENDS ${FLAM_IDL}
  COMMENT "idlc: generating the Cyclone DDS C types from idl/flam.idl"
  VERBATIM)

# Generated code is not ours to warn about.
set_source_files_properties(
  ${FLAM_IDL_FASTDDS_DIR}/flam.cxx ${FLAM_IDL_FASTDDS_DIR}/flamPubSubTypes.cxx
  ${FLAM_IDL_CYCLONE_DIR}/flam.c
  PROPERTIES GENERATED TRUE COMPILE_OPTIONS "-w")

# flam_msgs: the message classes every component uses (idl/messages.h). Needs only Fast CDR, so a
# component library can link it without pulling in a DDS stack.
flam_library(flam_msgs
  SOURCES
    ${FLAM_IDL_FASTDDS_DIR}/flam.h
    ${FLAM_IDL_FASTDDS_DIR}/flam.cxx
  DEPS
    fastcdr
)

# flam_transport: typed writers/readers over either vendor, chosen at run time. Executables link it.
flam_library(flam_transport
  SOURCES
    transport/transport.cc
    transport/topics.cc
    transport/validation.cc
    transport/security.cc
    transport/host_network.cc
    transport/fastdds/participant_qos.cc
    transport/fastdds/fastdds_backend.cc
    transport/cyclone/config_xml.cc
    transport/cyclone/convert.cc
    transport/cyclone/cyclone_backend.cc
    ${FLAM_IDL_FASTDDS_DIR}/flamPubSubTypes.h
    ${FLAM_IDL_FASTDDS_DIR}/flamPubSubTypes.cxx
    ${FLAM_IDL_CYCLONE_DIR}/flam.h
    ${FLAM_IDL_CYCLONE_DIR}/flam.c
  DEPS
    flam_msgs flam_common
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
set_property(SOURCE transport/cyclone/cyclone_backend.cc APPEND PROPERTY COMPILE_DEFINITIONS
  FLAM_CYCLONE_SECURITY_DIR="${FLAM_CYCLONE_SECURITY_DIR}")

# flam_status: the ProcessStatus publisher every process runs (idl/status/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/status/CMakeLists.txt)
  add_subdirectory(status)
endif()
