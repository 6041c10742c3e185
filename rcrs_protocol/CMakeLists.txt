# rcrs_protocol: the wire. Knows nothing of planning (architecture.md).

# The project's own wire-compatible schema (rcrs.proto), compiled by protoc. The generated code is private to
# this library: no public header includes it. A library whose own schema imports rcrs.proto (the replay's
# kernel log) links rcrs::rcrs_protocol_wire, which gives the generated headers' directory, and passes
# RCRS_PROTOCOL_PROTO_DIR to protoc as an import path.
set(_rcrs_proto_src ${CMAKE_CURRENT_SOURCE_DIR}/rcrs.proto)
set(_rcrs_proto_out ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${_rcrs_proto_out})
add_custom_command(
  OUTPUT ${_rcrs_proto_out}/rcrs.pb.cc ${_rcrs_proto_out}/rcrs.pb.h
  COMMAND protobuf::protoc --cpp_out=${_rcrs_proto_out} -I ${CMAKE_CURRENT_SOURCE_DIR} ${_rcrs_proto_src}
  DEPENDS ${_rcrs_proto_src} protobuf::protoc
  COMMENT "protoc rcrs.proto"
  VERBATIM)
set_source_files_properties(${_rcrs_proto_out}/rcrs.pb.cc PROPERTIES COMPILE_OPTIONS "-w")

rcrs_add_library(rcrs_protocol
  SOURCES
    urn.cpp
    entity.cpp
    config.cpp
    messages.cpp
    frame_decoder.cpp
    logging.cpp
    kernel_link.cpp
    framed_socket.cpp
    connection.cpp
    shared_connection.cpp
    kernel_session.cpp
    ${_rcrs_proto_out}/rcrs.pb.cc
  PUBLIC_LINKS
    rcrs::common Boost::headers Boost::system spdlog::spdlog Threads::Threads
  PRIVATE_LINKS
    protobuf::libprotobuf)
target_include_directories(rcrs_protocol SYSTEM PRIVATE ${_rcrs_proto_out})

add_library(rcrs_protocol_wire INTERFACE)
add_library(rcrs::rcrs_protocol_wire ALIAS rcrs_protocol_wire)
target_include_directories(rcrs_protocol_wire SYSTEM INTERFACE ${_rcrs_proto_out})
target_link_libraries(rcrs_protocol_wire INTERFACE rcrs_protocol protobuf::libprotobuf)
set(RCRS_PROTOCOL_PROTO_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)

# In the fuzzing build the library is instrumented too, so libFuzzer sees coverage inside the decoders.
if(RCRS_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(rcrs_protocol PRIVATE -fsanitize=fuzzer-no-link,address)
  target_link_options(rcrs_protocol INTERFACE -fsanitize=address)  # whatever links it gets the runtime
endif()
