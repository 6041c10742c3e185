# Tests for agent/: config, radio codec and radio room, world model, target selection, execution, agents.
rcrs_add_test(agent_fire_test
  SOURCES
    agent_config_test.cpp
    fire_agents_test.cpp
    fire_executor_test.cpp
    fire_growth_test.cpp
    plan_key_test.cpp
    radio_codec_test.cpp
    radio_room_test.cpp
    shared_entities_test.cpp
    target_selector_test.cpp
    world_model_test.cpp
  LINKS rcrs::agent_core nlohmann_json::nlohmann_json)
