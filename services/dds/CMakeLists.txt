# The dds: section of every config file, DDS-Security's files checked with OpenSSL and tinyxml2.
add_library(radreg_dds_config STATIC dds_config.cpp security.cpp)
target_include_directories(radreg_dds_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radreg_dds_config PUBLIC radreg_core radreg_config CLI11::CLI11
  PRIVATE fmt::fmt OpenSSL::Crypto tinyxml2::tinyxml2)
if(NOT RADREG_WITH_DDS)
  return()
endif()

# Type support generated from idl/ at build time.
set(RADREG_IDL ${PROJECT_SOURCE_DIR}/idl/radreg.idl)
set(RADREG_GEN ${CMAKE_BINARY_DIR}/generated/idl)
set(RADREG_GEN_SOURCES ${RADREG_GEN}/radreg.cxx ${RADREG_GEN}/radregPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${RADREG_GEN_SOURCES} ${RADREG_GEN}/radreg.h ${RADREG_GEN}/radregPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RADREG_GEN}
  COMMAND ${FASTDDSGEN} -replace -d ${RADREG_GEN} ${RADREG_IDL}
  DEPENDS ${RADREG_IDL}
  COMMENT "fastddsgen idl/radreg.idl"
  VERBATIM)
# The topic list from idl/topics.txt (the table make-pki.sh reads too): one
# RADREG_TOPIC(index, IDL type, "name") per line, for participant.hpp.
set(RADREG_TOPICS_TABLE ${PROJECT_SOURCE_DIR}/idl/topics.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RADREG_TOPICS_TABLE})
file(STRINGS ${RADREG_TOPICS_TABLE} radreg_topic_lines REGEX "^radreg/")
set(radreg_topics_inc "// Made by CMake from idl/topics.txt: do not edit.\n")
set(radreg_topic_index 0)
foreach(line IN LISTS radreg_topic_lines)
  string(REGEX MATCH "^([^ ]+) +([A-Za-z]+) +([a-z,]+) +([a-z,]+)$" matched "${line}")
  if(NOT matched)
    message(FATAL_ERROR "idl/topics.txt: '${line}': want TOPIC TYPE WRITERS READERS")
  endif()
  string(APPEND radreg_topics_inc
    "RADREG_TOPIC(${radreg_topic_index}, ${CMAKE_MATCH_2}, \"${CMAKE_MATCH_1}\")\n")
  math(EXPR radreg_topic_index "${radreg_topic_index} + 1")
endforeach()
file(CONFIGURE OUTPUT ${RADREG_GEN}/radreg_topics.inc CONTENT "${radreg_topics_inc}" @ONLY)

add_library(radreg_types STATIC ${RADREG_GEN_SOURCES})
# Generated code is not ours to fix: no warnings as errors there, and its headers are system ones.
target_compile_options(radreg_types PRIVATE -w)
target_include_directories(radreg_types SYSTEM PUBLIC ${RADREG_GEN})
target_link_libraries(radreg_types PUBLIC fastrtps fastcdr)

# The adapter: participant and QoS, wire <-> engine conversions (the dds: config section is
# radreg_dds_config's).
add_library(radreg_dds STATIC
  convert.cpp
  endpoints.cpp
  fusion_convert.cpp
  wire_json.cpp
  participant.cpp
  participant_id.cpp
  qos.cpp
  reader_directory.cpp
)
target_include_directories(radreg_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radreg_dds PUBLIC radreg_core radreg_config radreg_types
  nlohmann_json::nlohmann_json
  radreg_dds_config CLI11::CLI11 PRIVATE spdlog::spdlog)
