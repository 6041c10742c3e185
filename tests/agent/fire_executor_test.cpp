#include "agent/fire_executor.h"

#include <gtest/gtest.h>

#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

constexpr int kMaxSum = planner::kRcrsWaterPerAgentStep;  // fire.extinguish.max-sum

using testing::blockade_around;
using testing::blockade_on;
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
  FireExecutor ex(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{});
  f.place(1, 0, 0, 15000);
  auto a = ex.act(f.world, 102, 0);  // (20 m, 15 m): 25 m away
  ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
  EXPECT_EQ(a.target, 102);
  EXPECT_EQ(a.water, kMaxSum);
  f.place(1, 0, 0, 1200);
  ex = FireExecutor(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{0.0, 0.9, 0.9, 18000});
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
  FireExecutor ex(&f.router, FireRules{kMaxSum, 20000, 15000}, ExecutorSettings{});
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
  FireExecutor ex(&f.router, FireRules{kMaxSum, 30000, 15000}, ExecutorSettings{0.25, 0.9, 0.9, 18000});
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

TEST(FireExecutor, AMoveWithoutProgressIsReroutedThenTheBrigadeSpraysWhatIsInRange) {
  Fixture f;
  FireExecutor ex(&f.router, FireRules{kMaxSum, 20000, 15000}, ExecutorSettings{});
  ChangeSet cs;
  cs.changes = {see_building(101, 1), see_building(105, 1)};
  f.world.apply_sense(3, cs);
  f.place(1, 0, 0, 15000, 3);
  // Only 105 is in the team's plan: 101, in range, is left to others while the way is open.
  const std::vector<EntityId> planned{105};
  auto a = ex.act(f.world, 105, 0, planned);  // (80 m, 15 m): out of the 20 m range, go along the roads
  ASSERT_EQ(a.kind, FireAction::Kind::kMove);
  ASSERT_GE(a.path.size(), 2u);
  EXPECT_EQ(a.path[1], 2);
  // The kernel accepted the move but the brigade did not budge (a blockade): road 2 is avoided, and as the
  // chain has no other way the brigade puts water on the fire within its range instead.
  f.place(1, 0, 0, 15000, 4);
  a = ex.act(f.world, 105, 0, planned);
  EXPECT_EQ(ex.stuck_moves(), 1);
  EXPECT_EQ(ex.blocked_areas(4), 1u);
  ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
  EXPECT_EQ(a.target, 101);
  EXPECT_EQ(a.why, "extinguish in range (target unreachable)");
  // Twenty cycles later the memory has faded and the road is tried again.
  cs.changes = {see_building(101, 1), see_building(105, 1)};
  f.world.apply_sense(30, cs);
  f.place(1, 0, 0, 15000, 30);
  a = ex.act(f.world, 105, 0, planned);
  ASSERT_EQ(a.kind, FireAction::Kind::kMove);
  EXPECT_EQ(a.path[1], 2);
}

TEST(FireExecutor, AFireInRangeIsSprayedBeforeWalkingToTheTarget) {
  Fixture f;
  FireExecutor ex(&f.router, FireRules{kMaxSum, 30000, 15000}, ExecutorSettings{});
  ChangeSet cs;
  cs.changes = {see_building(101, 1), see_building(102, 2), see_building(105, 1)};
  f.world.apply_sense(3, cs);
  f.place(1, 0, 0, 15000, 3);
  // 101 (fieryness 1, 15 m) and 102 (2, 25 m) are in the 30 m range, the target 105 (81 m) is not: the cheapest in range first.
  auto a = ex.act(f.world, 105, 0);
  ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
  EXPECT_EQ(a.target, 101);
  EXPECT_EQ(a.why, "extinguish in range");
  // With a plan that covers only 102 and 105, 102 is sprayed.
  a = ex.act(f.world, 105, 0, {102, 105});
  ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
  EXPECT_EQ(a.target, 102);
  // Old news is not acted on: ten cycles later, with nothing seen since, the brigade walks to its target.
  f.place(1, 3000, 0, 15000, 13);
  a = ex.act(f.world, 105, 0);
  EXPECT_EQ(a.kind, FireAction::Kind::kMove);
}

TEST(FireExecutor, WithFiniteWaterOnlyAPlannedFireInRangeGetsWater) {
  // No refuge or hydrant: the plan left 101 (in range) out on purpose, so an empty plan sprays nothing in
  // passing; a plan that has 101 does. With a refuge every fire in range is sprayed, as above.
  for (const bool refuge : {false, true}) {
    Fixture f(refuge);
    FireExecutor ex(&f.router, FireRules{kMaxSum, 30000, 15000}, ExecutorSettings{});
    ChangeSet cs;
    cs.changes = {see_building(101, 1)};
    f.world.apply_sense(3, cs);
    f.place(1, 0, 0, 15000, 3);
    const FireAction none = ex.act(f.world, 0, 0);
    if (refuge) {
      ASSERT_EQ(none.kind, FireAction::Kind::kExtinguish);
      EXPECT_EQ(none.target, 101);
    } else {
      EXPECT_NE(none.kind, FireAction::Kind::kExtinguish);
    }
    const FireAction planned = ex.act(f.world, 0, 0, {101});
    ASSERT_EQ(planned.kind, FireAction::Kind::kExtinguish) << refuge;
    EXPECT_EQ(planned.target, 101);
    EXPECT_EQ(planned.why, "extinguish in range");
  }
}

