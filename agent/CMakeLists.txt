# agent/: the agent core library (world model from GML or KAConnectOK, planning graph, behaviour) and its tools.
# Add new sources to the list of agent_core below (one per line, alphabetical within each group).

rcrs_add_library(agent_core
  SOURCES
    # maps: GML and scenario import, planning graph, generator
    gml_map.cpp
    map_generator.cpp
    planning_graph.cpp
    polygon.cpp
    scenario.cpp
    xml_support.cpp
    # fire team: config, radio, world model, behaviour, agents, launcher (issue 6)
    agent_config.cpp
    area_router.cpp
    base_agent.cpp
    decision_log.cpp
    fire_brigade_agent.cpp
    fire_executor.cpp
    fire_station_agent.cpp
    launcher.cpp
    radio_codec.cpp
    search_planner.cpp
    team_context.cpp
    team_planner.cpp
    world_model.cpp
  PUBLIC_LINKS
    rcrs::rcrs_protocol
    rcrs::planner
  PRIVATE_LINKS
    pugixml::pugixml)


# ---- fire team (issue 6): extra links of the agent sources, and the launcher ---------------------------------
target_link_libraries(agent_core PUBLIC spdlog::spdlog PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11 Boost::headers)
add_executable(rcrs-fire-agent fire_agent_main.cpp)
target_link_libraries(rcrs-fire-agent PRIVATE rcrs::agent_core rcrs::compile_options)

# ---- maps: rcrs-mapgen writes a generated city (map/map.gml, map/scenario.xml, README.md) ----------------------
add_executable(rcrs-mapgen mapgen_main.cpp)
target_link_libraries(rcrs-mapgen PRIVATE rcrs::agent_core rcrs::compile_options CLI11::CLI11)
