#pragma once
/// @file The maps the experiments sample districts from: RCRS map folders (GML + scenario) and generated
/// cities, each turned into a planning graph the way the agent builds its own (rcrs_map/planning_graph.h).
///
/// Paper Table 1 used five RCRS city maps (Istanbul, Berlin, Eindhoven, Joao Pessoa, Kobe). This project has
/// two real RCRS maps in the shared data (the server's test map and Sakae) and fills the other three with
/// generated cities of different sizes and block shapes (rcrs_map/map_generator.h; the same cities can be
/// written to GML with `rcrs-mapgen`). Refuges and centres come from each map's scenario and do not burn.

#include <filesystem>
#include <string>
#include <vector>

#include "rcrs_map/map_generator.h"
#include "experiments/experiments.h"

namespace rcrs::experiments {

/// A generated city of the default map set: its name and generator options.
struct GeneratedMapSpec {
  std::string name;            ///< Map name ("gen-a").
  map::CityOptions options;  ///< Generator options.
};

/// The three generated cities of the default set (gen-a: 200 buildings, gen-b: 600, gen-c: 1200; fixed
/// seeds).
std::vector<GeneratedMapSpec> default_generated_maps();

/// Loads an RCRS map folder (`dir/map.gml` [+ `scenario.xml`], or `dir/map/...`) as a world; throws
/// map::MapError naming the file and element when it is broken.
MapWorld load_map_world(const std::string& name, const std::filesystem::path& dir, double near_radius_m = 50);

/// Generates a city and imports it through the same GML reader and planning-graph builder as real maps.
MapWorld generated_map_world(const GeneratedMapSpec& spec, double near_radius_m = 50);

/// The default five maps: "test" and "sakae" from `shared_dir/rcrs-maps` (skipped, with a note in `notes`,
/// when absent), then the generated cities until there are five.
std::vector<MapWorld> default_map_set(const std::filesystem::path& shared_dir, double near_radius_m,
                                      std::vector<std::string>* notes = nullptr);

}  // namespace rcrs::experiments
