#include <gtest/gtest.h>

#include <cmath>

#include "planner/grid_world.h"
#include "planner/shortest_paths.h"
#include "planner/world.h"
#include "test_worlds.h"

namespace rcrs::planner {
namespace {

std::vector<PointMm> square(double x, double y, double side) {
  return {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
}

TEST(PolygonDistance, GapsOverlapAndContainment) {
  // Two 10 m squares with a 1 m gap (the calibration's rows of 50 m^2 buildings).
  EXPECT_NEAR(polygon_distance_mm(square(0, 0, 10000), square(11000, 0, 10000)), 1000.0, 1e-9);
  // Diagonal offset: corner-to-corner distance sqrt(3^2 + 4^2) m.
  EXPECT_NEAR(polygon_distance_mm(square(0, 0, 10000), square(13000, 14000, 10000)), 5000.0, 1e-9);
  EXPECT_EQ(polygon_distance_mm(square(0, 0, 10000), square(5000, 5000, 10000)), 0.0);  // overlap
  EXPECT_EQ(polygon_distance_mm(square(0, 0, 10000), square(2000, 2000, 1000)), 0.0);   // contained
  EXPECT_THROW(polygon_distance_mm({}, square(0, 0, 1)), std::invalid_argument);
}

TEST(World, EdgesAreUndirectedSortedAndKeepTheShorterLength) {
  World w;
  for (int i = 0; i < 3; ++i) {
    w.add_vertex(Vertex{VertexKind::kRoad, {i * 1000.0, 0}, 0, {}, true});
  }
  w.add_edge(0, 2, 5000);
  w.add_edge(0, 1);  // centroid distance: 1000 mm
  w.add_edge(2, 0, 3000);
  ASSERT_EQ(w.neighbours(0).size(), 2u);
  EXPECT_EQ(w.neighbours(0)[0].vertex, 1);
  EXPECT_DOUBLE_EQ(w.edge_length_mm(0, 1), 1000.0);
  EXPECT_DOUBLE_EQ(w.edge_length_mm(2, 0), 3000.0);
  EXPECT_FALSE(w.adjacent(1, 2));
  EXPECT_THROW(w.add_edge(0, 0), std::invalid_argument);
  EXPECT_THROW(w.add_edge(0, 7), std::invalid_argument);
}

TEST(World, NearBuildingsUseFootprintDistanceWithinTheRadius) {
  World w;
  auto add = [&](double x, double area) {
    Vertex v;
    v.kind = VertexKind::kBuilding;
    v.footprint = square(x, 0, 10000);
    v.centroid = {x + 5000, 5000};
    v.area_m2 = area;
    return w.add_vertex(v);
  };
  const int a = add(0, 100);
  const int b = add(11000, 100);   // 1 m gap
  const int c = add(32200, 100);   // 11.2 m gap to b (the calibration's 937 -> 944 jump)
  const int d = add(200000, 100);  // far away
  w.compute_near_buildings(15.0);
  ASSERT_EQ(w.near_buildings(b).size(), 2u);
  EXPECT_EQ(w.near_buildings(b)[0].vertex, a);
  EXPECT_NEAR(w.near_buildings(b)[0].distance_m, 1.0, 1e-9);
  EXPECT_EQ(w.near_buildings(b)[1].vertex, c);
  EXPECT_NEAR(w.near_buildings(b)[1].distance_m, 11.2, 1e-9);
  EXPECT_TRUE(w.near_buildings(d).empty());
  EXPECT_EQ(w.near_buildings(a).size(), 1u);  // c is 22.2 m from a
  EXPECT_DOUBLE_EQ(w.total_building_area_m2(), 400.0);
  EXPECT_EQ(w.building_slot(c), 2);
}

TEST(GridWorld, SizesAreDeterministicAndConnected) {
  GridWorldSpec spec;
  spec.buildings = 37;
  const World w1 = make_grid_world(spec);
  const World w2 = make_grid_world(spec);
  ASSERT_EQ(w1.size(), w2.size());
  EXPECT_EQ(static_cast<int>(w1.buildings().size()), 37);
  for (int b : w1.buildings()) {
    EXPECT_DOUBLE_EQ(w1.vertex(b).area_m2, w2.vertex(b).area_m2);
  }
  const ShortestPaths sp = dijkstra(w1, 0);
  for (int v = 0; v < w1.size(); ++v) {
    EXPECT_LT(sp.distance[static_cast<std::size_t>(v)], kUnreachable) << v;
  }
  // Buildings in a block are 6 m apart (40 m blocks, 14 m squares): all have near buildings.
  for (int b : w1.buildings()) {
    EXPECT_FALSE(w1.near_buildings(b).empty());
  }
  const World district = make_district(8, 30, 3);
  EXPECT_EQ(district.size(), 30);
  EXPECT_EQ(district.buildings().size(), 8u);
  EXPECT_THROW(make_district(40, 30, 3), std::invalid_argument);
}

TEST(GridWorld, RandomStateHasDistinctFiresAndWaterNeeds) {
  GridWorldSpec spec;
  spec.buildings = 20;
  spec.non_flammable_fraction = 0.1;
  const World w = make_grid_world(spec);
  int refuges = 0;
  for (int b : w.buildings()) {
    refuges += w.vertex(b).flammable ? 0 : 1;
  }
  EXPECT_EQ(refuges, 2);
  const State s = make_random_state(w, 5, 6, 42, true);
  EXPECT_EQ(s.validate(w), "");
  EXPECT_EQ(s.burning_vertices().size(), 6u);
  for (int b : s.burning_vertices()) {
    EXPECT_TRUE(w.vertex(b).flammable);
    EXPECT_NEAR(s.need(b), 3000.0 * w.vertex(b).area_m2 / 200.0, 1e-9);
  }
  EXPECT_THROW(make_random_state(w, 1, 19, 1), std::invalid_argument);
}

TEST(ShortestPaths, DijkstraAndIncrementalAgree) {
  using testing::road;
  // 0 -1- 1 -1- 2 and a 3 m shortcut 0-2 that loses to the 2 m way round; 3 is disconnected.
  auto w = testing::drawn_world({road(0, 0), road(1, 0), road(2, 0), road(9, 9)}, {{0, 1}, {1, 2}, {0, 2}},
                                50, {1, 1, 3});
  const ShortestPaths sp = dijkstra(*w, 0);
  EXPECT_DOUBLE_EQ(sp.distance[2], 2000.0);
  EXPECT_EQ(sp.path_to(2), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(sp.first_step_to(2), 1);
  EXPECT_EQ(sp.first_step_to(3), -1);
  IncrementalDijkstra inc(*w);
  inc.reset(0);
  EXPECT_EQ(inc.next(), 0);
  EXPECT_EQ(inc.next(), 1);
  EXPECT_EQ(inc.next(), 2);
  EXPECT_EQ(inc.next(), -1);
  EXPECT_EQ(inc.first_step_to(2), 1);
  inc.reset(2);
  EXPECT_EQ(inc.next(), 2);
  EXPECT_EQ(inc.next(), 1);
  EXPECT_DOUBLE_EQ(inc.distance(1), 1000.0);
}

}  // namespace
}  // namespace rcrs::planner
