// The generator at the competition maximum: 10,000 buildings, imported back and connected (label: slow).

#include <gtest/gtest.h>

#include "rcrs_map/gml_map.h"
#include "rcrs_map/map_generator.h"
#include "rcrs_map/planning_graph.h"
#include "map_test_support.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::map {
namespace {

TEST(MapGeneratorLargeTest, TenThousandBuildingsImportConnected) {
  const CityOptions options{.buildings = 10000, .seed = 3, .fires = 20, .fire_brigades = 50, .refuges = 5};
  SCOPED_TRACE("seed 3");
  const GeneratedCity city = generate_city(options);
  GmlMap map = parse_gml_map(city.gml, "large.gml");
  ASSERT_EQ(map.buildings.size(), 10000u);
  ASSERT_EQ(static_cast<int>(map.roads.size()), city.road_count);
  const ScenarioPlacement placed = apply_scenario(city.scenario, map.entities);
  EXPECT_EQ(placed.fire_brigades.size(), 50u);
  EXPECT_EQ(map.entities.ids_of_type(urn::entity::kRefuge).size(), 5u);
  const PlanningGraph g = PlanningGraph::build(map.entities, {.near_radius_m = 2});
  EXPECT_EQ(g.stats().dangling_neighbours, 0u);
  EXPECT_EQ(test::reachable(*g.world()), g.size());
  // Every building has its row neighbours within 2 m (1 m gaps) unless its slot neighbours are empty lots.
  std::size_t with_near = 0;
  for (int b : g.world()->buildings()) with_near += g.world()->near_buildings(b).empty() ? 0 : 1;
  EXPECT_GT(with_near, 9000u);
}

}  // namespace
}  // namespace rcrs::map
