// District sampling: BFS order on a hand-drawn map, size, connectivity, induced subgraph, determinism; real
// maps when the shared data is there.
#include "experiments/district_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <set>
#include <stdexcept>

#include "planner/grid_world.h"
#include "sim_test_worlds.h"
#include "experiments/map_worlds.h"

namespace rcrs::experiments {
namespace {

using testing::building;
using testing::road;

/// Roads 0-1-2 in a row; buildings 3, 4 on road 0, 5, 6 on road 1, 7 on road 2:
///
///   3   4     5   6     7
///    \ /       \ /      |
///    (0) ----- (1) ---- (2)
/// A generated grid map of `buildings` buildings.
std::shared_ptr<planner::World> grid_map(int buildings, std::uint64_t seed) {
  planner::GridWorldSpec spec;
  spec.buildings = buildings;
  spec.seed = seed;
  return std::make_shared<planner::World>(planner::make_grid_world(spec));
}

std::shared_ptr<planner::World> comb_world() {
  auto w = std::make_shared<planner::World>();
  w->add_vertex(road(0, 0));
  w->add_vertex(road(100, 0));
  w->add_vertex(road(200, 0));
  w->add_vertex(building(-10, 20, 100));
  w->add_vertex(building(10, 20, 100));
  w->add_vertex(building(90, 20, 100));
  w->add_vertex(building(110, 20, 100));
  w->add_vertex(building(200, 20, 100, /*flammable=*/false));
  w->add_edge(0, 1);
  w->add_edge(1, 2);
  w->add_edge(0, 3);
  w->add_edge(0, 4);
  w->add_edge(1, 5);
  w->add_edge(1, 6);
  w->add_edge(2, 7);
  w->compute_near_buildings(50.0);
  return w;
}

void expect_induced(const planner::World& map, const District& d) {
  const planner::World& w = *d.world;
  ASSERT_EQ(static_cast<int>(d.map_vertex.size()), w.size());
  std::set<int> kept(d.map_vertex.begin(), d.map_vertex.end());
  EXPECT_EQ(kept.size(), d.map_vertex.size()) << "a map vertex kept twice";
  for (int v = 0; v < w.size(); ++v) {
    const int mv = d.map_vertex[static_cast<std::size_t>(v)];
    EXPECT_EQ(w.vertex(v).kind, map.vertex(mv).kind);
    EXPECT_DOUBLE_EQ(w.vertex(v).area_m2, map.vertex(mv).area_m2);
    EXPECT_EQ(w.vertex(v).flammable, map.vertex(mv).flammable);
    // Every district edge is a map edge of the same length ...
    for (const auto& n : w.neighbours(v)) {
      const int mn = d.map_vertex[static_cast<std::size_t>(n.vertex)];
      EXPECT_DOUBLE_EQ(map.edge_length_mm(mv, mn), n.length_mm) << "district edge " << v << "-" << n.vertex;
    }
    // ... and every map edge between two kept vertices is a district edge.
    int kept_map_neighbours = 0;
    for (const auto& n : map.neighbours(mv)) kept_map_neighbours += kept.count(n.vertex) ? 1 : 0;
    EXPECT_EQ(kept_map_neighbours, static_cast<int>(w.neighbours(v).size())) << "vertex " << v;
  }
  // Near lists follow the footprints: same distances as in the map.
  for (int b : w.buildings()) {
    for (const auto& nb : w.near_buildings(b)) {
      EXPECT_NEAR(nb.distance_m,
                  map.building_distance_m(d.map_vertex[static_cast<std::size_t>(b)],
                                          d.map_vertex[static_cast<std::size_t>(nb.vertex)]),
                  1e-9);
    }
  }
  EXPECT_EQ(check_connected(w), "");
}

TEST(DistrictSampler, GrowsBreadthFirstInDiscoveryOrder) {
  auto map = comb_world();
  const DistrictSampler sampler(map);
  // From building 3: 3, its road 0, then 0's neighbours 1 and 4, then 1's neighbours 2 and 5 (3rd building).
  EXPECT_EQ(sampler.grow_region(3, 3), (std::vector<int>{3, 0, 1, 4, 2, 5}));
  EXPECT_EQ(sampler.grow_region(3, 1), (std::vector<int>{3}));
  EXPECT_EQ(sampler.grow_region(7, 2), (std::vector<int>{7, 2, 1, 0, 5}));
  EXPECT_TRUE(sampler.grow_region(3, 6).empty()) << "the map has only 5 buildings";
}

TEST(DistrictSampler, InducedSubgraphKeepsEdgesAndRoadsReached) {
  auto map = comb_world();
  const DistrictSampler sampler(map);
  const std::vector<int> region = sampler.grow_region(3, 3);
  const District d = induced_district(*map, region);
  EXPECT_EQ(d.world->size(), 6);
  EXPECT_EQ(d.world->buildings().size(), 3u);
  EXPECT_DOUBLE_EQ(d.world->total_building_area_m2(), 300.0);
  expect_induced(*map, d);
  // District vertex 1 is map road 0: adjacent to map 1 (district 2), 3 (district 0), 4 (district 3).
  ASSERT_EQ(d.world->neighbours(1).size(), 3u);
  EXPECT_THROW(induced_district(*map, std::vector<int>{0, 0}), std::invalid_argument);
  EXPECT_THROW(induced_district(*map, std::vector<int>{42}), std::invalid_argument);
}

TEST(DistrictSampler, SampledDistrictsHaveTheSizeAndAreConnectedAndInduced) {
  auto map = grid_map(120, 7);
  const DistrictSampler sampler(map);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    const District d = sampler.sample(8, rng, 3);
    EXPECT_EQ(d.world->buildings().size(), 8u);
    EXPECT_TRUE(map->is_building(d.start_building));
    EXPECT_EQ(d.map_vertex.front(), d.start_building);
    expect_induced(*map, d);
  }
}

TEST(DistrictSampler, DeterministicForASeed) {
  auto map = grid_map(200, 3);
  const DistrictSampler sampler(map);
  auto draw = [&](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    return sampler.sample(10, rng).map_vertex;
  };
  EXPECT_EQ(draw(5), draw(5));
  std::set<std::vector<int>> distinct;
  for (std::uint64_t s = 1; s <= 10; ++s) distinct.insert(draw(s));
  EXPECT_GT(distinct.size(), 5u);
}

TEST(DistrictSampler, FailsWithAMessageWhenTheMapIsTooSmall) {
  auto map = comb_world();
  const DistrictSampler sampler(map);
  std::mt19937_64 rng(1);
  try {
    sampler.sample(6, rng, 0, 10);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("6 buildings"), std::string::npos) << e.what();
  }
  // Four flammable buildings only (7 is a refuge): asking for five flammable ones fails too.
  EXPECT_THROW(sampler.sample(5, rng, 5, 10), std::runtime_error);
  EXPECT_NO_THROW(sampler.sample(5, rng, 4, 10));
}

