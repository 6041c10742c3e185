# Tests for rcrs_map/: GML/scenario import, the kernel's view, planning graph, generator.
if(RCRS_BUILD_TESTS)
  rcrs_add_test(rcrs_map_tests
    SOURCES
      gml_map_test.cpp
      kernel_view_test.cpp
      map_generator_test.cpp
      planning_graph_test.cpp
      scenario_generator_test.cpp
      scenario_test.cpp
    LINKS rcrs::rcrs_map)
  rcrs_add_test(rcrs_map_large_tests SOURCES map_generator_large_test.cpp LINKS rcrs::rcrs_map LABELS slow)
endif()
if(RCRS_BUILD_BENCHMARKS)
  rcrs_add_benchmark(rcrs_map_bench SOURCES bench_map_import.cpp LINKS rcrs::rcrs_map)
endif()
