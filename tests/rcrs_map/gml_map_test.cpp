#include "rcrs_map/gml_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "rcrs_map/map_error.h"
#include "map_test_support.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::map {
namespace {

using test::sakae_map_dir;
using test::test_map_dir;
using ::testing::HasSubstr;

/// Every passable edge names an existing area, and the neighbour lists the area back.
void expect_neighbours_resolve(const GmlMap& map) {
  std::size_t passable = 0;
  for (const auto& [id, e] : map.entities.entities()) {
    for (const Edge& edge : e.edges()) {
      if (!edge.passable()) continue;
      ++passable;
      const Entity* other = map.entities.find(edge.neighbour);
      ASSERT_NE(other, nullptr) << "area " << id << " names missing neighbour " << edge.neighbour;
      EXPECT_TRUE(urn::is_area_type(other->urn()));
      const auto back = other->neighbours();
      EXPECT_NE(std::find(back.begin(), back.end(), id), back.end())
          << "area " << edge.neighbour << " does not list " << id << " back";
    }
  }
  EXPECT_GT(passable, 0u);
}

TEST(GmlMapTest, TestMapHas37BuildingsAnd58RoadsWithResolvingNeighbours) {
  RCRS_REQUIRE_SHARED(test_map_dir() / "map.gml");
  const GmlMap map = load_gml_map(test_map_dir() / "map.gml");
  EXPECT_EQ(map.buildings.size(), 37u);
  EXPECT_EQ(map.roads.size(), 58u);
  EXPECT_EQ(map.entities.size(), 95u);
  EXPECT_EQ(map.entities.ids_of_type(urn::entity::kBuilding).size(), 37u);
  EXPECT_EQ(map.entities.ids_of_type(urn::entity::kRoad).size(), 58u);
  EXPECT_DOUBLE_EQ(map.origin_x_m, -30.0);
  EXPECT_DOUBLE_EQ(map.origin_y_m, -20.0);
  expect_neighbours_resolve(map);
}

TEST(GmlMapTest, TestMapBuilding248IsInMillimetresFromTheMapOrigin) {
  RCRS_REQUIRE_SHARED(test_map_dir() / "map.gml");
  const GmlMap map = load_gml_map(test_map_dir() / "map.gml");
  const Entity* b = map.entities.find(248);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->urn(), urn::entity::kBuilding);
  // rcrs-maps/README: centroid X 45000, Y 5000 in the kernel's KAConnectOK; a 10 m × 10 m square.
  EXPECT_EQ(b->x(), 45000);
  EXPECT_EQ(b->y(), 5000);
  EXPECT_EQ(b->ground_area(), 100);
  EXPECT_EQ(b->get_int(urn::prop::kFloors), 1);
  EXPECT_EQ(b->total_area(), 100);
  EXPECT_EQ(b->get_int(urn::prop::kImportance), 1);
  ASSERT_EQ(b->edges().size(), 5u);
  EXPECT_EQ(b->edges()[0], (Edge{40000, 10000, 40000, 0, 0}));
  EXPECT_EQ(b->edges()[4], (Edge{43000, 10000, 40000, 10000, 349}));
  EXPECT_EQ(b->neighbours(), std::vector<EntityId>{349});
}

TEST(GmlMapTest, SakaeHas626BuildingsAnd1182RoadsWithResolvingNeighbours) {
  RCRS_REQUIRE_SHARED(sakae_map_dir() / "map.gml");
  const auto start = std::chrono::steady_clock::now();
  const GmlMap map = load_gml_map(sakae_map_dir() / "map.gml");
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(map.buildings.size(), 626u);
  EXPECT_EQ(map.roads.size(), 1182u);
  expect_neighbours_resolve(map);
  for (EntityId id : map.buildings) {
    const Entity& b = *map.entities.find(id);
    EXPECT_GE(b.ground_area().value_or(-1), 0) << id;
    EXPECT_EQ(b.total_area().value_or(-1),
              b.ground_area().value_or(0) * b.get_int(urn::prop::kFloors).value_or(0));
  }
  RecordProperty("import_ms", static_cast<int>(ms));
}

// ---- broken maps: each kind of error names the file and the element -------------------------------------

