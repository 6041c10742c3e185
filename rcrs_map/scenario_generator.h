#pragma once
/// @file Seeded scenarios for any GML map: fires, brigades, stations, refuges, hydrants and civilians at
/// random buildings and roads, and the named recipes of the project's real-kernel arena.
///
/// Recipes (`recipe_by_name`):
///  - `paper`: the paper's RCRS experiment on the test map: 8 fire brigades, the fire station at building
///    248, 7–14 ignitions at random buildings, no refuge (the team's water is finite for the whole game).
///  - `table2`: the paper's Table 2 (RMASBench): 8 brigades at random positions plus the station at 248,
///    5–10 ignitions, no refuge (the arena passes `kernel.agents.ignoreuntil=20` to the kernel).
///  - `sakae`: a city-scale game: 48 brigades, 3 refuges, 20 ignitions, no station.
/// A location fixed by a recipe (station 248) that the map does not hold is an error naming it.

#include <cstdint>
#include <string>
#include <vector>

#include "rcrs_map/gml_map.h"
#include "rcrs_map/scenario.h"

namespace rcrs::map {

/// Where agents may start.
enum class AgentPlaces : std::uint8_t { kAny, kRoads, kBuildings };

/// What to place, and how many (ranges are inclusive and drawn with the seed).
struct ScenarioRecipe {
  std::string name = "custom";            ///< Recipe name (for the README of a generated scenario).
  int fires_min = 7;                      ///< Fewest ignitions.
  int fires_max = 14;                     ///< Most ignitions.
  int fire_brigades = 8;                  ///< Fire brigades.
  int fire_stations = 0;                  ///< Fire stations at random buildings (beside `station_at`).
  std::vector<EntityId> station_at;       ///< Fire stations at these buildings.
  int refuges = 0;                        ///< Refuges at random buildings.
  int hydrants = 0;                       ///< Hydrants at random roads.
  int civilians = 0;                      ///< Civilians in random buildings.
  int police_forces = 0;                  ///< Police forces at random areas.
  int ambulance_teams = 0;                ///< Ambulance teams at random areas.
  AgentPlaces agent_places = AgentPlaces::kAny;  ///< Where brigades, police and ambulances start.
};

/// A named recipe ("paper", "table2", "sakae"); throws std::invalid_argument naming the known ones.
ScenarioRecipe recipe_by_name(const std::string& name);

/// Parses "any", "roads" or "buildings"; throws std::invalid_argument naming the value.
AgentPlaces parse_agent_places(const std::string& text);

/// Draws a scenario on `map` for `seed`: stations, refuges and fires at distinct buildings (a fire never
/// starts in a station or a refuge), hydrants at distinct roads, agents at random areas of their kind.
/// Deterministic for (map, recipe, seed). Throws std::invalid_argument when the map has too few buildings
/// or roads for the recipe, or a fixed station is not one of its buildings.
Scenario generate_scenario(const GmlMap& map, const ScenarioRecipe& recipe, std::uint64_t seed);

}  // namespace rcrs::map