TEST(FireExecutor, AFireSprayedSinceItWasLastSeenWaitsForAFreshSighting) {
  for (const bool sprayed : {false, true}) {
    SCOPED_TRACE(sprayed ? "sprayed at cycle 3" : "not sprayed");
    Fixture f(false);
    FireExecutor ex(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{});
    ChangeSet cs;
    cs.changes = {see_self(301, 1, 0, 0, 15000), see_building(102, 1)};
    f.world.apply_sense(3, cs);
    if (sprayed) f.world.note_own_spray(Spray{102, 3000});
    // Cycle 4: 102 was seen burning a cycle ago. Unsprayed since, it gets water; sprayed since, it may be
    // out already, so no blind water.
    f.place(1, 0, 0, sprayed ? 12000 : 15000, 4);
    auto a = ex.act(f.world, 0, 0, {102});
    if (!sprayed) {
      ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
      EXPECT_EQ(a.target, 102);
      EXPECT_EQ(a.why, "extinguish in range");
      continue;
    }
    EXPECT_NE(a.kind, FireAction::Kind::kExtinguish);
    // Seen burning again: water again.
    cs.changes = {see_self(301, 1, 0, 0, 12000), see_building(102, 1)};
    f.world.apply_sense(5, cs);
    a = ex.act(f.world, 0, 0, {102});
    ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
    EXPECT_EQ(a.target, 102);
  }
}

TEST(FireExecutor, AHeldTargetInRangeWaitsAndIsNotSprayedInPassing) {
  Fixture f(false);
  FireExecutor ex(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{});
  ChangeSet cs;
  cs.changes = {see_self(301, 1, 0, 0, 15000), see_building(102, 1)};
  f.world.apply_sense(3, cs);
  auto a = ex.act(f.world, 102, 0, {102}, {102});  // target in range, held: wait
  EXPECT_EQ(a.kind, FireAction::Kind::kRest);
  EXPECT_EQ(a.why, "hold (crew assembling)");
  a = ex.act(f.world, 105, 0, {102, 105}, {102});  // on the way to 105: the held 102 is not sprayed in passing
  EXPECT_NE(a.kind, FireAction::Kind::kExtinguish);
  a = ex.act(f.world, 102, 0, {102}, {});  // not held: water
  ASSERT_EQ(a.kind, FireAction::Kind::kExtinguish);
  EXPECT_EQ(a.target, 102);
}

TEST(FireExecutor, ABuriedBrigadeRests) {
  Fixture f;
  FireExecutor ex(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{});
  ChangeSet cs;
  EntityChange me = see_self(301, 1, 0, 0, 15000);
  me.properties.push_back(Property{urn::prop::kBuriedness, 20});
  cs.changes = {me, see_building(102, 1)};
  f.world.apply_sense(3, cs);
  const auto a = ex.act(f.world, 102, 0);
  EXPECT_EQ(a.kind, FireAction::Kind::kRest);
  EXPECT_EQ(a.why, "buried");
}

TEST(WorldModelBlockades, CoverIsTheBlockedShareOfTheRoad) {
  // A 10 m x 10 m road with a 5 m x 10 m blockade on it: half covered.
  Entity road(50, urn::entity::kRoad);
  road.set(urn::prop::kX, 5000);
  road.set(urn::prop::kY, 5000);
  road.set(urn::prop::kEdges, std::vector<Edge>{{0, 0, 10000, 0, 0},
                                                {10000, 0, 10000, 10000, 0},
                                                {10000, 10000, 0, 10000, 0},
                                                {0, 10000, 0, 0, 0}});
  Entity fb = testing::make_brigade(301, 50, 1000, 1000, 15000);
  WorldModel w(301, {road, fb});
  EXPECT_EQ(w.blockade_cover(50), 0.0);
  ChangeSet cs;
  EntityChange blk;
  blk.id = 900;
  blk.urn = urn::entity::kBlockade;
  blk.properties.push_back(Property{urn::prop::kPosition, 50});
  blk.properties.push_back(Property{urn::prop::kApexes, std::vector<std::int32_t>{0, 0, 5000, 0, 5000, 10000, 0, 10000}});
  EntityChange r;
  r.id = 50;
  r.urn = urn::entity::kRoad;
  r.properties.push_back(Property{urn::prop::kBlockades, std::vector<std::int32_t>{900}});
  cs.changes = {blk, r};
  w.apply_sense(3, cs);
  EXPECT_NEAR(w.blockade_cover(50), 0.5, 1e-9);
  EXPECT_EQ(w.blocked_road_count(), 1u);
  // Cleared: the blockade is deleted and the road lists none.
  ChangeSet cleared;
  EntityChange r2;
  r2.id = 50;
  r2.urn = urn::entity::kRoad;
  r2.properties.push_back(Property{urn::prop::kBlockades, std::vector<std::int32_t>{}});
  cleared.changes = {r2};
  cleared.deletes = {900};
  w.apply_sense(4, cleared);
  EXPECT_EQ(w.blockade_cover(50), 0.0);
}