/// A valid two-area map: building 10 (0..10 m square) and road 20 (10..20 m) sharing edge 102.
std::string small_map(
    const std::string& building_face_attrs = R"(rcr:floors="2" rcr:buildingcode="1" rcr:importance="3")",
    const std::string& node1 = "0.0,0.0", const std::string& neighbour = "20",
    const std::string& extra_road_edge = "") {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<rcr:map xmlns:rcr="urn:roborescue:map:gml" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:gml="http://www.opengis.net/gml">
  <rcr:nodelist>
    <gml:Node gml:id="1"><gml:pointProperty><gml:Point><gml:coordinates>)" +
         node1 + R"(</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="2"><gml:pointProperty><gml:Point><gml:coordinates>10.0,0.0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="3"><gml:pointProperty><gml:Point><gml:coordinates>10.0,10.0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="4"><gml:pointProperty><gml:Point><gml:coordinates>0.0,10.0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="5"><gml:pointProperty><gml:Point><gml:coordinates>20.0,0.0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="6"><gml:pointProperty><gml:Point><gml:coordinates>20.0,10.0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
  </rcr:nodelist>
  <rcr:edgelist>
    <gml:Edge gml:id="101"><gml:directedNode orientation="-" xlink:href="#1"/><gml:directedNode orientation="+" xlink:href="#2"/></gml:Edge>
    <gml:Edge gml:id="102"><gml:directedNode orientation="-" xlink:href="#2"/><gml:directedNode orientation="+" xlink:href="#3"/></gml:Edge>
    <gml:Edge gml:id="103"><gml:directedNode orientation="-" xlink:href="#3"/><gml:directedNode orientation="+" xlink:href="#4"/></gml:Edge>
    <gml:Edge gml:id="104"><gml:directedNode orientation="-" xlink:href="#4"/><gml:directedNode orientation="+" xlink:href="#1"/></gml:Edge>
    <gml:Edge gml:id="105"><gml:directedNode orientation="-" xlink:href="#2"/><gml:directedNode orientation="+" xlink:href="#5"/></gml:Edge>
    <gml:Edge gml:id="106"><gml:directedNode orientation="-" xlink:href="#5"/><gml:directedNode orientation="+" xlink:href="#6"/></gml:Edge>
    <gml:Edge gml:id="107"><gml:directedNode orientation="-" xlink:href="#6"/><gml:directedNode orientation="+" xlink:href="#3"/></gml:Edge>
  </rcr:edgelist>
  <rcr:buildinglist>
    <rcr:building gml:id="10">
      <gml:Face )" +
         building_face_attrs + R"(>
        <gml:directedEdge orientation="+" xlink:href="#101"/>
        <gml:directedEdge orientation="+" xlink:href="#102" rcr:neighbour=")" +
         neighbour + R"("/>
        <gml:directedEdge orientation="+" xlink:href="#103"/>
        <gml:directedEdge orientation="+" xlink:href="#104"/>
      </gml:Face>
    </rcr:building>
  </rcr:buildinglist>
  <rcr:roadlist>
    <rcr:road gml:id="20">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#105"/>
        <gml:directedEdge orientation="+" xlink:href="#106"/>
        <gml:directedEdge orientation="+" xlink:href="#107"/>
        <gml:directedEdge orientation="-" xlink:href="#102" rcr:neighbour="10"/>)" +
         extra_road_edge + R"(
      </gml:Face>
    </rcr:road>
  </rcr:roadlist>
</rcr:map>
)";
}

/// The message of the MapError that parsing `xml` as "broken.gml" throws (fails the test if none).
std::string error_of(const std::string& xml) {
  try {
    parse_gml_map(xml, "broken.gml");
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), "broken.gml");
    return e.what();
  }
  ADD_FAILURE() << "no MapError thrown";
  return {};
}

