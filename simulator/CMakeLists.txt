# simulator/: the Rescue-SPATAP simulator and the paper's experiments (issue 4), and the loopback mini kernel
# (issue 5). Two sections below, one per issue: edit only your own section.

# ---- Rescue-SPATAP simulator, district sampling, experiments (spatap-experiments) -------------------------
rcrs_add_library(simulator
  SOURCES
    csv_table.cpp
    district_sampler.cpp
    episode.cpp
    experiment_commands.cpp
    experiments.cpp
    map_worlds.cpp
    parallel_runner.cpp
  PUBLIC_LINKS
    rcrs::planner
    rcrs::agent_core
    rcrs::rcrs_protocol
    Threads::Threads)

add_executable(spatap-experiments experiments_main.cpp)
target_link_libraries(spatap-experiments PRIVATE rcrs::simulator CLI11::CLI11 rcrs::compile_options)
target_compile_definitions(spatap-experiments PRIVATE RCRS_DEFAULT_SHARED_DIR="${RCRS_SHARED_DIR}")


# ---- mini kernel (rcrs-mini-kernel) -----------------------------------------------------------------------
# The socket-free core (world, fire model, comms, perception, score) and the TCP side over the protocol
# library's kernel session. Own library target so it builds independently of the experiments' `simulator`.
rcrs_add_library(mini_kernel
  SOURCES
    kernel_comms.cpp
    kernel_config.cpp
    kernel_counters.cpp
    kernel_engine.cpp
    kernel_fire_model.cpp
    kernel_geometry.cpp
    kernel_server.cpp
  PUBLIC_LINKS
    rcrs::rcrs_protocol
    rcrs::agent_core
    spdlog::spdlog
  PRIVATE_LINKS
    nlohmann_json::nlohmann_json)

add_executable(rcrs-mini-kernel mini_kernel_main.cpp)
target_link_libraries(rcrs-mini-kernel PRIVATE rcrs::mini_kernel CLI11::CLI11 rcrs::compile_options)
target_compile_definitions(rcrs-mini-kernel PRIVATE RCRS_DEFAULT_MAP_DIR="${PROJECT_SOURCE_DIR}/maps/small")
