# replay/: rcrs-replay, a game (the kernel's truth and the team's decisions) as one self-contained web page.
# Knows the log formats and the page; links the protocol (entities, URNs, command decoding) and the project's
# GML reader, never the agent behaviour.

find_package(LibArchive REQUIRED)

# The kernel's log schema (kernel_log.proto, which imports the protocol's rcrs.proto), compiled by protoc;
# private to this library.
set(_log_proto_out ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${_log_proto_out})
add_custom_command(
  OUTPUT ${_log_proto_out}/kernel_log.pb.cc ${_log_proto_out}/kernel_log.pb.h
  COMMAND protobuf::protoc --cpp_out=${_log_proto_out} -I ${CMAKE_CURRENT_SOURCE_DIR}
          -I ${RCRS_PROTOCOL_PROTO_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/kernel_log.proto
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernel_log.proto ${RCRS_PROTOCOL_PROTO_DIR}/rcrs.proto protobuf::protoc
  COMMENT "protoc kernel_log.proto"
  VERBATIM)
set_source_files_properties(${_log_proto_out}/kernel_log.pb.cc PROPERTIES COMPILE_OPTIONS "-w")

# The page's script and style, embedded as string literals.
add_custom_command(
  OUTPUT ${_log_proto_out}/replay/page_assets.h
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${_log_proto_out}/replay/page_assets.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS page.html page.css page.js embed_assets.cmake
  COMMENT "embed replay page assets"
  VERBATIM)

# Maps come from rcrs_map (the GML reader; no agent behaviour comes along).
set(_map_sources)
set(_map_link rcrs::rcrs_map)

rcrs_add_library(replay
  SOURCES
    decisions_reader.cpp
    kernel_log_reader.cpp
    map_areas.cpp
    mini_record_reader.cpp
    page_writer.cpp
    truth_tracker.cpp
    ${_map_sources}
    ${_log_proto_out}/kernel_log.pb.cc
    ${_log_proto_out}/replay/page_assets.h
  PUBLIC_LINKS
    rcrs::rcrs_protocol spdlog::spdlog
  PRIVATE_LINKS
    ${_map_link} rcrs::rcrs_protocol_wire protobuf::libprotobuf LibArchive::LibArchive nlohmann_json::nlohmann_json)
target_include_directories(replay SYSTEM PRIVATE ${_log_proto_out})

add_executable(rcrs-replay replay_main.cpp)
target_link_libraries(rcrs-replay PRIVATE rcrs::replay rcrs::compile_options CLI11::CLI11)
