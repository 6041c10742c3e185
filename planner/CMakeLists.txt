# planner: Rescue-SPATAP model and planners. Depends on Eigen only (architecture.md).
add_library(planner INTERFACE)
add_library(rcrs::planner ALIAS planner)
