# planner: Rescue-SPATAP model and planners. Depends on Eigen only (architecture.md), and on the
# header-only, standard-library-only value parsers of common/.
rcrs_add_library(planner
  SOURCES
    world.cpp
    state.cpp
    dynamics.cpp
    parameters.cpp
    shortest_paths.cpp
    planner.cpp
    greedy_planner.cpp
    random_planner.cpp
    task_clustering.cpp
    static_task_model.cpp
    model_cache.cpp
    plan_memo.cpp
    spatap_planner.cpp
    spatap_ext_planner.cpp
    optimal_planner.cpp
    dcop_model.cpp
    dsa_planner.cpp
    max_sum_planner.cpp
    binary_max_sum_planner.cpp
    registry.cpp
    grid_world.cpp
    policy_evaluation.cpp
  PUBLIC_LINKS Eigen3::Eigen
  PRIVATE_LINKS rcrs::common)