TEST(GmlMapTest, SmallValidMapImportsWithShiftedMillimetres) {
  const GmlMap map = parse_gml_map(small_map(), "small.gml");
  ASSERT_EQ(map.buildings, std::vector<EntityId>{10});
  ASSERT_EQ(map.roads, std::vector<EntityId>{20});
  const Entity& b = *map.entities.find(10);
  EXPECT_EQ(b.x(), 5000);
  EXPECT_EQ(b.y(), 5000);
  EXPECT_EQ(b.ground_area(), 100);
  EXPECT_EQ(b.get_int(urn::prop::kFloors), 2);
  EXPECT_EQ(b.total_area(), 200);
  EXPECT_EQ(b.get_int(urn::prop::kBuildingCode), 1);
  EXPECT_EQ(b.get_int(urn::prop::kImportance), 3);
  EXPECT_EQ(b.get_int(urn::prop::kCapacity), 0);
  EXPECT_EQ(b.get_int(urn::prop::kBuildingAttributes), 0);
  EXPECT_FALSE(b.is_defined(urn::prop::kFieryness));
  EXPECT_EQ(b.edges()[1], (Edge{10000, 0, 10000, 10000, 20}));
  const Entity& r = *map.entities.find(20);
  EXPECT_EQ(r.x(), 15000);
  EXPECT_EQ(r.edges()[3], (Edge{10000, 10000, 10000, 0, 10}));  // orientation "-": reversed
  EXPECT_FALSE(r.is_defined(urn::prop::kFloors));
}

TEST(GmlMapTest, FloorsAndCodeAreClampedAndHiddenPropertiesOnRequest) {
  GmlImportOptions options;
  options.include_hidden = true;
  const GmlMap map = parse_gml_map(small_map(R"(rcr:floors="7" rcr:buildingcode="4" rcr:importance="1")"),
                                   "small.gml", options);
  const Entity& b = *map.entities.find(10);
  EXPECT_EQ(b.get_int(urn::prop::kFloors), 3);
  EXPECT_EQ(b.get_int(urn::prop::kBuildingCode), 2);
  EXPECT_EQ(b.total_area(), 300);
  EXPECT_EQ(b.fieryness(), 0);
  EXPECT_EQ(b.get_int(urn::prop::kBrokenness), 0);
}

