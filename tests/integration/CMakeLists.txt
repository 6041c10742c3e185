# Integration tests over loopback (ephemeral ports). One executable per topic; add new ones below their
# section. `kernel_test_client.h` (scripted blocking client + a kernel run in a thread) is reusable.

# ---- mini kernel (issue 5): sessions with scripted clients ---------------------------------------------------
rcrs_add_test(kernel_session_tests
  SOURCES kernel_session_test.cpp
  LINKS rcrs::mini_kernel rcrs::rcrs_protocol)
rcrs_add_test(kernel_sakae_perf_tests
  SOURCES kernel_sakae_perf_test.cpp
  LINKS rcrs::mini_kernel rcrs::rcrs_protocol rcrs::rcrs_map
  LABELS slow)
# The executable itself: refuses a non-loopback bind; a short run without agents exits 0 and writes files.
add_test(NAME kernel_cli_refuses_remote_bind COMMAND rcrs-mini-kernel --bind 192.0.2.1 --port 0)
set_tests_properties(kernel_cli_refuses_remote_bind PROPERTIES WILL_FAIL TRUE)
add_test(NAME kernel_cli_short_run
  COMMAND rcrs-mini-kernel --port 0 --steps 3 --think-time 10 --connect-time 50 --fast
          -c ${PROJECT_SOURCE_DIR}/config/kernel.cfg -c ${PROJECT_SOURCE_DIR}/config/fire-model.cfg
          --summary ${CMAKE_CURRENT_BINARY_DIR}/kernel_cli_summary.json)
set_tests_properties(kernel_cli_short_run PROPERTIES PASS_REGULAR_EXPRESSION "steps run: 3")

# rcrs_add_process_test(<name> SOURCES ... LINKS ... [LABELS ...] RUNS <executable target>...): a test that
# starts the project's executables as child processes; each one's file is the definition RCRS_<NAME>_BIN
# (rcrs-fire-agent: RCRS_FIRE_AGENT_BIN), and they are built before the test.
function(rcrs_add_process_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS;LABELS;RUNS" ${ARGN})
  rcrs_add_test(${name} SOURCES ${ARG_SOURCES} LINKS ${ARG_LINKS} LABELS ${ARG_LABELS})
  foreach(exe IN LISTS ARG_RUNS)
    string(REGEX REPLACE "^rcrs-" "" _bin ${exe})
    string(REPLACE "-" "_" _bin ${_bin})
    string(TOUPPER ${_bin} _bin)
    target_compile_definitions(${name} PRIVATE RCRS_${_bin}_BIN="$<TARGET_FILE:${exe}>")
  endforeach()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(${name} ${ARG_RUNS})
endfunction()

# ---- agent end-to-end tests (issue 6) -------------------------------------------------------------------------
rcrs_add_process_test(fire_team_e2e_tests
  SOURCES fire_team_e2e_test.cpp
  LINKS rcrs::rcrs_protocol nlohmann_json::nlohmann_json Boost::headers
  RUNS rcrs-fire-agent rcrs-mini-kernel)
if(RCRS_ENABLE_SANITIZERS)
  target_compile_definitions(fire_team_e2e_tests PRIVATE RCRS_SANITIZED=1)
endif()
rcrs_add_process_test(fire_team_sakae_tests
  SOURCES fire_team_sakae_test.cpp
  LINKS nlohmann_json::nlohmann_json
  LABELS slow
  RUNS rcrs-fire-agent rcrs-mini-kernel)

# ---- hostile and broken kernels (issue 14): the team as a child process against a test kernel ----------------
rcrs_add_process_test(hostile_kernel_tests
  SOURCES hostile_kernel_test.cpp
  LINKS rcrs::agent_core rcrs::rcrs_protocol nlohmann_json::nlohmann_json Boost::headers
  RUNS rcrs-fire-agent)
if(RCRS_ENABLE_SANITIZERS)
  target_compile_definitions(hostile_kernel_tests PRIVATE RCRS_SANITIZED=1)
endif()
