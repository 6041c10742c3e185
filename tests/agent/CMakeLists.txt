# Tests for agent/: config, radio codec, world model, execution, agents.
rcrs_add_test(agent_fire_test
  SOURCES
    agent_config_test.cpp
    fire_agents_test.cpp
    fire_executor_test.cpp
    radio_codec_test.cpp
    world_model_test.cpp
  LINKS rcrs::agent_core)
