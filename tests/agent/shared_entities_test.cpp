// The static world once per process (issue 11, item 2): the entities of one KAConnectOK are shared by the
// agents of a process when equal, copy-on-write, so one agent's later perception never reaches another's
// model.

#include <gtest/gtest.h>

#include "agent/team_context.h"
#include "agent/world_model.h"
#include "rcrs_protocol/urn.h"
#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

using testing::chain_world;
using testing::see_building;

TEST(SharedEntities, EqualEntitiesAreHeldOnceAndChangesStayWithTheirAgent) {
  SharedEntities shared;
  std::vector<Entity> first = chain_world(2);
  std::vector<Entity> second = chain_world(2);
  // The second agent's KAConnectOK differs in one entity: its own brigade shows another tank.
  for (Entity& e : second) {
    if (e.id() == 302) e.set(urn::prop::kWaterQuantity, 7000);
  }
  EXPECT_EQ(shared.share(first), 0u) << "the first list is kept, nothing to share with yet";
  EXPECT_EQ(shared.share(second), second.size() - 1) << "every entity but the differing brigade";
  EXPECT_EQ(shared.size(), first.size());
  const WorldModel a(301, first);
  const WorldModel b(302, second);
  first.clear();
  second.clear();  // the decoded messages are gone; the models hold the entities
  ASSERT_NE(a.entity(103), nullptr);
  EXPECT_TRUE(a.entity(103)->shares_properties_with(*b.entity(103))) << "one building's edges, held once";
  EXPECT_FALSE(a.entity(302)->shares_properties_with(*b.entity(302)));
  EXPECT_EQ(a.entity(302)->water(), 15000);
  EXPECT_EQ(b.entity(302)->water(), 7000) << "each agent keeps what its own KAConnectOK said";

  // Agent a sees building 103 burning: only a's model changes, and only that entity stops sharing.
  WorldModel a2 = a;
  ChangeSet cs;
  cs.changes.push_back(see_building(103, 2));
  a2.apply_sense(3, cs);
  EXPECT_EQ(a2.entity(103)->fieryness(), 2);
  EXPECT_FALSE(b.entity(103)->fieryness().has_value()) << "b never saw it: a's perception is not b's";
  EXPECT_FALSE(a2.entity(103)->shares_properties_with(*b.entity(103)));
  EXPECT_TRUE(a2.entity(104)->shares_properties_with(*b.entity(104)));
  EXPECT_EQ(a2.entity(103)->edges().size(), b.entity(103)->edges().size()) << "the geometry came along";
}

}  // namespace
}  // namespace rcrs::agent
