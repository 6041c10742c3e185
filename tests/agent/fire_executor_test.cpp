#include "agent/fire_executor.h"

#include <gtest/gtest.h>

#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

using testing::chain_world;
using testing::see_building;
using testing::see_self;

struct Fixture {
  explicit Fixture(bool refuge = true, int water = 15000) : world(301, chain_world(1, refuge, true, water)) {
    for (const auto& [id, e] : world.table().entities()) table.insert(e);
    router = AreaRouter(table);
  }
  void place(EntityId area, int x, int y, int water, int t = 3) {
    ChangeSet cs;
    cs.changes = {see_self(301, area, x, y, water)};
    world.apply_sense(t, cs);
  }
  WorldModel world;
  EntityTable table;
  AreaRouter router;
};

TEST(FireExecutor, ExtinguishesInRangeWithMinOfMaxSumAndTank) {
  Fixture f;
  FireExecutor ex(&f.router, FireRules{3000, 50000, 15000}, ExecutorSettings{});
  f.place(1, 0, 0, 15000);
  auto a = ex.act(f.world, 102, 0);  // (20 m, 15 m): 25 m away
  ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
  EXPECT_EQ(a.target, 102);
  EXPECT_EQ(a.water, 3000);
  f.place(1, 0, 0, 1200);
  ex = FireExecutor(&f.router, FireRules{3000, 50000, 15000}, ExecutorSettings{0.0, 0.9, 0.9, 18000});
  a = ex.act(f.world, 102, 0);
  ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
  EXPECT_EQ(a.water, 1200);  // min(max-sum, tank)
}

TEST(FireExecutor, RangeIsExactOnTheCentroidDistance) {
  Fixture f;
  f.place(1, 0, 0, 15000);
  // Building 103 at (40 m, 15 m): distance² = 40000² + 15000² = 1.825e9 → 42720 mm.
  EXPECT_TRUE(in_extinguish_range(f.world, {0, 0}, 103, 42721));
  EXPECT_FALSE(in_extinguish_range(f.world, {0, 0}, 103, 42720));
  EXPECT_FALSE(in_extinguish_range(f.world, {0, 0}, 3, 1000000));  // a road is never a target
}

TEST(FireExecutor, MovesIntoRangeAlongRoads) {
  Fixture f;
  FireExecutor ex(&f.router, FireRules{3000, 20000, 15000}, ExecutorSettings{});
  f.place(1, 0, 0, 15000);
  const auto a = ex.act(f.world, 105, 0);  // (80 m, 15 m)
  ASSERT_EQ(a.kind, FireAction::Kind::kMove);
  ASSERT_GE(a.path.size(), 2u);
  EXPECT_EQ(a.path.front(), 1);
  // The path ends on the only road within 0.9 × 20 m of 105: road 5 at (80 m, 0), 15 m away.
  EXPECT_EQ(a.path.back(), 5);
  for (std::size_t i = 0; i + 1 < a.path.size(); ++i) EXPECT_EQ(a.path[i + 1], a.path[i] + 1);
}

TEST(FireExecutor, NeverExtinguishesWithoutWaterOrANonBuilding) {
  Fixture f(false);
  FireExecutor ex(&f.router, FireRules{}, ExecutorSettings{});
  f.place(1, 0, 0, 0);
  EXPECT_NE(ex.act(f.world, 101, 0).kind, FireAction::Kind::kExtinguish);
  f.place(1, 0, 0, 15000);
  EXPECT_NE(ex.act(f.world, 2, 0).kind, FireAction::Kind::kExtinguish);
}

TEST(FireExecutor, RefillsAtTheRefugeAndRestsUntilFull) {
  Fixture f;
  FireExecutor ex(&f.router, FireRules{3000, 30000, 15000}, ExecutorSettings{0.25, 0.9, 0.9, 18000});
  f.place(1, 0, 0, 1000);
  auto a = ex.act(f.world, 0, 0);
  ASSERT_EQ(a.kind, FireAction::Kind::kMove);
  EXPECT_EQ(a.path.back(), 200);
  EXPECT_TRUE(ex.refilling());
  f.place(200, 120000, 15000, 6000, 4);
  a = ex.act(f.world, 106, 0);  // 106 at (100 m, 15 m): in range from the refuge → water while refilling
  EXPECT_EQ(a.kind, FireAction::Kind::kExtinguish);
  a = ex.act(f.world, 0, 0);
  EXPECT_EQ(a.kind, FireAction::Kind::kRest);
  EXPECT_EQ(a.why, "refill");
  f.place(200, 120000, 15000, 14000, 5);
  EXPECT_EQ(ex.act(f.world, 0, 0).kind, FireAction::Kind::kRest);
  f.place(200, 120000, 15000, 15000, 6);
  EXPECT_FALSE((ex.act(f.world, 0, 0), ex.refilling()));
}

TEST(FireExecutor, SearchesTowardsAGoal) {
  Fixture f;
  FireExecutor ex(&f.router, FireRules{}, ExecutorSettings{});
  f.place(1, 0, 0, 15000);
  const auto a = ex.act(f.world, 0, 106);
  ASSERT_EQ(a.kind, FireAction::Kind::kMove);
  EXPECT_EQ(a.why, "search");
}

}  // namespace
}  // namespace rcrs::agent
