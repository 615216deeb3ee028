# idl/: the wire types generated from flam.idl (namespace flam::msg, the IDL module, which is also the
# prefix of every DDS type name on the wire). The transport over them is in transport/.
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
# The message classes read sequence<float> without zero-filling them first (cdr_float_sequences.h):
# the specialization must precede every use in the generated code, so it is force-included.
set_property(SOURCE ${FLAM_IDL_FASTDDS_DIR}/flam.cxx APPEND PROPERTY
  COMPILE_OPTIONS -include ${CMAKE_CURRENT_SOURCE_DIR}/cdr_float_sequences.h)
set_property(SOURCE ${FLAM_IDL_FASTDDS_DIR}/flam.cxx APPEND PROPERTY
  OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cdr_float_sequences.h)

# flam_msgs: the message classes every component uses (idl/messages.h). Needs only Fast CDR, so a
# component library can link it without pulling in a DDS stack.
flam_library(flam_msgs
  SOURCES
    ${FLAM_IDL_FASTDDS_DIR}/flam.h
    ${FLAM_IDL_FASTDDS_DIR}/flam.cxx
  DEPS
    fastcdr
)

# flam_wire_types: the generated DDS type support of both vendors (Fast DDS PubSubTypes, Cyclone
# topic descriptors), linked by transport/ and its tests. A generated file's rule lives in this
# directory, so the library that compiles it does too.
flam_library(flam_wire_types
  SOURCES
    ${FLAM_IDL_FASTDDS_DIR}/flamPubSubTypes.h
    ${FLAM_IDL_FASTDDS_DIR}/flamPubSubTypes.cxx
    ${FLAM_IDL_CYCLONE_DIR}/flam.h
    ${FLAM_IDL_CYCLONE_DIR}/flam.c
  DEPS
    flam_msgs fastrtps CycloneDDS::ddsc
)
