#pragma once
/// @file A generator of RCRS maps: a Manhattan city of blocks and streets, written as RCRS GML (the dialect
/// of the server's maps, loadable by the real kernel) with a scenario.
///
/// Layout: a grid of blocks separated by streets. Every block holds two rows of rectangular buildings, one
/// facing the street below, one the street above, with `gap_m` between neighbours (1 m, as the test map's
/// rows). Streets are cut into road pieces: one square at each crossing, one piece per building slot along
/// the horizontal streets (each building's front edge is shared with its piece: the entrance), and one piece
/// per vertical street segment. Every shared edge is one GML edge referenced by both faces, so neighbours are
/// symmetric and every area is reachable. Deterministic for a seed (std::mt19937_64, own integer draws).

#include <cstdint>
#include <filesystem>
#include <string>

#include "rcrs_map/scenario.h"

namespace rcrs::map {

/// What to generate. Lengths are metres.
struct CityOptions {
  int buildings = 40;         ///< Number of buildings (1..100000); empty lots are left at random.
  std::uint64_t seed = 1;     ///< Seed of every random choice.
  int block_columns = 5;      ///< Building slots per row of a block (each block has 2 rows).
  double street_width_m = 8;  ///< Street width.
  double slot_width_m = 10;   ///< Width of one building slot (building width = slot − gap).
  double gap_m = 1;           ///< Gap between neighbouring buildings in a row.
  double min_depth_m = 8;     ///< Smallest building depth.
  double max_depth_m = 14;    ///< Largest building depth.
  int fires = 3;              ///< Scenario ignitions (buildings that are neither refuges nor stations).
  int fire_brigades = 8;      ///< Fire brigades, on random roads.
  int fire_stations = 1;      ///< Fire stations (buildings).
  int refuges = 1;            ///< Refuges (buildings).
  int hydrants = 0;           ///< Hydrants (roads).
  int civilians = 0;          ///< Civilians, in random buildings.
  int police_forces = 0;      ///< Police forces, on random roads.
  int ambulance_teams = 0;    ///< Ambulance teams, on random roads.
};

/// A generated map: its GML text and its scenario.
struct GeneratedCity {
  std::string gml;         ///< The map.gml text.
  Scenario scenario;       ///< The scenario.
  int building_count = 0;  ///< Buildings in the map.
  int road_count = 0;      ///< Roads in the map.
  int blocks_x = 0;        ///< Blocks along X.
  int blocks_y = 0;        ///< Blocks along Y.
};

/// Generates a city; throws std::invalid_argument naming the option when an option is out of range.
GeneratedCity generate_city(const CityOptions& options);

/// Writes `dir/map/map.gml` and `dir/map/scenario.xml` (creating folders); throws MapError on I/O failure.
void write_city(const GeneratedCity& city, const std::filesystem::path& dir);

}  // namespace rcrs::map
