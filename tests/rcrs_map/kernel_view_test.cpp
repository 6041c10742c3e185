// The real kernel's view is the reference: the test map imported from GML must equal, area by area, the
// KAConnectOK the kernel sent in the capture (captures/testmap-fires-fb-session/002-fb-k2a-KAConnectOK.bin).

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>

#include "rcrs_map/gml_map.h"
#include "rcrs_map/planning_graph.h"
#include "rcrs_map/scenario.h"
#include "map_test_support.h"
#include "rcrs_protocol/messages.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::map {
namespace {

namespace prop = urn::prop;
namespace ent = urn::entity;

/// Properties of an area that this importer cannot reproduce from the GML, and why. Everything else that
/// KAConnectOK holds for roads and buildings is compared exactly.
struct Unmatched {
  std::int32_t urn;
  const char* reason;
};
constexpr Unmatched kUnmatched[] = {
    {prop::kFloors,
     "the capture ran the stock test config, whose gis.cfg sets gis.map.floor-placement.random=true: the "
     "kernel "
     "draws each building's floors (rates 2:1:1 for 1..3) from its seeded random generator instead of "
     "rcr:floors "
     "(1 for every building of the test map)"},
    {prop::kBuildingCode,
     "same config, gis.map.building-code-placement.random=true: the code is drawn (rates 75:20:5), not "
     "rcr:buildingcode (0 everywhere in the test map)"},
    {prop::kBuildingAreaTotal,
     "the kernel computes ground × floors with its random floors; checked instead as ground × the capture's "
     "floors, and as ground × our floors on our side"},
};

bool unmatched(std::int32_t urn) {
  return std::any_of(std::begin(kUnmatched), std::end(kUnmatched),
                     [&](const Unmatched& u) { return u.urn == urn; });
}

std::set<std::int32_t> defined_urns(const Entity& e) {
  std::set<std::int32_t> out;
  for (const Property& p : e.properties()) {
    if (p.defined()) out.insert(p.urn);
  }
  return out;
}

class KernelViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto frame_file = test::capture_dir() / "002-fb-k2a-KAConnectOK.bin";
    RCRS_REQUIRE_SHARED(frame_file);
    RCRS_REQUIRE_SHARED(test::test_map_dir() / "map.gml");
    std::ifstream in(frame_file, std::ios::binary);
    const Bytes frame((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto decoded = decode_frame(frame);
    ASSERT_TRUE(decoded.ok()) << decoded.error().what;
    const auto* ok = std::get_if<KAConnectOK>(&decoded.value());
    ASSERT_NE(ok, nullptr);
    for (const Entity& e : ok->entities) kernel_.insert(e);
    agent_id_ = ok->agent_id;

    // The capture's scenario (captures/README): 10 ignitions, 8 brigades, 1 fire station at 248, no refuges.
    // It is not the test map's scenario.xml (which has refuges 255 and 298), so: the GML alone, plus 248 as
    // the fire station. Ignitions and brigades do not change any area property that KAConnectOK holds.
    mine_ = load_gml_map(test::test_map_dir() / "map.gml").entities;
    Scenario capture_scenario;
    capture_scenario.fire_stations = {248};
    apply_scenario(capture_scenario, mine_);
  }

  EntityTable kernel_;
  EntityTable mine_;
  EntityId agent_id_ = 0;
};

TEST_F(KernelViewTest, SameAreasWithSameIdsAndTypes) {
  std::vector<EntityId> kernel_areas;
  for (const auto& [id, e] : kernel_.entities()) {
    if (urn::is_area_type(e.urn())) kernel_areas.push_back(id);
  }
  std::sort(kernel_areas.begin(), kernel_areas.end());
  std::vector<EntityId> my_areas;
  for (const auto& [id, e] : mine_.entities()) my_areas.push_back(id);
  std::sort(my_areas.begin(), my_areas.end());
  EXPECT_EQ(kernel_areas.size(), 95u);  // 58 roads, 36 buildings, 1 fire station
  EXPECT_EQ(my_areas, kernel_areas);
  EXPECT_EQ(kernel_.ids_of_type(ent::kRoad), mine_.ids_of_type(ent::kRoad));
  EXPECT_EQ(kernel_.ids_of_type(ent::kBuilding), mine_.ids_of_type(ent::kBuilding));
  EXPECT_EQ(mine_.ids_of_type(ent::kFireStation), std::vector<EntityId>{248});
  EXPECT_EQ(kernel_.ids_of_type(ent::kFireStation), std::vector<EntityId>{248});
}

TEST_F(KernelViewTest, EveryRoadAndBuildingMatchesFieldByField) {
  std::size_t compared = 0;
  for (const auto& [id, k] : kernel_.entities()) {
    if (!urn::is_area_type(k.urn())) continue;
    SCOPED_TRACE("area " + std::to_string(id));
    const Entity* m = mine_.find(id);
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->urn(), k.urn());
    // The same set of defined properties: what KAConnectOK holds for each type (§7.2).
    EXPECT_EQ(defined_urns(*m), defined_urns(k));
    // X/Y (mm), edges with neighbours (same order, same direction, 0 = wall).
    EXPECT_EQ(m->x(), k.x());
    EXPECT_EQ(m->y(), k.y());
    ASSERT_EQ(m->edges().size(), k.edges().size());
    EXPECT_TRUE(std::equal(m->edges().begin(), m->edges().end(), k.edges().begin()));
    if (urn::is_building_type(k.urn())) {
      for (const std::int32_t p :
           {prop::kBuildingAreaGround, prop::kImportance, prop::kBuildingAttributes, prop::kCapacity}) {
        EXPECT_EQ(m->get_int(p), k.get_int(p)) << urn::property_name(p);
      }
      // The unmatched ones, checked for what can be checked.
      const int ground = k.ground_area().value_or(-1);
      EXPECT_EQ(k.total_area(), ground * k.get_int(prop::kFloors).value_or(0));
      EXPECT_EQ(m->total_area(), ground * m->get_int(prop::kFloors).value_or(0));
      EXPECT_GE(k.get_int(prop::kFloors).value_or(0), 1);
      EXPECT_LE(k.get_int(prop::kFloors).value_or(9), 3);
      EXPECT_EQ(m->get_int(prop::kFloors), 1);  // rcr:floors of the test map
    }
    // Every other defined property of the kernel's entity is equal, except the listed ones.
    for (const Property& p : k.properties()) {
      if (!p.defined() || unmatched(p.urn)) continue;
      const Property* mp = m->find(p.urn);
      ASSERT_NE(mp, nullptr) << urn::property_name(p.urn);
      EXPECT_EQ(mp->value, p.value) << urn::property_name(p.urn);
    }
    ++compared;
  }
  EXPECT_EQ(compared, 95u);
}

