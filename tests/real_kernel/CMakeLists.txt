# Real-kernel games (label real-kernel): the team against rcrs-server in ../shared/rcrs-server. Each test
# skips (exit 77, "SKIPPED: ..." in its output) when the server or Java is missing. scripts/test runs them
# in the normal build only. Python: Debian's /usr/bin/python3 (matplotlib is not needed here).
find_program(RCRS_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RCRS_PYTHON3)
  find_program(RCRS_PYTHON3 python3 REQUIRED)
endif()
set(_rk ${CMAKE_CURRENT_SOURCE_DIR}/real_kernel_games.py)
set(_env "RCRS_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "RCRS_BUILD=${PROJECT_BINARY_DIR}" "RCRS_SHARED=${RCRS_SHARED_DIR}")

# name | arguments: two scenarios x two settings. Seeds 204 and 205 are paper-recipe scenarios the game can be
# won in (on some seeds, 202 say, every team ends at the all-burnt floor of 0.021 and "above do-nothing" says
# nothing); scenario 204 in fire plays 300 steps, scenario 205 in fire
# plays decentralised (centre is the default elsewhere); the split game plays 205 in one process and in four;
# one game plays on another of the kernel's radios (comms-04-many: ten radio channels of 256 bytes).
set(_games
  "fire_s204_centre_300|game --seed 204 --setting fire --steps 300 --port 31000"
  "fire_s205_decentralised|game --seed 205 --setting fire --mode decentralised --port 31100"
  "stock_s204_centre|game --seed 204 --setting stock --port 31200"
  "stock_s205_centre|game --seed 205 --setting stock --port 31300"
  "kernel_killed|kill --seed 206 --port 31400"
  "split_s205_four_processes|split --seed 205 --processes 3,3,2,S --port 31600"
  "fire_s204_centre_many_channels|game --seed 204 --setting fire --comms comms-04-many --port 31700")
foreach(g IN LISTS _games)
  string(REPLACE "|" ";" parts "${g}")
  list(GET parts 0 name)
  list(GET parts 1 args)
  separate_arguments(args)
  add_test(NAME real_kernel_${name} COMMAND ${RCRS_PYTHON3} ${_rk} ${args})
  set_tests_properties(real_kernel_${name} PROPERTIES LABELS real-kernel SKIP_RETURN_CODE 77 TIMEOUT 900
                       ENVIRONMENT "${_env}" RESOURCE_LOCK real_kernel_cpu_${name})
endforeach()
# The arena's port claims, which need no server (every build runs it).
add_test(NAME arena_port_claims COMMAND ${RCRS_PYTHON3} ${_rk} ports --port 31800)
set_tests_properties(arena_port_claims PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 60)
# The arena's mini-against-real table (no server needed).
add_test(NAME arena_mini_against_real COMMAND ${RCRS_PYTHON3} ${_rk} mini-real)
set_tests_properties(arena_mini_against_real PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 60)
# The arena's --comms: the kernel's config copied with another radio (needs the server's config, not Java).
add_test(NAME arena_comms_config COMMAND ${RCRS_PYTHON3} ${_rk} comms-config)
set_tests_properties(arena_comms_config PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 60 SKIP_RETURN_CODE 77)
add_custom_target(real_kernel_deps DEPENDS rcrs-fire-agent rcrs-mapgen)
