# mini_kernel/: rcrs-mini-kernel, a loopback stand-in for rcrs-server: the socket-free core (world, fire
# model, comms, perception, score) and the TCP side over the protocol library's kernel session. It reads maps
# through rcrs_map and knows nothing of agent behaviour.
rcrs_add_library(mini_kernel
  SOURCES
    java_random.cpp
    kernel_collapse.cpp
    kernel_comms.cpp
    kernel_config.cpp
    kernel_counters.cpp
    kernel_engine.cpp
    kernel_fire_model.cpp
    kernel_geometry.cpp
    kernel_gis.cpp
    kernel_resq_fire.cpp
    kernel_server.cpp
  PUBLIC_LINKS
    rcrs::rcrs_protocol
    rcrs::rcrs_map
    spdlog::spdlog
  PRIVATE_LINKS
    nlohmann_json::nlohmann_json)

add_executable(rcrs-mini-kernel mini_kernel_main.cpp)
target_link_libraries(rcrs-mini-kernel PRIVATE rcrs::mini_kernel CLI11::CLI11 rcrs::compile_options)
target_compile_definitions(rcrs-mini-kernel PRIVATE RCRS_DEFAULT_MAP_DIR="${PROJECT_SOURCE_DIR}/maps/small")
