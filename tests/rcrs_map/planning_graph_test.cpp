#include "rcrs_map/planning_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rcrs_map/gml_map.h"
#include "rcrs_map/scenario.h"
#include "map_test_support.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::map {
namespace {

using test::sakae_map_dir;
using test::test_map_dir;

/// Footprint distance (m) between two buildings of the graph, by entity id.
double gap_m(const PlanningGraph& g, EntityId a, EntityId b) {
  return g.world()->building_distance_m(g.index_of(a), g.index_of(b));
}

/// True when b is in a's near list.
bool is_near(const PlanningGraph& g, EntityId a, EntityId b) {
  for (const planner::NearBuilding& n : g.world()->near_buildings(g.index_of(a))) {
    if (n.vertex == g.index_of(b)) return true;
  }
  return false;
}

void expect_symmetric_with_centroid_lengths(const PlanningGraph& g) {
  const planner::World& w = *g.world();
  std::size_t edges = 0;
  for (int a = 0; a < w.size(); ++a) {
    for (const planner::Neighbour& n : w.neighbours(a)) {
      ++edges;
      EXPECT_DOUBLE_EQ(w.edge_length_mm(n.vertex, a), n.length_mm)
          << g.id_of(a) << " - " << g.id_of(n.vertex);
      EXPECT_NEAR(n.length_mm, std::max(1.0, w.centroid_distance_mm(a, n.vertex)), 1e-9);
    }
  }
  EXPECT_EQ(edges, 2 * g.stats().edges);
}

TEST(PlanningGraphTest, TestMapVerticesAdjacencyAndIdMaps) {
  RCRS_REQUIRE_SHARED(test_map_dir() / "map.gml");
  const LoadedMap loaded = load_map_directory(test_map_dir());
  const PlanningGraph g = PlanningGraph::build(loaded.map.entities);
  const planner::World& w = *g.world();
  EXPECT_EQ(g.size(), 95);  // areas only: the scenario's humans are no vertices
  EXPECT_EQ(w.buildings().size(), 37u);
  EXPECT_EQ(g.stats().dangling_neighbours, 0u);
  for (int v = 0; v < g.size(); ++v) EXPECT_EQ(g.index_of(g.id_of(v)), v);
  EXPECT_EQ(g.index_of(123456), -1);
  expect_symmetric_with_centroid_lengths(g);
  // Building 248 (45000, 5000) opens onto road 349 only.
  const int b248 = g.index_of(248);
  ASSERT_GE(b248, 0);
  EXPECT_TRUE(w.is_building(b248));
  EXPECT_EQ(w.vertex(b248).centroid.x, 45000);
  EXPECT_EQ(w.vertex(b248).area_m2, 100);
  ASSERT_EQ(w.neighbours(b248).size(), 1u);
  EXPECT_EQ(g.id_of(w.neighbours(b248)[0].vertex), 349);
  EXPECT_EQ(w.vertex(b248).footprint.size(), 5u);
  // Refuges never burn; plain buildings do.
  EXPECT_FALSE(w.vertex(g.index_of(298)).flammable);
  EXPECT_TRUE(w.vertex(g.index_of(956)).flammable);
  // Every area is reachable from 248 over passable edges.
  EXPECT_EQ(test::reachable(w, b248), w.size());
}

TEST(PlanningGraphTest, FireNeighbourDistancesMatchTheCalibrationPairs) {
  RCRS_REQUIRE_SHARED(test_map_dir() / "map.gml");
  const GmlMap map = load_gml_map(test_map_dir() / "map.gml");
  const PlanningGraph g = PlanningGraph::build(map.entities, {.near_radius_m = 50});
  // calibration/README.md and fire_free3_summary.csv: 1 m footprint gaps along the rows of 50 m² buildings
  // (946-945, 947-946, ..., 955-956, 957-956), 6 m between centroids; 944-937: 11.18 m gap, 25.369 m
  // centroids.
  for (auto [a, b] : {std::pair{946, 945}, {947, 946}, {948, 947}, {955, 956}, {957, 956}, {958, 957}}) {
    SCOPED_TRACE(std::to_string(a) + "-" + std::to_string(b));
    EXPECT_NEAR(gap_m(g, a, b), 1.0, 1e-9);
    EXPECT_TRUE(is_near(g, a, b));
    EXPECT_TRUE(is_near(g, b, a));
  }
  EXPECT_NEAR(g.world()->centroid_distance_mm(g.index_of(947), g.index_of(946)), 6000, 1.0);
  EXPECT_NEAR(g.world()->centroid_distance_mm(g.index_of(946), g.index_of(945)), 6641, 1.0);
  EXPECT_NEAR(gap_m(g, 944, 937), 11.18, 0.005);
  EXPECT_NEAR(g.world()->centroid_distance_mm(g.index_of(944), g.index_of(937)), 25369, 2.0);
  EXPECT_TRUE(is_near(g, 944, 937));

  // With d = 0.5 m the 1 m gaps are out of reach; with d = 5 m the 11.18 m one is.
  const PlanningGraph tight = PlanningGraph::build(map.entities, {.near_radius_m = 0.5});
  EXPECT_FALSE(is_near(tight, 946, 945));
  const PlanningGraph five = PlanningGraph::build(map.entities, {.near_radius_m = 5});
  EXPECT_TRUE(is_near(five, 946, 945));
  EXPECT_FALSE(is_near(five, 944, 937));
  for (const planner::NearBuilding& n : five.world()->near_buildings(five.index_of(946))) {
    EXPECT_LE(n.distance_m, 5.0);
  }
}

TEST(PlanningGraphTest, DanglingNeighboursAreSkippedAndCounted) {
  EntityTable t;
  Entity a(1, urn::entity::kRoad);
  a.set(urn::prop::kX, 0);
  a.set(urn::prop::kY, 0);
  a.set(urn::prop::kEdges, std::vector<Edge>{{0, 0, 10, 0, 2}, {10, 0, 0, 10, 77}, {0, 10, 0, 0, 0}});
  Entity b(2, urn::entity::kBuilding);
  b.set(urn::prop::kX, 3000);
  b.set(urn::prop::kY, 4000);
  b.set(urn::prop::kBuildingAreaGround, 10);
  b.set(urn::prop::kEdges, std::vector<Edge>{{0, 0, 10, 0, 1}});
  t.insert(a);
  t.insert(b);
  const PlanningGraph g = PlanningGraph::build(t);
  EXPECT_EQ(g.stats().dangling_neighbours, 1u);
  EXPECT_EQ(g.stats().edges, 1u);
  EXPECT_DOUBLE_EQ(g.world()->edge_length_mm(g.index_of(1), g.index_of(2)), 5000);
  EXPECT_EQ(g.world()->vertex(g.index_of(2)).area_m2, 10);  // no total area: the ground area

  Entity nowhere(3, urn::entity::kRoad);
  t.insert(nowhere);
  EXPECT_THROW(PlanningGraph::build(t), std::invalid_argument);
}

TEST(PlanningGraphTest, SakaeGraphIsSymmetric) {
  RCRS_REQUIRE_SHARED(sakae_map_dir() / "map.gml");
  const GmlMap map = load_gml_map(sakae_map_dir() / "map.gml");
  const PlanningGraph g = PlanningGraph::build(map.entities, {.near_radius_m = 10});
  EXPECT_EQ(g.size(), 626 + 1182);
  EXPECT_EQ(g.world()->buildings().size(), 626u);
  EXPECT_EQ(g.stats().dangling_neighbours, 0u);
  expect_symmetric_with_centroid_lengths(g);
  for (int b : g.world()->buildings()) {
    for (const planner::NearBuilding& n : g.world()->near_buildings(b)) EXPECT_LE(n.distance_m, 10.0);
  }
}

}  // namespace
}  // namespace rcrs::map
