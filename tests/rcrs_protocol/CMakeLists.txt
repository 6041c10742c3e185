# Tests, benchmark and fuzzer of rcrs_protocol/.
if(RCRS_BUILD_TESTS)
  rcrs_add_test(rcrs_protocol_tests
    SOURCES
      urn_test.cpp
      entity_test.cpp
      config_test.cpp
      messages_test.cpp
      frame_decoder_test.cpp
      captures_test.cpp
      link_test.cpp
      loopback_test.cpp
      kernel_limits_test.cpp
      framed_socket_test.cpp
      shared_connection_test.cpp
    LINKS rcrs::rcrs_protocol)
  # Lowers RLIMIT_NOFILE in a forked child: its own executable, so no other test shares the process.
  rcrs_add_test(rcrs_protocol_fd_limit_tests
    SOURCES fd_limit_test.cpp
    LINKS rcrs::rcrs_protocol)
  if(RCRS_ENABLE_SANITIZERS)
    target_compile_definitions(rcrs_protocol_fd_limit_tests PRIVATE RCRS_SANITIZED=1)
  endif()
endif()

if(RCRS_BUILD_BENCHMARKS)
  rcrs_add_benchmark(bench_rcrs_protocol
    SOURCES bench_rcrs_protocol.cpp
    LINKS rcrs::rcrs_protocol)
endif()

# libFuzzer target over the frame and message decoders (clang only): run by scripts/test from build-fuzz.
if(RCRS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RCRS_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_executable(rcrs_protocol_fuzz ${PROJECT_SOURCE_DIR}/tests/fuzz/rcrs_protocol_fuzz.cpp)
  target_link_libraries(rcrs_protocol_fuzz PRIVATE rcrs::rcrs_protocol rcrs::compile_options)
  target_compile_options(rcrs_protocol_fuzz PRIVATE -fsanitize=fuzzer,address)
  target_link_options(rcrs_protocol_fuzz PRIVATE -fsanitize=fuzzer,address)
endif()
