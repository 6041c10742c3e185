// The real GIS's random floors and building codes: uncommons-maths' Mersenne Twister as rescuecore2 seeds it,
// and the test map's buildings as the real kernel drew them at the default seed (../shared/calibration).
#include "mini_kernel/kernel_gis.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mini_kernel/kernel_config.h"
#include "mini_kernel/kernel_engine.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
namespace {

namespace u = rcrs::urn;
const std::filesystem::path kShared = RCRS_SHARED_DIR;

// rcrs-server's gis.cfg (the stock kernel configuration).
constexpr const char* kGisConfig =
    "gis.map.floor-placement.random=true\n"
    "gis.map.floor-placement.random.floor-rate.1=2\n"
    "gis.map.floor-placement.random.floor-rate.2=1\n"
    "gis.map.floor-placement.random.floor-rate.3=1\n"
    "gis.map.building-code-placement.random = true\n"
    "gis.map.building-code-placement.random.code-rate.0=75\n"
    "gis.map.building-code-placement.random.code-rate.1=20\n"
    "gis.map.building-code-placement.random.code-rate.2=5\n";

TEST(JavaMersenneTwister, RepeatsRescuecoreConfigRandom) {
  // Printed by rescuecore2's Config.getRandom() with random.seed 1023: ten nextInt(4).
  JavaMersenneTwister r(JavaMersenneTwister::seed_from_config("1023"));
  std::vector<int> got;
  for (int i = 0; i < 10; ++i) got.push_back(r.next_int(4));
  EXPECT_EQ(got, (std::vector<int>{0, 2, 3, 3, 2, 3, 3, 1, 3, 1}));
}

TEST(JavaMersenneTwister, SeedIsTheConfigValueReadAsHexadecimal) {
  using Seed = std::array<std::uint8_t, 16>;
  EXPECT_EQ(JavaMersenneTwister::seed_from_config("1023"), (Seed{0x10, 0x23}));
  EXPECT_EQ(JavaMersenneTwister::seed_from_config("1"), (Seed{0x01}));
  EXPECT_EQ(JavaMersenneTwister::seed_from_config("80"), (Seed{0x00, 0x80}));  // a sign byte, as BigInteger
  EXPECT_EQ(JavaMersenneTwister::seed_from_config("-1"), (Seed{0xff}));
  EXPECT_THROW(JavaMersenneTwister::seed_from_config("seed"), std::invalid_argument);
  EXPECT_THROW(JavaMersenneTwister::seed_from_config(""), std::invalid_argument);
}

TEST(GisPlacement, DrawsTheTestMapsBuildingsAsTheRealKernelDid) {
  const auto map = kShared / "rcrs-maps/test/map";
  const auto csv = kShared / "calibration/fire_free3_buildings.csv";
  if (!std::filesystem::exists(map / "map.gml") || !std::filesystem::exists(csv)) {
    GTEST_SKIP() << "needs ../shared (rcrs-maps/test, calibration)";
  }
  KernelConfig c;
  c.parse(kGisConfig);
  const KernelScenario s = load_kernel_scenario(map, c);
  EXPECT_EQ(load_kernel_scenario(map, KernelConfig{}).world.find(936)->get_int(u::prop::kFloors),
            s.world.find(936)->get_int(u::prop::kFloors))
      << "the mini kernel's defaults are rcrs-server's gis.cfg";
  KernelConfig off;
  off.parse("gis.map.floor-placement.random: false\ngis.map.building-code-placement.random: false\n");
  const KernelScenario gml = load_kernel_scenario(map, off);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  int compared = 0, same = 0, changed_from_gml = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> x;
    std::stringstream ss(line);
    for (std::string y; std::getline(ss, y, ',');) x.push_back(y);
    const Entity* b = s.world.find(std::stoi(x[0]));
    ASSERT_NE(b, nullptr) << x[0];
    ++compared;
    const bool ok = b->get_int(u::prop::kFloors) == std::stoi(x[6]) &&
                    b->get_int(u::prop::kBuildingCode) == std::stoi(x[7]) &&
                    b->total_area() == std::stoi(x[5]);
    EXPECT_TRUE(ok) << "building " << x[0] << ": real " << x[6] << " floors, code " << x[7];
    same += ok ? 1 : 0;
    const Entity* g = gml.world.find(std::stoi(x[0]));
    changed_from_gml += g->get_int(u::prop::kFloors) != b->get_int(u::prop::kFloors) ? 1 : 0;
  }
  EXPECT_EQ(compared, 37);
  EXPECT_EQ(same, compared);
  EXPECT_GT(changed_from_gml, 10) << "without the keys the GML's one floor stays";
}

TEST(GisPlacement, DrawsTheHumanIdsTheRealKernelGave) {
  const auto map = kShared / "rcrs-maps/test/map";
  if (!std::filesystem::exists(map / "map.gml")) GTEST_SKIP() << "needs ../shared (rcrs-maps/test)";
  // After the 74 draws of the 37 buildings' floors and codes, the next draw of the kernel's generator names
  // the scenario's first fire brigade: 210552869 in every test-map game of the real kernel at the default seed
  // (its decision logs, 2026-12-24).
  const KernelScenario s = load_kernel_scenario(map, KernelConfig{});
  ASSERT_FALSE(s.agents.empty());
  EXPECT_EQ(s.agents.front().id, 210552869);
  EXPECT_EQ(s.world.find(210552869)->urn(), u::entity::kFireBrigade);
  EXPECT_EQ(s.world.find(210552869)->position(), 256);
  KernelConfig consecutive;
  consecutive.set("senario.human.random-id", "false");
  const KernelScenario c = load_kernel_scenario(map, consecutive);
  EXPECT_LT(c.agents.front().id, 10000) << "the largest area id + 1";
}

TEST(GisPlacement, OffWhenConfiguredSoAndMissingRatesAreNamed) {
  EntityTable t;
  Entity b(5, u::entity::kBuilding);
  b.set(u::prop::kFloors, std::int32_t{1});
  b.set(u::prop::kBuildingAreaGround, std::int32_t{100});
  t.insert(b);
  KernelConfig off;
  off.parse("gis.map.floor-placement.random: false\ngis.map.building-code-placement.random: false\n");
  EXPECT_EQ(apply_gis_placement(t, off, {5}), 0);
  EXPECT_EQ(t.find(5)->get_int(u::prop::kFloors), 1);
  KernelConfig c = off;
  c.parse(
      "gis.map.floor-placement.random=true\ngis.map.floor-placement.random.floor-rate.1=0\n"
      "gis.map.floor-placement.random.floor-rate.2=0\ngis.map.floor-placement.random.floor-rate.3=1\n");
  EXPECT_EQ(apply_gis_placement(t, c, {5}), 1);
  EXPECT_EQ(t.find(5)->get_int(u::prop::kFloors), 3);  // the only floor count with a rate
  EXPECT_EQ(t.find(5)->total_area(), 300);
  KernelConfig missing = off;
  missing.parse("gis.map.building-code-placement.random=true\ngis.map.max-building-code=3\n", "<test>");
  try {
    apply_gis_placement(t, missing, {5});
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("code-rate.3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rcrs::kernel
