# Tests and benchmarks for planner/.
rcrs_add_test(planner_model_tests
  SOURCES test_world.cpp test_dynamics.cpp test_parameters.cpp
  LINKS rcrs::planner)
rcrs_add_test(planner_known_answer_tests
  SOURCES test_static_task_model.cpp test_known_answers.cpp test_ablations.cpp test_model_cache.cpp
    test_plan_memo.cpp
  LINKS rcrs::planner)
rcrs_add_test(planner_suite_tests
  SOURCES test_planner_suite.cpp
  LINKS rcrs::planner)
rcrs_add_test(planner_dcop_tests
  SOURCES test_dcop.cpp
  LINKS rcrs::planner)
rcrs_add_test(planner_optimal_tests
  SOURCES test_optimal.cpp
  LINKS rcrs::planner)
if(RCRS_BUILD_BENCHMARKS OR NOT DEFINED RCRS_BUILD_BENCHMARKS)
  rcrs_add_benchmark(bench_planner SOURCES bench_planner.cpp LINKS rcrs::planner)
endif()
