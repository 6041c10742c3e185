// Unit tests of the mini kernel's socket-free core on a hand-made row world (kernel_test_world.h).
#include "mini_kernel/kernel_engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "kernel_test_world.h"
#include "rcrs_protocol/urn.h"
#include "rcrs_test/sense_lookup.h"

namespace rcrs::kernel {
namespace {

namespace u = rcrs::urn;
using test::row_world;

KernelConfig test_config() {
  KernelConfig c;
  c.set("fire-model.burn-variance", "0");
  return c;
}

/// Runs one step with the given commands (each from its own AgentID's connection).
StepReport step(KernelEngine& k, std::vector<Message> cmds) {
  k.begin_step();
  std::vector<KernelCommand> kc;
  for (auto& m : cmds) {
    EntityId from = 0;
    std::visit(
        [&](const auto& c) {
          if constexpr (requires { c.agent_id; }) from = c.agent_id;
        },
        m);
    kc.push_back({from, std::move(m)});
  }
  return k.end_step(kc);
}

using rcrs::test::change_of;
using rcrs::test::prop_of;

TEST(KernelEngine, ClaimsInScenarioOrderAndRunsOut) {
  KernelEngine k(row_world(), test_config());
  EXPECT_EQ(k.claim({u::entity::kFireBrigade}), 500);
  EXPECT_EQ(k.claim({u::entity::kFireBrigade}), 501);
  EXPECT_EQ(k.claim({u::entity::kFireStation, u::entity::kFireBrigade}), 600);
  EXPECT_EQ(k.claim({u::entity::kFireStation, u::entity::kFireBrigade}), 502);
  EXPECT_EQ(k.claim({u::entity::kFireBrigade}), std::nullopt);
  k.release(501);
  EXPECT_EQ(k.claim({u::entity::kFireBrigade}), 501);
}

TEST(KernelEngine, ConnectOkHidesHiddenPropertiesAndFiltersConfig) {
  KernelEngine k(row_world(), test_config());
  KAConnectOK ok = k.connect_ok(500, 7);
  EXPECT_EQ(ok.request_id, 7);
  EXPECT_EQ(ok.agent_id, 500);
  EXPECT_EQ(ok.config.size(), 35u);
  EXPECT_EQ(ok.config.get_string("scenario.agents.fb"), "3");
  EXPECT_EQ(ok.config.get_string("scenario.agents.fs"), "1");
  EXPECT_FALSE(ok.config.contains("kernel.timesteps"));
  bool saw_self = false, saw_other = false, saw_building = false;
  for (const Entity& e : ok.entities) {
    if (e.id() == 500) {
      saw_self = true;
      EXPECT_EQ(e.water(), 15000);
      EXPECT_TRUE(e.is_defined(u::prop::kPositionHistory));
      EXPECT_TRUE(e.is_defined(u::prop::kTravelDistance));
    } else if (e.id() == 501) {
      saw_other = true;
      EXPECT_EQ(e.properties().size(), 4u);  // X, Y, POSITION, WATER_QUANTITY
      EXPECT_FALSE(e.find(u::prop::kHp));
    } else if (e.id() == 101) {
      saw_building = true;
      EXPECT_FALSE(e.find(u::prop::kFieryness));
      EXPECT_FALSE(e.find(u::prop::kIgnition));
      EXPECT_FALSE(e.find(u::prop::kTemperature));
      EXPECT_FALSE(e.find(u::prop::kBrokenness));
      EXPECT_TRUE(e.is_defined(u::prop::kBuildingAreaTotal));
    }
  }
  EXPECT_TRUE(saw_self && saw_other && saw_building);
}

TEST(KernelEngine, SenseIsSnapshotWithinRangeAndSelf) {
  KernelEngine k(row_world(), test_config());
  k.begin_step();
  KASense s = k.sense(500);
  EXPECT_EQ(s.time, 1);
  const EntityChange* self = change_of(s, 500);
  ASSERT_NE(self, nullptr);
  EXPECT_NE(prop_of(*self, u::prop::kWaterQuantity), nullptr);
  EXPECT_EQ(prop_of(*self, u::prop::kTravelDistance), nullptr);
  // Road 3 (outline 15 m away) seen, far road 9 (130 m) not; brigade 501 (same spot) seen with rounded HP.
  EXPECT_NE(change_of(s, 3), nullptr);
  EXPECT_EQ(change_of(s, 9), nullptr);
  const EntityChange* other = change_of(s, 501);
  ASSERT_NE(other, nullptr);
  EXPECT_EQ(prop_of(*other, u::prop::kWaterQuantity), nullptr);
  // TEMPERATURE undefined at t = 1 on buildings.
  const EntityChange* b = change_of(s, 101);
  ASSERT_NE(b, nullptr);
  const Property* temp = prop_of(*b, u::prop::kTemperature);
  ASSERT_NE(temp, nullptr);
  EXPECT_FALSE(temp->defined());
  EXPECT_EQ(k.sense(502).updates.changes.size(), 5u);  // roads 6..9 (outlines 0..25 m away) and self
}

TEST(KernelEngine, FiltersWrongTimeFrozenAndSecondAction) {
  KernelEngine k(row_world(), test_config());
  // t = 1, 2 < ignoreuntil 3: everything dropped.
  step(k, {AKMove{.agent_id = 500, .time = 1, .path = {1, 2}},
           AKSubscribe{.agent_id = 500, .time = 1, .channels = {1}}});
  EXPECT_EQ(k.counters().count(reason::kFrozen), 2);
  EXPECT_EQ(k.world().find(500)->position(), 1);
  step(k, {AKRest{.agent_id = 500, .time = 1}});  // wrong time at t = 2
  EXPECT_EQ(k.counters().count(reason::kWrongTime), 1);
  // t = 3: first action kept, the second ignored; Speak is not an action.
  step(k, {AKMove{.agent_id = 500, .time = 3, .path = {1, 2}}, AKRest{.agent_id = 500, .time = 3},
           AKSpeak{.agent_id = 500, .time = 3, .channel = 0, .message = {'h', 'i'}}});
  EXPECT_EQ(k.counters().count(reason::kExtraAction), 1);
  EXPECT_EQ(k.world().find(500)->position(), 2);
  // Commands carrying another agent's id on this connection are dropped.
  k.begin_step();
  k.end_step({KernelCommand{500, AKRest{.agent_id = 501, .time = 4}}});
  EXPECT_EQ(k.counters().count(reason::kWrongAgent), 1);
}

TEST(KernelEngine, ExtinguishValidatedAsSection10_1) {
  KernelEngine k(row_world({101}), test_config());
  step(k, {});
  step(k, {});
  k.set_water(501, 2000);
  step(k, {AKExtinguish{.agent_id = 500, .time = 3, .target = 101, .water = 3001},    // over max-sum
           AKExtinguish{.agent_id = 501, .time = 3, .target = 101, .water = 2500},    // over tank
           AKExtinguish{.agent_id = 502, .time = 3, .target = 101, .water = 1000}});  // out of range (130 m)
  EXPECT_EQ(k.counters().count(reason::kExtinguishOverMaxSum), 1);
  EXPECT_EQ(k.counters().count(reason::kExtinguishOverTank), 1);
  EXPECT_EQ(k.counters().count(reason::kExtinguishOutOfRange), 1);
  step(k,
       {AKExtinguish{.agent_id = 500, .time = 4, .target = 2, .water = 1000},      // a road
        AKExtinguish{.agent_id = 501, .time = 4, .target = 99999, .water = 1000},  // unknown id
        AKExtinguish{.agent_id = 502, .time = 4, .target = 101, .water = -5}});    // negative, but far: range
  EXPECT_EQ(k.counters().count(reason::kExtinguishNotBuilding), 2);
  EXPECT_EQ(k.world().find(500)->water(), 15000);
  auto rep = step(k, {AKExtinguish{.agent_id = 500, .time = 5, .target = 101, .water = 3000}});
  EXPECT_EQ(rep.extinguishes_accepted, 1);
  EXPECT_EQ(k.world().find(500)->water(), 12000);
  // Tank and water in the next sense.
  k.begin_step();
  const KASense sensed = k.sense(500);
  const EntityChange* self = change_of(sensed, 500);
  ASSERT_NE(self, nullptr);
  EXPECT_EQ(std::get<std::int32_t>(prop_of(*self, u::prop::kWaterQuantity)->value), 12000);
}

TEST(KernelEngine, RefillAtRefugeAndLowestIdOnHydrant) {
  KernelEngine k(row_world(), test_config());
  k.set_water(500, 1000);
  k.set_water(501, 1000);
  k.place(500, 103);  // refuge
  step(k, {});
  EXPECT_EQ(k.world().find(500)->water(), 2500);
  k.place(500, 4);  // hydrant: both there, only 500 (lowest id) refilled
  k.place(501, 4);
  step(k, {});
  EXPECT_EQ(k.world().find(500)->water(), 2900);
  EXPECT_EQ(k.world().find(501)->water(), 1000);
  k.set_water(500, 15000);
  k.place(500, 103);
  step(k, {});
  EXPECT_EQ(k.world().find(500)->water(), 15000);  // capped at the maximum
}

TEST(KernelEngine, MoveAlongPassableEdgesBoundedPerStep) {
  KernelEngine k(row_world(), test_config());
  step(k, {});
  step(k, {});
  // Not adjacent: 1 → 3 rejected, agent stays.
  step(k, {AKMove{.agent_id = 500, .time = 3, .path = {1, 3}}});
  EXPECT_EQ(k.counters().count(reason::kMoveInvalidPath), 1);
  EXPECT_EQ(k.world().find(500)->position(), 1);
  // Along the row to road 5 (40 m of centroid path): 40 m per step reaches road 5's centroid.
  step(k, {AKMove{.agent_id = 500, .time = 4, .path = {1, 2, 3, 4, 5}}});
  EXPECT_EQ(k.world().find(500)->position(), 5);
  EXPECT_EQ(k.world().find(500)->x(), 45000);
  EXPECT_EQ(k.world().find(500)->get_int(u::prop::kTravelDistance), 40000);
  // A destination with an empty path is rejected.
  step(k, {AKMove{.agent_id = 500, .time = 5, .path = {}, .destination_x = 1000, .destination_y = 1000}});
  EXPECT_EQ(k.counters().count(reason::kMoveInvalidPath), 2);
  // POSITION_HISTORY defined after a move, undefined when standing.
  step(k, {AKMove{.agent_id = 501, .time = 6, .path = {1, 2}}});
  k.begin_step();
  const KASense s501 = k.sense(501), s500 = k.sense(500);
  const Property* moved = prop_of(*change_of(s501, 501), u::prop::kPositionHistory);
  const Property* stood = prop_of(*change_of(s500, 500), u::prop::kPositionHistory);
  ASSERT_TRUE(moved && stood);
  EXPECT_TRUE(moved->defined());
  EXPECT_FALSE(stood->defined());
}

TEST(KernelEngine, RadioHeardNextStepIncludingSelf) {
  KernelEngine k(row_world(), test_config());
  step(k, {});
  step(k, {});
  step(k, {AKSubscribe{.agent_id = 500, .time = 3, .channels = {1}},
           AKSpeak{.agent_id = 500, .time = 3, .channel = 1, .message = {'r'}},
           AKSpeak{.agent_id = 502, .time = 3, .channel = 0, .message = {'v'}}});
  k.begin_step();
  KASense s = k.sense(500);
  ASSERT_EQ(s.hearing.size(), 1u);  // own radio; 502's voice is 130 m away
  EXPECT_EQ(s.hearing[0].agent_id, 500);
  EXPECT_EQ(s.hearing[0].time, 3);
  EXPECT_EQ(s.hearing[0].channel, 1);
  EXPECT_EQ(k.sense(502).hearing.size(), 1u);  // hears its own voice
  EXPECT_TRUE(k.sense(501).hearing.empty());
}

TEST(KernelEngine, FireBurnsAndScoreFalls) {
  KernelEngine k(row_world({101}), test_config());
  EXPECT_DOUBLE_EQ(k.score(), 1.0);
  StepReport r = step(k, {});
  EXPECT_EQ(r.burning, 1);
  EXPECT_EQ(k.world().find(101)->fieryness(), 1);
  EXPECT_LT(r.score, 1.0);
  EXPECT_EQ(k.scores().size(), 1u);
}

TEST(KernelEngine, BuildingDamageScoreWeightsAreaAndFactor) {
  EntityTable t;
  Entity a(1, u::entity::kBuilding), b(2, u::entity::kBuilding);
  a.set(u::prop::kBuildingAreaTotal, std::int32_t{100});
  a.set(u::prop::kImportance, std::int32_t{1});
  a.set(u::prop::kFieryness, std::int32_t{3});  // factor 0
  b.set(u::prop::kBuildingAreaTotal, std::int32_t{300});
  b.set(u::prop::kImportance, std::int32_t{1});
  b.set(u::prop::kFieryness, std::int32_t{1});  // factor 0.66
  t.insert(a);
  t.insert(b);
  EXPECT_NEAR(building_damage_score(t), 300 * 0.66 / 400, 1e-12);
}

}  // namespace
}  // namespace rcrs::kernel