TEST(RandomInitialState, IgnitesDistinctFlammableBuildingsAndPlacesAgents) {
  auto map = comb_world();
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    const planner::State s = random_initial_state(*map, 3, 4, rng);
    EXPECT_EQ(s.validate(*map), "");
    const std::vector<int> fires = s.burning_vertices();
    ASSERT_EQ(fires.size(), 3u);
    for (int f : fires) {
      EXPECT_TRUE(map->is_building(f));
      EXPECT_TRUE(map->vertex(f).flammable) << "refuge 7 ignited";
    }
    ASSERT_EQ(s.agent_count(), 4);
    for (int a : s.agent_vertex) EXPECT_TRUE(map->valid(a));
  }
  std::mt19937_64 rng(1);
  EXPECT_THROW(random_initial_state(*map, 5, 1, rng), std::invalid_argument);
  // Determinism.
  std::mt19937_64 a(9), b(9);
  EXPECT_EQ(random_initial_state(*map, 2, 2, a).burning, random_initial_state(*map, 2, 2, b).burning);
}

TEST(DistrictSampler, GeneratedCityDistricts) {
  const MapWorld city = generated_map_world(default_generated_maps().front());
  ASSERT_GE(city.world->buildings().size(), 100u);
  const DistrictSampler sampler(city.world);
  std::mt19937_64 rng(11);
  for (int i = 0; i < 5; ++i) {
    const District d = sampler.sample(8, rng, 3);
    EXPECT_EQ(d.world->buildings().size(), 8u);
    expect_induced(*city.world, d);
  }
}

TEST(DistrictSampler, RcrsTestMapDistricts) {
  const std::filesystem::path dir = std::filesystem::path(RCRS_SHARED_DIR) / "rcrs-maps" / "test" / "map";
  if (!std::filesystem::exists(dir / "map.gml")) GTEST_SKIP() << "needs ../shared (rcrs-maps/test/map)";
  const MapWorld test = load_map_world("test", dir);
  EXPECT_EQ(test.world->buildings().size(), 37u);
  EXPECT_EQ(test.world->size(), 37 + 58);
  EXPECT_EQ(check_connected(*test.world), "");
  const DistrictSampler sampler(test.world);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    const District d = sampler.sample(8, rng, 3);
    EXPECT_EQ(d.world->buildings().size(), 8u);
    expect_induced(*test.world, d);
  }
}

}  // namespace
}  // namespace rcrs::experiments