TEST_F(KernelViewTest, BrigadesStandOnTheirAreasCentroid) {
  // The GIS places a human at its area's X/Y; the own brigade 1102153632 is at road 279 (110000, 21053).
  const auto brigades = kernel_.ids_of_type(ent::kFireBrigade);
  EXPECT_EQ(brigades.size(), 8u);
  for (EntityId id : brigades) {
    const Entity& fb = *kernel_.find(id);
    const Entity* area = mine_.find(fb.position().value_or(0));
    ASSERT_NE(area, nullptr) << id;
    EXPECT_EQ(fb.x(), area->x()) << id;
    EXPECT_EQ(fb.y(), area->y()) << id;
  }
  EXPECT_EQ(kernel_.find(agent_id_)->position(), 279);
  EXPECT_EQ(mine_.find(279)->x(), 110000);
  EXPECT_EQ(mine_.find(279)->y(), 21053);
}

TEST_F(KernelViewTest, PlanningGraphFromKAConnectOKEqualsTheOneFromGml) {
  const PlanningGraph from_kernel = PlanningGraph::build(kernel_, {.near_radius_m = 30});
  const PlanningGraph from_gml = PlanningGraph::build(mine_, {.near_radius_m = 30});
  ASSERT_EQ(from_kernel.size(), from_gml.size());
  ASSERT_TRUE(std::equal(from_kernel.ids().begin(), from_kernel.ids().end(), from_gml.ids().begin()));
  const planner::World& k = *from_kernel.world();
  const planner::World& m = *from_gml.world();
  for (int v = 0; v < k.size(); ++v) {
    SCOPED_TRACE("area " + std::to_string(from_kernel.id_of(v)));
    EXPECT_EQ(k.vertex(v).centroid.x, m.vertex(v).centroid.x);
    EXPECT_EQ(k.vertex(v).centroid.y, m.vertex(v).centroid.y);
    EXPECT_EQ(k.vertex(v).flammable, m.vertex(v).flammable);
    ASSERT_EQ(k.neighbours(v).size(), m.neighbours(v).size());
    for (std::size_t i = 0; i < k.neighbours(v).size(); ++i) {
      EXPECT_EQ(k.neighbours(v)[i].vertex, m.neighbours(v)[i].vertex);
      EXPECT_DOUBLE_EQ(k.neighbours(v)[i].length_mm, m.neighbours(v)[i].length_mm);
    }
    ASSERT_EQ(k.near_buildings(v).size(), m.near_buildings(v).size());
    for (std::size_t i = 0; i < k.near_buildings(v).size(); ++i) {
      EXPECT_EQ(k.near_buildings(v)[i].vertex, m.near_buildings(v)[i].vertex);
      EXPECT_DOUBLE_EQ(k.near_buildings(v)[i].distance_m, m.near_buildings(v)[i].distance_m);
    }
    // Vertex areas differ only through the kernel's random floors (total area = ground × floors).
  }
  EXPECT_FALSE(k.vertex(from_kernel.index_of(248)).flammable);  // the fire station never burns
}

TEST(KernelViewUnmatched, ListIsExplained) {
  for (const Unmatched& u : kUnmatched) {
    EXPECT_GT(std::string_view(u.reason).size(), 20u) << urn::property_name(u.urn);
    RecordProperty(std::string(urn::property_name(u.urn)), u.reason);
  }
  EXPECT_EQ(std::size(kUnmatched), 3u);
}

}  // namespace
}  // namespace rcrs::map
