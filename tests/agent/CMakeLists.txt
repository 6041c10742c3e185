# Tests for agent/. One rcrs_add_test per topic; add yours below the map tests.

# ---- maps: GML/scenario import, kernel view, planning graph, generator ------------------------------------
rcrs_add_test(agent_map_test
  SOURCES
    gml_map_test.cpp
    scenario_test.cpp
  LINKS rcrs::agent_core)