namespace rcrs::kernel {
namespace {

TEST(KernelGeometry, WalkStopsPartWayAndCrossesAtEdgeMidpoints) {
  const KernelScenario s = test::row_world();
  const KernelGeometry g(s.world);
  // From road 1's centre east: crossings at x = 10, 20, 30, 40 m; 25 m reaches the 3|4 crossing exactly.
  MoveOutcome a = g.walk(1, 5000, 5000, {1, 2, 3, 4, 5}, -1, -1, 25000);
  ASSERT_TRUE(a.valid);
  EXPECT_EQ(a.area, 4);
  EXPECT_DOUBLE_EQ(a.x, 30000);
  EXPECT_DOUBLE_EQ(a.travelled, 25000);
  MoveOutcome b = g.walk(1, 5000, 5000, {1, 2, 3, 4, 5}, -1, -1, 22000);
  EXPECT_EQ(b.area, 3);
  EXPECT_DOUBLE_EQ(b.x, 27000);
  EXPECT_EQ(b.history.size(), 6u);  // two crossings and the end point
  // A destination point in the last area; an unknown area or a wall in the path rejects the whole move.
  MoveOutcome c = g.walk(1, 5000, 5000, {2}, 12000, 3000, 40000);
  EXPECT_EQ(c.area, 2);
  EXPECT_DOUBLE_EQ(c.y, 3000);
  EXPECT_FALSE(g.walk(1, 5000, 5000, {2, 102, 9999}, -1, -1, 40000).valid);
  EXPECT_FALSE(g.walk(1, 5000, 5000, {2, 3, 103, 102}, -1, -1, 40000).valid);  // 103 and 102 share a wall
  // Walls: the segment through building 101 (from road 1 up to y 25 m) crosses its north wall; along the
  // roads it crosses none.
  EXPECT_TRUE(g.sight_blocked(5000, 5000, 5000, 25000));
  EXPECT_FALSE(g.sight_blocked(5000, 5000, 45000, 5000));
}

TEST(KernelGeometry, SeesWhatTheRealKernelsRaysReach) {
  const KernelScenario s = test::row_world();
  const KernelGeometry g(s.world);
  // From inside building 101: its walls stop the rays east and north; through its open south side the
  // rays reach road 1 and beyond. The refuge 103, 15 m away, is behind 101's east wall; road 6 is too far.
  const std::vector<EntityId> inside = g.visible_areas(5000, 15000, 30000, 72);
  auto has = [](const std::vector<EntityId>& v, EntityId id) {
    return std::find(v.begin(), v.end(), id) != v.end();
  };
  EXPECT_TRUE(has(inside, 101));
  EXPECT_TRUE(has(inside, 1));
  EXPECT_FALSE(has(inside, 103));
  EXPECT_FALSE(has(inside, 6));
  // From road 1 the rays run along the open row and into the buildings through their open sides.
  const std::vector<EntityId> road = g.visible_areas(5000, 5000, 30000, 72);
  for (EntityId id : {1, 2, 3, 101, 102}) EXPECT_TRUE(has(road, id)) << id;
  EXPECT_FALSE(has(road, 6));
  // Seeing a human: a wall after the start blocks, an open side does not.
  EXPECT_FALSE(g.sight_blocked(5000, 5000, 5000, 15000));
  EXPECT_TRUE(g.sight_blocked(5000, 5000, 25000, 15000));  // 102's east wall
}

}  // namespace
}  // namespace rcrs::kernel

