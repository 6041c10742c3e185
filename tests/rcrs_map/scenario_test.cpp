#include "rcrs_map/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rcrs_map/map_error.h"
#include "map_test_support.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::map {
namespace {

using test::sakae_map_dir;
using test::test_map_dir;
using ::testing::HasSubstr;
namespace ent = urn::entity;
namespace prop = urn::prop;

TEST(ScenarioTest, ParsesEveryKindInFileOrder) {
  const Scenario s = parse_scenario(R"(<?xml version="1.0" encoding="UTF-8"?>
<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">
  <scenario:refuge scenario:location="298" scenario:bedCapacity="2" />
  <scenario:refuge scenario:location="255" scenario:bedCapacity="3" scenario:refillCapacity="500" />
  <scenario:fire scenario:location="956" />
  <scenario:fire scenario:location="957" />
  <scenario:hydrant scenario:location="279" />
  <scenario:gasstation scenario:location="249" />
  <scenario:firestation scenario:location="248" />
  <scenario:policeoffice scenario:location="250" />
  <scenario:ambulancecentre scenario:location="251" />
  <scenario:civilian scenario:location="254" />
  <scenario:firebrigade scenario:location="256" />
  <scenario:firebrigade scenario:location="279" />
  <scenario:policeforce scenario:location="279" />
  <scenario:ambulanceteam scenario:location="976" />
  <scenario:aftershock scenario:time="5" scenario:intensity="0.5" />
</scenario:scenario>)",
                                    "s.xml");
  EXPECT_EQ(s.refuges, (std::vector<RefugeSpec>{{298, 2, 1000}, {255, 3, 500}}));
  EXPECT_EQ(s.fires, (std::vector<EntityId>{956, 957}));
  EXPECT_EQ(s.hydrants, std::vector<EntityId>{279});
  EXPECT_EQ(s.gas_stations, std::vector<EntityId>{249});
  EXPECT_EQ(s.fire_stations, std::vector<EntityId>{248});
  EXPECT_EQ(s.police_offices, std::vector<EntityId>{250});
  EXPECT_EQ(s.ambulance_centres, std::vector<EntityId>{251});
  EXPECT_EQ(s.civilians, std::vector<EntityId>{254});
  EXPECT_EQ(s.fire_brigades, (std::vector<EntityId>{256, 279}));
  EXPECT_EQ(s.police_forces, std::vector<EntityId>{279});
  EXPECT_EQ(s.ambulance_teams, std::vector<EntityId>{976});
  // Round trip through the writer.
  EXPECT_EQ(parse_scenario(write_scenario(s), "w.xml"), s);
}

