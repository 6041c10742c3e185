# planner: Rescue-SPATAP model and planners. Depends on Eigen only (architecture.md).
rcrs_add_library(planner
  SOURCES
    world.cpp
    state.cpp
    dynamics.cpp
    parameters.cpp
    shortest_paths.cpp
    planner.cpp
    greedy_planner.cpp
  PUBLIC_LINKS Eigen3::Eigen)