namespace rcrs::kernel {
namespace {

/// Writes `text` to a fresh file under the test's temporary folder.
std::filesystem::path buildings_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(p) << text;
  return p;
}

TEST(KernelBuildings, SetFloorsTotalAreaAndCodeOfListedBuildingsOnly) {
  KernelScenario s = test::row_world();
  const auto csv = buildings_file("buildings-ok.csv", "# the GIS's draw\nbuilding,floors,code\n101,3,1\r\n102,2\n");
  EXPECT_EQ(apply_buildings(s.world, csv), 2);
  EXPECT_EQ(s.world.find(101)->get_int(urn::prop::kBuildingCode), 1);  // steel
  EXPECT_EQ(s.world.find(102)->get_int(urn::prop::kBuildingCode), 0);  // no code column: the GML's
  EXPECT_EQ(s.world.find(101)->get_int(urn::prop::kFloors), 3);
  EXPECT_EQ(s.world.find(101)->total_area(), 300);  // ground 100 m2 x 3
  EXPECT_EQ(s.world.find(102)->total_area(), 200);
  EXPECT_EQ(s.world.find(103)->get_int(urn::prop::kFloors), 1);  // not listed: the GML's
  EXPECT_EQ(s.world.find(103)->total_area(), 100);
}

TEST(KernelBuildings, BadFilesNameTheProblemAndLine) {
  const auto message = [](const std::string& name, const std::string& text) {
    KernelScenario s = test::row_world();
    try {
      apply_buildings(s.world, buildings_file(name, text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("f1.csv", "101,2\n1,2\n").find("line 2: 1 is not a building"), std::string::npos);
  EXPECT_NE(message("f2.csv", "101;2\n").find("line 1: expected 'building,floors[,code]'"), std::string::npos);
  EXPECT_NE(message("f7.csv", "101,2,3\n").find("building code 3 outside 0..2"), std::string::npos);
  EXPECT_NE(message("f8.csv", "101,2,1,4\n").find("expected"), std::string::npos);
  EXPECT_NE(message("f3.csv", "101,0\n").find("floors 0 outside 1..100"), std::string::npos);
  EXPECT_NE(message("f4.csv", "101,2x\n").find("expected"), std::string::npos);
  EXPECT_NE(message("f5.csv", "99999999999,2\n").find("is not a building"), std::string::npos);
  KernelScenario s = test::row_world();
  EXPECT_THROW(apply_buildings(s.world, "/nonexistent/buildings.csv"), std::runtime_error);
  // A bad line anywhere leaves the whole world as it was, the good lines before it included.
  EXPECT_THROW(apply_buildings(s.world, buildings_file("f6.csv", "101,2\n102,3\n1,2\n")), std::runtime_error);
  EXPECT_EQ(s.world.find(101)->get_int(urn::prop::kFloors), 1);
  EXPECT_EQ(s.world.find(102)->total_area(), 100);
}

}  // namespace
}  // namespace rcrs::kernel