TEST(GmlMapTest, MissingFileNamesTheFile) {
  try {
    load_gml_map("/nonexistent/dir/map.gml");
    FAIL() << "no MapError";
  } catch (const MapError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/map.gml"));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
}

TEST(GmlMapTest, MalformedXmlNamesTheLine) {
  std::string xml = small_map();
  xml.replace(xml.find("</rcr:roadlist>"), 15, "</rcr:roadlst>");
  const std::string msg = error_of(xml);
  EXPECT_THAT(msg, HasSubstr("broken.gml:"));
  EXPECT_THAT(msg, HasSubstr("malformed XML"));
}

TEST(GmlMapTest, DanglingNeighbourNamesTheFaceAndTheEdge) {
  const std::string msg = error_of(small_map(R"(rcr:floors="1")", "0.0,0.0", "999"));
  EXPECT_THAT(msg, HasSubstr("broken.gml:"));
  EXPECT_THAT(msg, HasSubstr(R"(rcr:building gml:id="10")"));
  EXPECT_THAT(msg, HasSubstr(R"(xlink:href="#102")"));
  EXPECT_THAT(msg, HasSubstr("dangling rcr:neighbour=\"999\""));
}

TEST(GmlMapTest, NonNumericNeighbourIsAnError) {
  const std::string msg = error_of(small_map(R"(rcr:floors="1")", "0.0,0.0", "road20"));
  EXPECT_THAT(msg, HasSubstr(R"(rcr:neighbour="road20" is not an integer)"));
}

TEST(GmlMapTest, MissingFaceNamesTheArea) {
  std::string xml = small_map();
  const auto from = xml.find("<gml:Face>");
  const auto to = xml.find("</gml:Face>", from) + std::string("</gml:Face>").size();
  xml.erase(from, to - from);
  const std::string msg = error_of(xml);
  EXPECT_THAT(msg, HasSubstr(R"(rcr:road gml:id="20")"));
  EXPECT_THAT(msg, HasSubstr("missing gml:Face"));
}

TEST(GmlMapTest, BadCoordinatesNameTheNode) {
  for (const std::string bad : {"zero,0.0", "1.0", "1.0,2.0,3.0", "nan,0", "1e400,0", ""}) {
    SCOPED_TRACE(bad);
    const std::string msg = error_of(small_map(R"(rcr:floors="1")", bad));
    EXPECT_THAT(msg, HasSubstr(R"(gml:Node gml:id="1")"));
    EXPECT_THAT(msg, HasSubstr("bad coordinates"));
  }
}

TEST(GmlMapTest, NonNumericAttributeNamesTheAttribute) {
  const std::string msg = error_of(small_map(R"(rcr:floors="two" rcr:buildingcode="0")"));
  EXPECT_THAT(msg, HasSubstr(R"(rcr:building gml:id="10")"));
  EXPECT_THAT(msg, HasSubstr(R"(rcr:floors="two" is not an integer)"));
}

TEST(GmlMapTest, UnknownEdgeReferenceNamesTheEdge) {
  const std::string msg = error_of(small_map(R"(rcr:floors="1")", "0.0,0.0", "20",
                                             R"(<gml:directedEdge orientation="+" xlink:href="#777"/>)"));
  EXPECT_THAT(msg, HasSubstr(R"(rcr:road gml:id="20")"));
  EXPECT_THAT(msg, HasSubstr("unknown edge #777"));
}

TEST(GmlMapTest, UnknownNodeReferenceNamesTheEdge) {
  std::string xml = small_map();
  xml.replace(xml.find(R"(xlink:href="#5"/></gml:Edge>)"), 15, R"(xlink:href="#55")");
  const std::string msg = error_of(xml);
  EXPECT_THAT(msg, HasSubstr(R"(gml:Edge gml:id="105")"));
  EXPECT_THAT(msg, HasSubstr("unknown node #55"));
}

TEST(GmlMapTest, OpenRingIsAnError) {
  std::string xml = small_map();
  // Road 20 with edge 106 reversed no longer chains 105 → 106 → 107.
  xml.replace(xml.find(R"(orientation="+" xlink:href="#106")"), 15, R"(orientation="-")");
  const std::string msg = error_of(xml);
  EXPECT_THAT(msg, HasSubstr("closed ring"));
}

TEST(GmlMapTest, DuplicateAreaIdIsAnError) {
  std::string xml = small_map();
  xml.replace(xml.find(R"(rcr:road gml:id="20")"), 20, R"(rcr:road gml:id="10")");
  const std::string msg = error_of(xml);
  EXPECT_THAT(msg, HasSubstr("duplicate area id 10"));
}

TEST(GmlMapTest, WrongRootIsAnError) {
  const std::string msg = error_of(R"(<?xml version="1.0"?><scenario:scenario xmlns:scenario="urn:x"/>)");
  EXPECT_THAT(msg, HasSubstr("rcr:map"));
}

TEST(GmlMapTest, ErrorsCarryTheLineOfTheElement) {
  try {
    parse_gml_map(small_map(R"(rcr:floors="1")", "0.0,0.0", "999"), "broken.gml");
    FAIL() << "no MapError";
  } catch (const MapError& e) {
    // The building's second directed edge is on line 24 of small_map().
    EXPECT_EQ(e.line(), 24);
    EXPECT_THAT(e.element(), HasSubstr("gml:directedEdge"));
  }
}

}  // namespace
}  // namespace rcrs::map

namespace rcrs::map {
namespace {

TEST(GmlMapTest, EdgeStartIsTheMinusNodeWhateverTheOrder) {
  std::string xml = small_map();
  const std::string forward =
      R"(<gml:directedNode orientation="-" xlink:href="#1"/><gml:directedNode orientation="+" xlink:href="#2"/>)";
  const std::string swapped =
      R"(<gml:directedNode orientation="+" xlink:href="#2"/><gml:directedNode orientation="-" xlink:href="#1"/>)";
  ASSERT_NE(xml.find(forward), std::string::npos);
  xml.replace(xml.find(forward), forward.size(), swapped);
  const GmlMap a = parse_gml_map(small_map(), "a.gml");
  const GmlMap b = parse_gml_map(xml, "b.gml");
  EXPECT_EQ(*a.entities.find(10), *b.entities.find(10));
  EXPECT_EQ(b.entities.find(10)->edges()[0], (Edge{0, 0, 10000, 0, 0}));
}

}  // namespace
}  // namespace rcrs::map
