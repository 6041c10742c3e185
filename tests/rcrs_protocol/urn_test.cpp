// URN names (urn.cpp) and the type predicates of urn.h.
#include "rcrs_protocol/urn.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <tuple>
#include <utility>

namespace rcrs::urn {
namespace {

using NameOf = std::string_view (*)(std::int32_t);

/// `name_of(urn) == name` for every (urn, name).
void expect_names(NameOf name_of, std::initializer_list<std::pair<std::int32_t, std::string_view>> names) {
  for (const auto& [urn, name] : names) EXPECT_EQ(name_of(urn), name) << urn;
}

TEST(UrnNames, MessagesComponentsEntitiesProperties) {
  expect_names(message_name, {{msg::kAkConnect, "AKConnect"},
                              {msg::kKaConnectOk, "KAConnectOK"},
                              {msg::kShutdown, "Shutdown"},
                              {cmd::kMove, "AKMove"},
                              {cmd::kSpeak, "AKSpeak"},
                              {12345, "unknown"}});
  expect_names(component_name,
               {{cmdcomp::kPath, "Path"}, {comp::kAgentId, "AgentID"}, {comp::kHearing, "Hearing"}});
  expect_names(entity_name, {{entity::kFireBrigade, "FireBrigade"}, {entity::kHydrant, "Hydrant"}});
  expect_names(
      property_name,
      {{prop::kFieryness, "FIERYNESS"}, {prop::kWaitingListSize, "WAITING_LIST_SIZE"}, {1, "unknown"}});
  // Every URN of the §3 tables has a name.
  const std::tuple<NameOf, std::int32_t, std::int32_t> ranges[] = {
      {message_name, 257, 281},     {message_name, 4865, 4876}, {component_name, 513, 534},
      {component_name, 5121, 5128}, {entity_name, 4353, 4366},  {property_name, 4609, 4643},
  };
  for (const auto& [name_of, first, last] : ranges) {
    for (std::int32_t u = first; u <= last; ++u) EXPECT_NE(name_of(u), "unknown") << u;
  }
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
