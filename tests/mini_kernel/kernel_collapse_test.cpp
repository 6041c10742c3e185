// The real kernel's step-1 earthquake in the mini kernel: the collapse simulator's brokenness draws and the misc
// simulator's burying, against a real game of the test map (collapse.log of a paper-recipe game at seed 1023).
#include "mini_kernel/kernel_collapse.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <vector>

#include "mini_kernel/kernel_config.h"
#include "mini_kernel/kernel_engine.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
namespace {

namespace u = rcrs::urn;
const std::filesystem::path kShared = RCRS_SHARED_DIR;

/// Buildings per building code (wood, steel, concrete) and collapse degree (none, slight, moderate, severe,
/// destroyed), as the collapse simulator logs them.
std::array<std::array<int, 5>, 3> degree_counts(const EntityTable& world) {
  std::array<std::array<int, 5>, 3> n{};
  for (const auto& [id, e] : world.entities()) {
    if (!u::is_building_type(e.urn())) continue;
    const int d = e.get_int(u::prop::kBrokenness).value_or(0);
    n[std::clamp(e.get_int(u::prop::kBuildingCode).value_or(0), 0, 2)][d <= 0    ? 0
                                                                       : d <= 25 ? 1
                                                                       : d <= 50 ? 2
                                                                       : d <= 75 ? 3
                                                                                 : 4]++;
  }
  return n;
}

TEST(Earthquake, BreaksTheTestMapAsTheRealCollapseSimulatorDid) {
  const auto map = kShared / "rcrs-maps/test/map";
  if (!std::filesystem::exists(map / "map.gml")) GTEST_SKIP() << "needs ../shared (rcrs-maps/test)";
  KernelScenario s = load_kernel_scenario(map, KernelConfig{});
  const EarthquakeResult r = apply_earthquake(s.world, KernelConfig{});
  // collapse.log of the real kernel, test map, random.seed 1023 (a paper-recipe game, 2026-12-24): "Building
  // code WOOD: 28 buildings: 15 none, 0 slight, 5 moderate, 3 severe, 5 destroyed; STEEL: 8: 1, 1, 1, 1, 4;
  // CONCRETE: 1: 1 none".
  const std::array<std::array<int, 5>, 3> real = {{{15, 0, 5, 3, 5}, {1, 1, 1, 1, 4}, {1, 0, 0, 0, 0}}};
  EXPECT_EQ(degree_counts(s.world), real);
  EXPECT_EQ(r.broken_buildings, 20);
}

/// A wooden building 1 with a brigade inside, a road 2 with a brigade on it, and a refuge 3 with one inside.
EntityTable quake_world() {
  EntityTable t;
  for (EntityId id : {1, 3}) {
    Entity b(id, id == 1 ? u::entity::kBuilding : u::entity::kRefuge);
    b.set(u::prop::kBuildingCode, std::int32_t{0});
    b.set(u::prop::kBuildingAreaGround, std::int32_t{100});
    t.insert(b);
  }
  t.insert(Entity(2, u::entity::kRoad));
  for (auto [id, at] : {std::pair{10, 1}, std::pair{11, 2}, std::pair{12, 3}}) {
    Entity h(id, u::entity::kFireBrigade);
    h.set(u::prop::kPosition, std::int32_t{at});
    t.insert(h);
  }
  return t;
}

TEST(Earthquake, BuriesWhoStandsInABrokenWoodenBuildingOnly) {
  // Certain destruction: a wooden building always breaks, at 100 ± 5.
  KernelConfig c;
  c.parse(
      "collapse.wood.p-destroyed: 1\ncollapse.wood.p-severe: 0\ncollapse.wood.p-moderate: "
      "0\ncollapse.wood.p-slight: 0\n");
  EntityTable t = quake_world();
  const EarthquakeResult r = apply_earthquake(t, c);
  EXPECT_GT(t.find(1)->get_int(u::prop::kBrokenness).value_or(0), 75);
  EXPECT_EQ(r.buried, (std::vector<EntityId>{10}));
  EXPECT_EQ(t.find(10)->get_int(u::prop::kBuriedness), 60);  // misc.buriedness.wood.all.value
  EXPECT_FALSE(t.find(11)->get_int(u::prop::kBuriedness).has_value()) << "on a road";
  EXPECT_FALSE(t.find(12)->get_int(u::prop::kBuriedness).has_value()) << "a refuge buries nobody";
  // Nothing breaks: nobody is buried.
  KernelConfig none;
  none.parse(
      "collapse.wood.p-destroyed: 0\ncollapse.wood.p-severe: 0\ncollapse.wood.p-moderate: "
      "0\ncollapse.wood.p-slight: 0\n");
  EntityTable calm = quake_world();
  EXPECT_TRUE(apply_earthquake(calm, none).buried.empty());
  EXPECT_EQ(calm.find(1)->get_int(u::prop::kBrokenness), 0);
  // Switched off, the world is untouched.
  KernelConfig off = c;
  off.set("kernel-collapse.earthquake", "false");
  EntityTable quiet = quake_world();
  EXPECT_EQ(apply_earthquake(quiet, off).broken_buildings, 0);
  EXPECT_FALSE(quiet.find(1)->get_int(u::prop::kBrokenness).has_value());
  KernelConfig bad;
  bad.set("collapse.steel.p-severe", "1.5");
  EXPECT_THROW(apply_earthquake(quiet, bad), std::runtime_error);
}

}  // namespace
}  // namespace rcrs::kernel
