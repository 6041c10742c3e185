# Tests for agent/. One rcrs_add_test per topic; add yours below the map tests.

# ---- maps: GML/scenario import, kernel view, planning graph, generator ------------------------------------
if(RCRS_BUILD_TESTS)
  rcrs_add_test(agent_map_test
    SOURCES
      gml_map_test.cpp
      kernel_view_test.cpp
      map_generator_test.cpp
      planning_graph_test.cpp
      scenario_test.cpp
    LINKS rcrs::agent_core)
  rcrs_add_test(agent_map_large_test SOURCES map_generator_large_test.cpp LINKS rcrs::agent_core LABELS slow)
endif()
if(RCRS_BUILD_BENCHMARKS)
  rcrs_add_benchmark(agent_map_bench SOURCES bench_map_import.cpp LINKS rcrs::agent_core)
endif()

# ---- fire team (issue 6): config, radio codec, world model, execution, agents -------------------------------
rcrs_add_test(agent_fire_test
  SOURCES
    agent_config_test.cpp
    fire_agents_test.cpp
    fire_executor_test.cpp
    radio_codec_test.cpp
    world_model_test.cpp
  LINKS rcrs::agent_core)
