// Entities and change-set application exactly as §7.4.
#include "rcrs_protocol/entity.h"

#include <gtest/gtest.h>

#include "rcrs_protocol/urn.h"

namespace rcrs {
namespace {

using namespace rcrs::urn;  // NOLINT: test file

TEST(EntityTable, ChangeSetAppliesAsSection74) {
  EntityTable t;
  Entity road(1, entity::kRoad);
  road.set(prop::kBlockades, std::vector<std::int32_t>{5, 6});
  road.set(prop::kX, 10);
  t.insert(road);
  Entity b(2, entity::kBuilding);
  b.set(prop::kTemperature, 90);
  b.set(prop::kFieryness, 1);
  t.insert(b);

  ChangeSet cs;
  cs.changes.push_back({1, entity::kRoad, {Property{prop::kBlockades, std::vector<std::int32_t>{7}}}});
  cs.changes.push_back(
      {2, entity::kBuilding, {Property{prop::kTemperature, {}}, Property{prop::kFieryness, 2}}});
  cs.changes.push_back({3, entity::kBlockade, {Property{prop::kRepairCost, 4}}});  // new, known type
  cs.changes.push_back({4, 9999, {Property{prop::kX, 1}}});                        // unknown type: skipped
  cs.deletes = {3};
  const ApplyStats s = t.apply(cs);
  EXPECT_EQ(s.created, 1u);
  EXPECT_EQ(s.updated, 2u);
  EXPECT_EQ(s.deleted, 1u);
  EXPECT_EQ(s.skipped_unknown_type, 1u);
  EXPECT_EQ(t.skipped_unknown_total(), 1u);
  EXPECT_EQ(*t.find(1)->get_int_list(prop::kBlockades),
            (std::vector<std::int32_t>{7}));  // replaced, not merged
  EXPECT_EQ(t.find(1)->x(), 10);              // untouched
  ASSERT_NE(t.find(2)->find(prop::kTemperature), nullptr);
  EXPECT_FALSE(t.find(2)->is_defined(prop::kTemperature));  // undefined marks undefined
  EXPECT_EQ(t.find(2)->fieryness(), 2);
  EXPECT_TRUE(t.find(2)->on_fire());
  EXPECT_EQ(t.find(3), nullptr);  // deletes after changes
  EXPECT_EQ(t.find(4), nullptr);
  EXPECT_EQ(t.ids_of_type(entity::kRoad), (std::vector<EntityId>{1}));
}

TEST(Entity, NeighboursSkipWallsAndDuplicates) {
  Entity a(10, entity::kRoad);
  a.set(prop::kEdges,
        std::vector<Edge>{{0, 0, 1, 0, 0}, {1, 0, 1, 1, 11}, {1, 1, 0, 1, 11}, {0, 1, 0, 0, -1}});
  EXPECT_EQ(a.neighbours(), (std::vector<EntityId>{11}));
  EXPECT_EQ(a.edges().size(), 4u);
}

TEST(Entity, CopiesShareTheirPropertiesUntilOneChanges) {
  Entity a(7, urn::entity::kBuilding);
  a.set(urn::prop::kFieryness, 1);
  a.set(urn::prop::kEdges, std::vector<Edge>{{0, 0, 10, 0, 0}, {10, 0, 10, 10, 8}});
  Entity b = a;
  EXPECT_TRUE(a.shares_properties_with(b));
  EXPECT_EQ(a, b);
  b.set(urn::prop::kFieryness, 1);  // the same value: nothing changes, still shared
  EXPECT_TRUE(a.shares_properties_with(b));
  b.set(urn::prop::kFieryness, 3);
  EXPECT_FALSE(a.shares_properties_with(b));
  EXPECT_EQ(a.fieryness(), 1) << "the original keeps its value";
  EXPECT_EQ(b.fieryness(), 3);
  EXPECT_EQ(b.edges().size(), 2u);
  EXPECT_NE(a, b);
  b.set(urn::prop::kFieryness, 1);
  EXPECT_EQ(a, b) << "equal by content even when not shared";
  Entity c = a;
  c.undefine(urn::prop::kEdges);
  EXPECT_EQ(a.edges().size(), 2u);
  EXPECT_TRUE(c.edges().empty());
  const Entity empty;
  EXPECT_TRUE(empty.properties().empty());
  EXPECT_FALSE(empty.shares_properties_with(Entity{}));
}

}  // namespace
}  // namespace rcrs
