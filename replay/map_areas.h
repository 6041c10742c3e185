#pragma once
/// @file The map's areas from an RCRS GML file (through the project's GML reader), and checking a game's
/// areas against them.

#include <filesystem>

#include "replay/game.h"

namespace rcrs::replay {

/// The GML file of a map: `path` itself when it is a file, else `path/map.gml` or `path/map/map.gml`.
std::filesystem::path find_map_gml(const std::filesystem::path& path);

/// Reads the map's roads and buildings (polygons, areas, centroids as the kernel computes them); throws
/// ReplayError naming the file and element.
std::vector<Area> load_map_areas(const std::filesystem::path& path);

/// Checks that `map` (read from `map_name`) has exactly the areas of the game and the same family (road
/// or building) for each; throws ReplayError naming both sources and the first area that differs.
void check_map_matches(const std::vector<Area>& map, const std::string& map_name, const Game& game);

}  // namespace rcrs::replay
