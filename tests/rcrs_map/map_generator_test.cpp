#include "rcrs_map/map_generator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "rcrs_map/gml_map.h"
#include "rcrs_map/planning_graph.h"
#include "rcrs_map/scenario.h"
#include "map_test_support.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::map {
namespace {

namespace ent = urn::entity;


/// Generates, imports and checks a city: counts, symmetric resolving neighbours, one connected graph,
/// every building with exactly one entrance onto a road.
void round_trip(const CityOptions& o) {
  SCOPED_TRACE("buildings " + std::to_string(o.buildings) + " seed " + std::to_string(o.seed));
  const GeneratedCity city = generate_city(o);
  ASSERT_EQ(city.building_count, o.buildings);
  GmlMap map = parse_gml_map(city.gml, "generated.gml");
  EXPECT_EQ(static_cast<int>(map.buildings.size()), o.buildings);
  EXPECT_EQ(static_cast<int>(map.roads.size()), city.road_count);
  for (const auto& [id, e] : map.entities.entities()) {
    for (EntityId n : e.neighbours()) {
      const Entity* other = map.entities.find(n);
      ASSERT_NE(other, nullptr) << id << " -> " << n;
      const auto back = other->neighbours();
      ASSERT_NE(std::find(back.begin(), back.end(), id), back.end()) << n << " does not list " << id;
    }
    if (e.urn() == ent::kBuilding) {
      ASSERT_EQ(e.neighbours().size(), 1u) << id;
      EXPECT_EQ(map.entities.find(e.neighbours()[0])->urn(), ent::kRoad);
      const int ground = e.ground_area().value_or(0);
      EXPECT_GE(ground, static_cast<int>((o.slot_width_m - o.gap_m) * o.min_depth_m) - 1);
      EXPECT_EQ(e.total_area(), ground * e.get_int(urn::prop::kFloors).value_or(0));
    }
  }
  const ScenarioPlacement placed = apply_scenario(city.scenario, map.entities);
  EXPECT_EQ(static_cast<int>(placed.fire_brigades.size()), o.fire_brigades);
  EXPECT_EQ(static_cast<int>(map.entities.ids_of_type(ent::kFireStation).size()), o.fire_stations);
  EXPECT_EQ(static_cast<int>(map.entities.ids_of_type(ent::kRefuge).size()), o.refuges);
  EXPECT_EQ(static_cast<int>(city.scenario.fires.size()), o.fires);
  for (EntityId f : city.scenario.fires) EXPECT_EQ(map.entities.find(f)->urn(), ent::kBuilding);
  const PlanningGraph g = PlanningGraph::build(map.entities, {.near_radius_m = 2});
  EXPECT_EQ(test::reachable(*g.world()), g.size());
}

TEST(MapGeneratorTest, SmallCityRoundTrips) {
  round_trip({.buildings = 40, .seed = 1});
}

TEST(MapGeneratorTest, VariousSizesAndSeedsRoundTrip) {
  round_trip({.buildings = 1, .seed = 2, .fires = 0, .fire_brigades = 1, .fire_stations = 0, .refuges = 0});
  round_trip({.buildings = 7, .seed = 3, .block_columns = 1, .fires = 2, .fire_brigades = 2});
  round_trip({.buildings = 600, .seed = 4, .fires = 10, .hydrants = 5, .civilians = 20});
}

TEST(MapGeneratorTest, DeterministicForASeedAndDifferentOtherwise) {
  const CityOptions a{.buildings = 100, .seed = 11};
  CityOptions b = a;
  b.seed = 12;
  EXPECT_EQ(generate_city(a).gml, generate_city(a).gml);
  EXPECT_EQ(generate_city(a).scenario, generate_city(a).scenario);
  EXPECT_NE(generate_city(a).gml, generate_city(b).gml);
}

TEST(MapGeneratorTest, RowNeighboursAreOneMetreApart) {
  const GeneratedCity city = generate_city({.buildings = 10, .seed = 5, .block_columns = 5, .gap_m = 1});
  const GmlMap map = parse_gml_map(city.gml, "generated.gml");
  const PlanningGraph g = PlanningGraph::build(map.entities, {.near_radius_m = 1.5});
  // Ten slots of one block, all filled: each building has its row neighbours 1 m away (two rows are ≥ 4 m
  // apart).
  int one_metre_pairs = 0;
  for (int b : g.world()->buildings()) {
    for (const planner::NearBuilding& n : g.world()->near_buildings(b)) {
      EXPECT_NEAR(n.distance_m, 1.0, 1e-9);
      ++one_metre_pairs;
    }
  }
  EXPECT_EQ(one_metre_pairs, 2 * 2 * 4);  // 4 pairs per row, 2 rows, counted from both ends
}

TEST(MapGeneratorTest, BadOptionsNameTheOption) {
  EXPECT_THAT([] { generate_city({.buildings = 0}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("buildings")));
  EXPECT_THAT([] { generate_city({.buildings = 3, .fires = 3}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("fires")));
  EXPECT_THAT([] { generate_city({.gap_m = 0}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("gap_m")));
}

TEST(MapGeneratorTest, WriteCityMakesALoadableMapFolder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rcrs_mapgen_test_city-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  write_city(generate_city({.buildings = 30, .seed = 9}), dir);
  const LoadedMap loaded = load_map_directory(dir);
  EXPECT_TRUE(loaded.has_scenario);
  EXPECT_EQ(loaded.placement.fire_brigades.size(), 8u);
  EXPECT_EQ(loaded.map.entities.ids_of_type(ent::kFireStation).size(), 1u);
  std::filesystem::remove_all(dir);
}

TEST(MapGeneratorTest, CommittedMapsLoad) {
  for (const char* name : {"small", "medium"}) {
    const std::filesystem::path dir = std::filesystem::path(RCRS_SOURCE_DIR) / "maps" / name;
    SCOPED_TRACE(dir.string());
    ASSERT_TRUE(std::filesystem::exists(dir / "map" / "map.gml"));
    const LoadedMap loaded = load_map_directory(dir);
    EXPECT_TRUE(loaded.has_scenario);
    EXPECT_FALSE(loaded.scenario.fires.empty());
    const PlanningGraph g = PlanningGraph::build(loaded.map.entities);
    EXPECT_EQ(test::reachable(*g.world()), g.size());
  }
}

}  // namespace
}  // namespace rcrs::map