TEST(ScenarioTest, BrokenScenariosNameFileAndElement) {
  const auto msg = [](const std::string& body) -> std::string {
    try {
      parse_scenario("<scenario:scenario xmlns:scenario=\"urn:roborescue:map:scenario\">" + body +
                         "</scenario:scenario>",
                     "bad.xml");
    } catch (const MapError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(msg(R"(<scenario:fire scenario:location="abc"/>)"),
              HasSubstr(R"(scenario:location="abc" is not an integer)"));
  EXPECT_THAT(msg(R"(<scenario:fire/>)"), HasSubstr("missing attribute location"));
  EXPECT_THAT(msg(R"(<scenario:refuge scenario:location="1" scenario:bedCapacity="x"/>)"),
              HasSubstr("bad.xml:1: scenario:refuge"));
  EXPECT_THAT(msg("<scenario:fire"), HasSubstr("malformed XML"));
  try {
    load_scenario("/nonexistent/scenario.xml");
    FAIL();
  } catch (const MapError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/scenario.xml"));
  }
}

TEST(ScenarioTest, TestMapDirectoryAppliesRefugesAndAgentsAsTheGisDoes) {
  RCRS_REQUIRE_SHARED(test_map_dir() / "scenario.xml");
  const LoadedMap loaded = load_map_directory(test_map_dir());
  ASSERT_TRUE(loaded.has_scenario);
  const EntityTable& t = loaded.map.entities;
  // rcrs-protocol.md §7.2 (live on the test map): 58 roads, 35 buildings, 2 refuges, 1 FB, 1 PF, 1 AT (+5
  // civilians).
  EXPECT_EQ(t.ids_of_type(ent::kRoad).size(), 58u);
  EXPECT_EQ(t.ids_of_type(ent::kBuilding).size(), 35u);
  EXPECT_EQ(t.ids_of_type(ent::kRefuge), (std::vector<EntityId>{255, 298}));
  EXPECT_EQ(t.ids_of_type(ent::kFireBrigade).size(), 1u);
  EXPECT_EQ(t.ids_of_type(ent::kPoliceForce).size(), 1u);
  EXPECT_EQ(t.ids_of_type(ent::kAmbulanceTeam).size(), 1u);
  EXPECT_EQ(t.ids_of_type(ent::kCivilian).size(), 5u);
  const Entity& refuge = *t.find(298);
  EXPECT_EQ(refuge.get_int(prop::kBedCapacity), 2);
  EXPECT_EQ(refuge.get_int(prop::kRefillCapacity), 1000);
  EXPECT_EQ(refuge.get_int(prop::kOccupiedBeds), 0);
  EXPECT_EQ(refuge.get_int(prop::kWaitingListSize), 0);
  EXPECT_TRUE(refuge.is_defined(prop::kBuildingAreaGround));  // a copy of the building
  const Entity& fb = *t.find(loaded.placement.fire_brigades.at(0));
  const Entity& road = *t.find(256);
  EXPECT_EQ(fb.position(), 256);
  EXPECT_EQ(fb.x(), road.x());
  EXPECT_EQ(fb.y(), road.y());
  EXPECT_EQ(fb.water(), 15000);
  EXPECT_EQ(fb.get_int(prop::kHp), 10000);
  EXPECT_EQ(fb.get_int(prop::kStamina), 10000);
  ASSERT_NE(fb.get_int_list(prop::kPositionHistory), nullptr);
  EXPECT_TRUE(fb.get_int_list(prop::kPositionHistory)->empty());
  // Human ids follow the largest area id and never collide with an area.
  EXPECT_GT(loaded.placement.fire_brigades.at(0), 976);
}

TEST(ScenarioTest, ApplyConvertsStationsHydrantsGasStationsAndChecksLocations) {
  RCRS_REQUIRE_SHARED(test_map_dir() / "map.gml");
  GmlMap map = load_gml_map(test_map_dir() / "map.gml");
  Scenario s;
  s.fire_stations = {248};
  s.police_offices = {250};
  s.ambulance_centres = {251};
  s.gas_stations = {249};
  s.hydrants = {279};
  s.fires = {956};
  s.fire_brigades = {279, 248};
  ScenarioOptions options;
  options.first_human_id = 5000;
  options.tank_maximum = 7000;
  options.include_hidden = true;
  const ScenarioPlacement p = apply_scenario(s, map.entities, options);
  EXPECT_EQ(p.fire_brigades, (std::vector<EntityId>{5000, 5001}));
  EXPECT_EQ(map.entities.find(248)->urn(), ent::kFireStation);
  EXPECT_EQ(map.entities.find(250)->urn(), ent::kPoliceOffice);
  EXPECT_EQ(map.entities.find(251)->urn(), ent::kAmbulanceCentre);
  EXPECT_EQ(map.entities.find(249)->urn(), ent::kGasStation);
  EXPECT_EQ(map.entities.find(249)->get_int(prop::kImportance), 5);
  EXPECT_EQ(map.entities.find(279)->urn(), ent::kHydrant);
  EXPECT_EQ(map.entities.find(248)->x(), 45000);
  EXPECT_EQ(map.entities.find(956)->get_bool(prop::kIgnition), true);
  EXPECT_EQ(map.entities.find(957)->get_bool(prop::kIgnition), false);
  EXPECT_EQ(map.entities.find(5001)->position(), 248);
  EXPECT_EQ(map.entities.find(5001)->water(), 7000);

  const auto error_of = [&](Scenario bad) -> std::string {
    GmlMap copy = load_gml_map(test_map_dir() / "map.gml");
    try {
      apply_scenario(bad, copy.entities, {}, "sc.xml");
    } catch (const MapError& e) {
      return e.what();
    }
    return "no error";
  };
  Scenario road_refuge;
  road_refuge.refuges = {{279, 1, 1}};
  EXPECT_THAT(error_of(road_refuge),
              HasSubstr(R"(sc.xml: scenario:refuge scenario:location="279": area 279 is not a building)"));
  Scenario missing_fb;
  missing_fb.fire_brigades = {12345};
  EXPECT_THAT(error_of(missing_fb), HasSubstr("no such area"));
  Scenario building_hydrant;
  building_hydrant.hydrants = {248};
  EXPECT_THAT(error_of(building_hydrant), HasSubstr("no such road"));
  Scenario missing_fire;
  missing_fire.fires = {1};
  EXPECT_THAT(error_of(missing_fire), HasSubstr(R"(scenario:fire scenario:location="1")"));
}

TEST(ScenarioTest, SakaeScenarioPlaces48BrigadesAnd3Refuges) {
  RCRS_REQUIRE_SHARED(sakae_map_dir() / "scenario.xml");
  const LoadedMap loaded = load_map_directory(sakae_map_dir());
  EXPECT_EQ(loaded.placement.fire_brigades.size(), 48u);
  EXPECT_EQ(loaded.map.entities.ids_of_type(ent::kRefuge).size(), 3u);
  EXPECT_EQ(loaded.map.entities.ids_of_type(ent::kBuilding).size(), 623u);
  EXPECT_EQ(loaded.map.entities.ids_of_type(ent::kRoad).size(), 1182u);
}

}  // namespace
}  // namespace rcrs::map
