include(GoogleTest)
if(RCRS_BUILD_TESTS OR RCRS_BUILD_BENCHMARKS)
  find_package(GTest REQUIRED)
endif()
if(RCRS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Reusable fakes and helpers for every test folder.
add_library(rcrs_test_support INTERFACE)
add_library(rcrs::test_support ALIAS rcrs_test_support)
target_include_directories(rcrs_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(rcrs_test_support INTERFACE
  RCRS_SHARED_DIR="${RCRS_SHARED_DIR}" RCRS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# rcrs_add_test(<name> SOURCES ... LINKS ... [LABELS ...]): one gtest executable, discovered test by test.
function(rcrs_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} rcrs::test_support rcrs::compile_options GTest::gmock GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# rcrs_add_benchmark(<name> SOURCES ... LINKS ...): a Google Benchmark executable (not run by ctest).
function(rcrs_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} rcrs::test_support rcrs::compile_options benchmark::benchmark)
endfunction()

if(RCRS_BUILD_TESTS OR RCRS_BUILD_BENCHMARKS)
  foreach(folder IN LISTS RCRS_LIBRARY_FOLDERS)  # one test folder per library folder
    add_subdirectory(${folder})
  endforeach()
  add_subdirectory(integration)
  add_subdirectory(real_kernel)
  add_subdirectory(scripts)  # after real_kernel, which finds RCRS_PYTHON3
elseif(RCRS_BUILD_FUZZERS)
  # A fuzz-only build (clang, no GoogleTest): only the protocol folder has fuzz targets.
  add_subdirectory(rcrs_protocol)
endif()
