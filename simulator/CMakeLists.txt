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
