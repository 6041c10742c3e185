#include "rcrs_map/scenario_generator.h"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace rcrs::map {

namespace {

/// Uniform in [0, n) from the generator's raw output (the same on every standard library).
std::size_t draw(std::mt19937_64& rng, std::size_t n) {
  return n == 0 ? 0 : static_cast<std::size_t>(rng() % n);
}

/// Takes `n` distinct ids from the front of a shuffled pool, or throws naming what ran out.
std::vector<EntityId> take(std::vector<EntityId>& pool, std::size_t& next, int n, const char* what) {
  if (n < 0) throw std::invalid_argument(std::string("scenario: negative count of ") + what);
  if (next + static_cast<std::size_t>(n) > pool.size()) {
    throw std::invalid_argument(std::string("scenario: the map has too few free areas for ") +
                                std::to_string(n) + " " + what);
  }
  std::vector<EntityId> out(pool.begin() + static_cast<std::ptrdiff_t>(next),
                            pool.begin() + static_cast<std::ptrdiff_t>(next) + n);
  next += static_cast<std::size_t>(n);
  std::sort(out.begin(), out.end());
  return out;
}

void shuffle(std::vector<EntityId>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[draw(rng, i)]);
}

std::vector<EntityId> places(const GmlMap& map, AgentPlaces where) {
  std::vector<EntityId> out;
  if (where != AgentPlaces::kRoads) out.insert(out.end(), map.buildings.begin(), map.buildings.end());
  if (where != AgentPlaces::kBuildings) out.insert(out.end(), map.roads.begin(), map.roads.end());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<EntityId> random_picks(const std::vector<EntityId>& from, int n, std::mt19937_64& rng,
                                   const char* what) {
  if (n > 0 && from.empty()) throw std::invalid_argument(std::string("scenario: no area for ") + what);
  std::vector<EntityId> out;
  for (int i = 0; i < n; ++i) out.push_back(from[draw(rng, from.size())]);
  return out;
}

}  // namespace

ScenarioRecipe recipe_by_name(const std::string& name) {
  ScenarioRecipe r;
  r.name = name;
  if (name == "paper") {
    r.fires_min = 7;
    r.fires_max = 14;
    r.fire_brigades = 8;
    r.station_at = {248};
  } else if (name == "table2") {
    r.fires_min = 5;
    r.fires_max = 10;
    r.fire_brigades = 8;
    r.station_at = {248};
  } else if (name == "sakae") {
    r.fires_min = 20;
    r.fires_max = 20;
    r.fire_brigades = 48;
    r.refuges = 3;
  } else {
    throw std::invalid_argument("unknown scenario recipe '" + name + "' (known: paper, table2, sakae)");
  }
  return r;
}

AgentPlaces parse_agent_places(const std::string& text) {
  if (text == "any") return AgentPlaces::kAny;
  if (text == "roads") return AgentPlaces::kRoads;
  if (text == "buildings") return AgentPlaces::kBuildings;
  throw std::invalid_argument("agent places '" + text + "': expected any, roads or buildings");
}

Scenario generate_scenario(const GmlMap& map, const ScenarioRecipe& recipe, std::uint64_t seed) {
  if (recipe.fires_min < 0 || recipe.fires_max < recipe.fires_min) {
    throw std::invalid_argument("scenario: fires " + std::to_string(recipe.fires_min) + "-" +
                                std::to_string(recipe.fires_max) + " is not a range");
  }
  std::mt19937_64 rng(seed);
  Scenario s;
  std::vector<EntityId> free = map.buildings;
  for (const EntityId st : recipe.station_at) {
    const auto it = std::find(free.begin(), free.end(), st);
    if (it == free.end()) {
      throw std::invalid_argument("scenario: station location " + std::to_string(st) +
                                  " is not a building of " + map.source);
    }
    free.erase(it);
    s.fire_stations.push_back(st);
  }
  shuffle(free, rng);
  std::size_t next = 0;
  const int fires = recipe.fires_min + static_cast<int>(draw(rng, static_cast<std::size_t>(
                                           recipe.fires_max - recipe.fires_min + 1)));
  for (const EntityId st : take(free, next, recipe.fire_stations, "fire stations")) s.fire_stations.push_back(st);
  for (const EntityId r : take(free, next, recipe.refuges, "refuges")) s.refuges.push_back(RefugeSpec{r});
  s.fires = take(free, next, fires, "fires");
  std::vector<EntityId> roads = map.roads;
  shuffle(roads, rng);
  std::size_t next_road = 0;
  s.hydrants = take(roads, next_road, recipe.hydrants, "hydrants");
  const std::vector<EntityId> starts = places(map, recipe.agent_places);
  s.fire_brigades = random_picks(starts, recipe.fire_brigades, rng, "fire brigades");
  s.police_forces = random_picks(starts, recipe.police_forces, rng, "police forces");
  s.ambulance_teams = random_picks(starts, recipe.ambulance_teams, rng, "ambulance teams");
  s.civilians = random_picks(map.buildings, recipe.civilians, rng, "civilians");
  return s;
}

}  // namespace rcrs::map
