# Integration tests over loopback (ephemeral ports). One executable per topic; add new ones below their
# section. `kernel_test_client.h` (scripted blocking client + a kernel run in a thread) is reusable.

# ---- mini kernel (issue 5): sessions with scripted clients ---------------------------------------------------
rcrs_add_test(kernel_session_tests
  SOURCES kernel_session_test.cpp
  LINKS rcrs::mini_kernel rcrs::rcrs_protocol)

# ---- agent end-to-end tests (issue 6) -------------------------------------------------------------------------
rcrs_add_test(fire_team_e2e_tests
  SOURCES fire_team_e2e_test.cpp
  LINKS rcrs::rcrs_protocol nlohmann_json::nlohmann_json Boost::headers)
target_compile_definitions(fire_team_e2e_tests PRIVATE
  RCRS_FIRE_AGENT_BIN="$<TARGET_FILE:rcrs-fire-agent>" RCRS_MINI_KERNEL_BIN="$<TARGET_FILE:rcrs-mini-kernel>")
target_include_directories(fire_team_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(fire_team_e2e_tests rcrs-fire-agent rcrs-mini-kernel)
