# rcrs_map/: RCRS GML maps and scenarios read into entities (the kernel's formulas), the map and scenario
# generator, polygons, and the planning graph built from entities (id <-> index, once). No agent behaviour,
# no sockets.

rcrs_add_library(rcrs_map
  SOURCES
    gml_map.cpp
    id_index.cpp
    map_generator.cpp
    planning_graph.cpp
    polygon.cpp
    scenario.cpp
    scenario_generator.cpp
    xml_support.cpp
  PUBLIC_LINKS
    rcrs::rcrs_protocol
    rcrs::planner
  PRIVATE_LINKS
    pugixml::pugixml)

# rcrs-mapgen writes a generated city (map/map.gml, map/scenario.xml, README.md)
add_executable(rcrs-mapgen mapgen_main.cpp)
target_link_libraries(rcrs-mapgen PRIVATE rcrs::rcrs_map rcrs::compile_options CLI11::CLI11)
