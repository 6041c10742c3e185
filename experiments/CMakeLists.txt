# experiments/: the Rescue-SPATAP simulator (fire spread, extinguishing, reward), district sampling from real
# maps (through rcrs_map), the paper's experiments, and spatap-experiments. No sockets.
rcrs_add_library(experiments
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
    rcrs::rcrs_map
    Threads::Threads)

add_executable(spatap-experiments experiments_main.cpp)
target_link_libraries(spatap-experiments PRIVATE rcrs::experiments CLI11::CLI11 rcrs::compile_options)
target_compile_definitions(spatap-experiments PRIVATE RCRS_DEFAULT_SHARED_DIR="${RCRS_SHARED_DIR}")
