cmake_minimum_required(VERSION 3.25)
project(rcrs_spatap VERSION 0.1.0 LANGUAGES CXX)

# ---- options (prefixed, as every option of this project) -------------------------------------------------
option(RCRS_ENABLE_SANITIZERS "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(RCRS_BUILD_TESTS "Build the unit and integration tests" ON)
option(RCRS_BUILD_BENCHMARKS "Build the Google Benchmarks" ON)
option(RCRS_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RcrsCompileOptions)

# ---- dependencies: Debian packages only, found by find_package -------------------------------------------
find_package(Threads REQUIRED)
find_package(Protobuf REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Where the shared, read-only data lives (RCRS maps, captures, calibration). Tests that need it skip when absent.
set(RCRS_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared data folder (maps, captures)")
get_filename_component(RCRS_SHARED_DIR "${RCRS_SHARED_DIR}" ABSOLUTE)

# ---- the libraries, one per folder; the links are the architecture ---------------------------------------
# The folders with code of their own (tests/ mirrors each); common/ is header-only and has no tests folder.
set(RCRS_LIBRARY_FOLDERS rcrs_protocol planner rcrs_map agent mini_kernel experiments replay)
add_subdirectory(common)
foreach(folder IN LISTS RCRS_LIBRARY_FOLDERS)
  add_subdirectory(${folder})
endforeach()

if(RCRS_BUILD_TESTS OR RCRS_BUILD_BENCHMARKS OR RCRS_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests)
endif()
