#include "rcrs_map/scenario_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "rcrs_map/map_generator.h"

namespace rcrs::map {
namespace {

GmlMap small_city() {
  CityOptions o;
  o.buildings = 60;
  o.seed = 4;
  o.fires = 0;
  o.fire_brigades = 0;
  o.fire_stations = 0;
  o.refuges = 0;
  const GeneratedCity c = generate_city(o);
  return parse_gml_map(c.gml, "small-city.gml");
}

TEST(ScenarioGenerator, PaperRecipeOnAMap) {
  const GmlMap m = small_city();
  ScenarioRecipe r = recipe_by_name("paper");
  r.station_at = {m.buildings[5]};
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scenario s = generate_scenario(m, r, seed);
    EXPECT_GE(s.fires.size(), 7u);
    EXPECT_LE(s.fires.size(), 14u);
    EXPECT_EQ(s.fire_brigades.size(), 8u);
    EXPECT_EQ(s.fire_stations, std::vector<EntityId>{m.buildings[5]});
    EXPECT_TRUE(s.refuges.empty());
    EXPECT_EQ(std::set<EntityId>(s.fires.begin(), s.fires.end()).size(), s.fires.size()) << "distinct fires";
    EXPECT_EQ(std::count(s.fires.begin(), s.fires.end(), m.buildings[5]), 0) << "no fire in the station";
    for (const EntityId f : s.fires) EXPECT_TRUE(std::binary_search(m.buildings.begin(), m.buildings.end(), f));
  }
}

TEST(ScenarioGenerator, DeterministicForASeedAndDifferentAcrossSeeds) {
  const GmlMap m = small_city();
  ScenarioRecipe r;
  r.fires_min = 3;
  r.fires_max = 9;
  r.refuges = 2;
  r.hydrants = 2;
  r.civilians = 5;
  r.agent_places = AgentPlaces::kRoads;
  EXPECT_EQ(generate_scenario(m, r, 7), generate_scenario(m, r, 7));
  EXPECT_NE(generate_scenario(m, r, 7), generate_scenario(m, r, 8));
  const Scenario s = generate_scenario(m, r, 7);
  EXPECT_EQ(s.refuges.size(), 2u);
  EXPECT_EQ(s.hydrants.size(), 2u);
  EXPECT_EQ(s.civilians.size(), 5u);
  for (const auto& ref : s.refuges) EXPECT_EQ(std::count(s.fires.begin(), s.fires.end(), ref.location), 0);
  for (const EntityId fb : s.fire_brigades) EXPECT_TRUE(std::binary_search(m.roads.begin(), m.roads.end(), fb));
  for (const EntityId h : s.hydrants) EXPECT_TRUE(std::binary_search(m.roads.begin(), m.roads.end(), h));
}

TEST(ScenarioGenerator, BadRecipesNameTheProblem) {
  const GmlMap m = small_city();
  ScenarioRecipe r;
  r.station_at = {999999};
  try {
    generate_scenario(m, r, 1);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("999999"), std::string::npos) << e.what();
  }
  r.station_at.clear();
  r.fires_min = r.fires_max = 1000;
  EXPECT_THROW(generate_scenario(m, r, 1), std::invalid_argument);
  r.fires_min = 5;
  r.fires_max = 2;
  EXPECT_THROW(generate_scenario(m, r, 1), std::invalid_argument);
  EXPECT_THROW(recipe_by_name("nope"), std::invalid_argument);
  EXPECT_THROW(parse_agent_places("sky"), std::invalid_argument);
}

}  // namespace
}  // namespace rcrs::map
