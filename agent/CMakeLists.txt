# agent/: the agent core library (world model, brigade and station behaviour, radio codec, launcher) and
# rcrs-fire-agent. Maps and the planning graph come from rcrs_map.
# Add new sources to the list of agent_core below (one per line, alphabetical within each group).

rcrs_add_library(agent_core
  SOURCES
    agent_config.cpp
    area_router.cpp
    base_agent.cpp
    decision_log.cpp
    fire_brigade_agent.cpp
    fire_executor.cpp
    fire_growth.cpp
    fire_station_agent.cpp
    launcher.cpp
    plan_key.cpp
    radio_codec.cpp
    radio_room.cpp
    search_planner.cpp
    target_selector.cpp
    team_context.cpp
    spray_log.cpp
    team_planner.cpp
    world_model.cpp
  PUBLIC_LINKS
    rcrs::rcrs_map
    rcrs::rcrs_protocol
    rcrs::planner)


# ---- fire team (issue 6): extra links of the agent sources, and the launcher ---------------------------------
target_link_libraries(agent_core PUBLIC spdlog::spdlog PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11 Boost::headers)
add_executable(rcrs-fire-agent fire_agent_main.cpp)
target_link_libraries(rcrs-fire-agent PRIVATE rcrs::agent_core rcrs::compile_options)

