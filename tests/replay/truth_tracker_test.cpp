// The truth tracker: frame 0 whole, then only what changed; blockades appear, change and go.
#include <gtest/gtest.h>

#include "rcrs_protocol/urn.h"
#include "replay/truth_tracker.h"

namespace rcrs::replay {
namespace {

namespace u = rcrs::urn;

Entity building(EntityId id, int fieryness) {
  Entity e(id, u::entity::kBuilding);
  e.set(u::prop::kEdges, std::vector<Edge>{{0, 0, 1000, 0, 0}, {1000, 0, 1000, 1000, 0}, {1000, 1000, 0, 0, 0}});
  e.set(u::prop::kFieryness, fieryness);
  e.set(u::prop::kTemperature, 20);
  e.set(u::prop::kBuildingAreaTotal, 100);
  return e;
}

TEST(TruthTracker, KeepsOnlyChanges) {
  EntityTable world;
  world.insert(building(1, 0));
  world.insert(building(2, 0));
  Entity fb(10, u::entity::kFireBrigade);
  fb.set(u::prop::kPosition, 1);
  fb.set(u::prop::kX, 500);
  fb.set(u::prop::kY, 500);
  fb.set(u::prop::kWaterQuantity, 15000);
  world.insert(fb);
  Game g;
  TruthTracker tracker;
  tracker.start(world, g);
  ASSERT_EQ(g.areas.size(), 2u);
  EXPECT_EQ(g.areas[0].apexes, (std::vector<std::int32_t>{0, 0, 1000, 0, 1000, 1000}));
  EXPECT_EQ(g.initial_buildings.size(), 2u);
  ASSERT_EQ(g.initial_humans.size(), 1u);
  EXPECT_EQ(g.initial_humans[0].water, 15000);

  // Step 1: building 1 ignites; building 2 is in the change set with the same values; a blockade appears.
  ChangeSet s1;
  s1.changes.push_back({1, u::entity::kBuilding, {{u::prop::kFieryness, std::int32_t{1}}}});
  s1.changes.push_back({2, u::entity::kBuilding, {{u::prop::kFieryness, std::int32_t{0}}}});
  s1.changes.push_back({50, u::entity::kBlockade,
                        {{u::prop::kPosition, EntityId{1}},
                         {u::prop::kApexes, std::vector<std::int32_t>{0, 0, 10, 0, 10, 10}},
                         {u::prop::kRepairCost, std::int32_t{30}}}});
  world.apply(s1);
  Frame f1 = tracker.step(1, world, s1);
  ASSERT_EQ(f1.buildings.size(), 1u) << "an unchanged building in the change set is not repeated";
  EXPECT_EQ(f1.buildings[0], (BuildingState{1, 1, 20}));
  EXPECT_TRUE(f1.humans.empty());
  ASSERT_EQ(f1.blockades.size(), 1u);
  EXPECT_EQ(f1.blockades[0].repair_cost, 30);

  // Step 2: the brigade sprays (water changes), the blockade is cleared.
  ChangeSet s2;
  s2.changes.push_back({10, u::entity::kFireBrigade, {{u::prop::kWaterQuantity, std::int32_t{12000}}}});
  s2.deletes.push_back(50);
  world.apply(s2);
  Frame f2 = tracker.step(2, world, s2);
  EXPECT_TRUE(f2.buildings.empty());
  ASSERT_EQ(f2.humans.size(), 1u);
  EXPECT_EQ(f2.humans[0].water, 12000);
  EXPECT_EQ(f2.humans[0].x, 500);
  EXPECT_EQ(f2.blockades_gone, (std::vector<EntityId>{50}));
}

}  // namespace
}  // namespace rcrs::replay