TEST(WorldModelBlockades, ABrigadeInsideABlockadeOfItsRoadIsTrapped) {
  Fixture f(false);  // brigade 301 on road 1 at (0, 0)
  f.place(1, 0, 0, 15000, 3);
  EXPECT_FALSE(f.world.self_trapped());
  // A blockade on its road that does not hold its position: not trapped.
  f.world.apply_sense(4, blockade_on(1, 900, {2000, -3000, 8000, -3000, 8000, 3000, 2000, 3000}));
  EXPECT_FALSE(f.world.self_trapped());
  // One around its position: trapped. It can still spray, so it is neither immobile nor out of the plan.
  f.world.apply_sense(5, blockade_around(1, 901, 0, 0));
  EXPECT_TRUE(f.world.self_trapped());
  EXPECT_FALSE(f.world.self_immobile());
  EXPECT_EQ(f.world.active_brigades(), std::vector<EntityId>{301});
  // Moved off it (the same blockade, another road): free.
  f.place(2, 20000, 0, 15000, 6);
  EXPECT_FALSE(f.world.self_trapped());
  // Back on road 1, after the blockade was cleared: free.
  ChangeSet cleared;
  EntityChange r;
  r.id = 1;
  r.urn = urn::entity::kRoad;
  r.properties.push_back(Property{urn::prop::kBlockades, std::vector<std::int32_t>{}});
  cleared.changes = {r, see_self(301, 1, 0, 0, 15000)};
  cleared.deletes = {901};
  f.world.apply_sense(7, cleared);
  EXPECT_FALSE(f.world.self_trapped());
}

/// Brigade 301 on road 1 at (0, 0) with `water` at cycle 3, inside a blockade when `trapped`.
void place_maybe_trapped(Fixture& f, int water, bool trapped) {
  f.place(1, 0, 0, water, 3);
  if (trapped) f.world.apply_sense(3, blockade_around(1, 901, 0, 0));
}

TEST(FireExecutor, InsideABlockadeItNeverTriesAMove) {
  // The target 105 is 81 m away, out of the 50 m range. A free brigade walks there (or to its search goal, or
  // to the refuge to refill); one inside a blockade, which traffic3 would not move, sprays a planned fire in
  // range if there is one and otherwise rests.
  for (const bool trapped : {false, true}) {
    SCOPED_TRACE(trapped ? "inside a blockade" : "free");
    Fixture f(false);
    FireExecutor ex(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{});
    place_maybe_trapped(f, 15000, trapped);
    ChangeSet cs;
    cs.changes = {see_building(102, 1), see_building(105, 1)};
    f.world.apply_sense(3, cs);
    const FireAction target = ex.act(f.world, 105, 0, {105});
    EXPECT_EQ(target.kind, trapped ? FireAction::Kind::kRest : FireAction::Kind::kMove);
    FireExecutor searching(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{});
    EXPECT_EQ(searching.act(f.world, 0, 106, {105}).kind,
              trapped ? FireAction::Kind::kRest : FireAction::Kind::kMove);
    // 102 (25 m) in the plan: sprayed either way.
    FireExecutor planned(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{});
    const FireAction in_range = planned.act(f.world, 105, 0, {102, 105});
    ASSERT_EQ(in_range.kind, FireAction::Kind::kExtinguish);
    EXPECT_EQ(in_range.target, 102);
  }
  // With a refuge, low water: a free brigade goes to refill, a trapped one stays.
  for (const bool trapped : {false, true}) {
    SCOPED_TRACE(trapped ? "refill, inside a blockade" : "refill, free");
    Fixture f(true);
    FireExecutor ex(&f.router, FireRules{kMaxSum, 50000, 15000}, ExecutorSettings{});
    place_maybe_trapped(f, 0, trapped);
    EXPECT_EQ(ex.act(f.world, 0, 0).kind, trapped ? FireAction::Kind::kRest : FireAction::Kind::kMove);
  }
}

}  // namespace
}  // namespace rcrs::agent
