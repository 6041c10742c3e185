# Tests for simulator/. One executable per part; add new ones below (the mini kernel's tests have their own).

# ---- Rescue-SPATAP simulator, district sampling, experiments (issue 4) ----------------------------------------
rcrs_add_test(simulator_tests
  SOURCES
    csv_table_test.cpp
    district_sampler_test.cpp
    episode_test.cpp
    experiments_test.cpp
    parallel_runner_test.cpp
  LINKS rcrs::simulator)

# ---- mini kernel (issue 5) ---------------------------------------------------------------------------------------
rcrs_add_test(kernel_unit_tests
  SOURCES
    kernel_config_test.cpp
    kernel_engine_test.cpp
    kernel_fire_model_test.cpp
    kernel_comms_test.cpp
  LINKS rcrs::mini_kernel)
if(RCRS_BUILD_BENCHMARKS)
  rcrs_add_benchmark(bench_kernel_step SOURCES bench_kernel_step.cpp LINKS rcrs::mini_kernel)
endif()
