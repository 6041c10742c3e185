# Tests for mini_kernel/: config, engine, fire model, comms; the step benchmark.
rcrs_add_test(kernel_unit_tests
  SOURCES
    kernel_config_test.cpp
    kernel_engine_test.cpp
    kernel_fire_model_test.cpp
    kernel_resq_fire_test.cpp
    kernel_gis_test.cpp
    kernel_collapse_test.cpp
    kernel_comms_test.cpp
  LINKS rcrs::mini_kernel)
if(RCRS_BUILD_BENCHMARKS)
  rcrs_add_benchmark(bench_kernel_step SOURCES bench_kernel_step.cpp LINKS rcrs::mini_kernel)
endif()
