// URN names (urn.cpp) and the type predicates of urn.h.
#include "rcrs_protocol/urn.h"

#include <gtest/gtest.h>

namespace rcrs::urn {
namespace {

TEST(UrnNames, MessagesComponentsEntitiesProperties) {
  EXPECT_EQ(message_name(msg::kAkConnect), "AKConnect");
  EXPECT_EQ(message_name(msg::kKaConnectOk), "KAConnectOK");
  EXPECT_EQ(message_name(msg::kShutdown), "Shutdown");
  EXPECT_EQ(message_name(cmd::kMove), "AKMove");
  EXPECT_EQ(message_name(cmd::kSpeak), "AKSpeak");
  EXPECT_EQ(message_name(12345), "unknown");
  EXPECT_EQ(component_name(cmdcomp::kPath), "Path");
  EXPECT_EQ(component_name(comp::kAgentId), "AgentID");
  EXPECT_EQ(component_name(comp::kHearing), "Hearing");
  EXPECT_EQ(entity_name(entity::kFireBrigade), "FireBrigade");
  EXPECT_EQ(entity_name(entity::kHydrant), "Hydrant");
  EXPECT_EQ(property_name(prop::kFieryness), "FIERYNESS");
  EXPECT_EQ(property_name(prop::kWaitingListSize), "WAITING_LIST_SIZE");
  EXPECT_EQ(property_name(1), "unknown");
  // Every URN of the §3 tables has a name.
  for (std::int32_t u = 257; u <= 281; ++u) EXPECT_NE(message_name(u), "unknown") << u;
  for (std::int32_t u = 4865; u <= 4876; ++u) EXPECT_NE(message_name(u), "unknown") << u;
  for (std::int32_t u = 513; u <= 534; ++u) EXPECT_NE(component_name(u), "unknown") << u;
  for (std::int32_t u = 5121; u <= 5128; ++u) EXPECT_NE(component_name(u), "unknown") << u;
  for (std::int32_t u = 4353; u <= 4366; ++u) EXPECT_NE(entity_name(u), "unknown") << u;
  for (std::int32_t u = 4609; u <= 4643; ++u) EXPECT_NE(property_name(u), "unknown") << u;
}

TEST(UrnPredicates, Families) {
  EXPECT_TRUE(is_building_type(entity::kRefuge));
  EXPECT_TRUE(is_building_type(entity::kFireStation));
  EXPECT_FALSE(is_building_type(entity::kHydrant));
  EXPECT_TRUE(is_area_type(entity::kHydrant));
  EXPECT_FALSE(is_area_type(entity::kBlockade));
  EXPECT_TRUE(is_human_type(entity::kFireBrigade));
  EXPECT_FALSE(is_known_entity_type(4367));
}

}  // namespace
}  // namespace rcrs::urn
