// The mini kernel's fire model against the calibration numbers of ../shared/calibration (test map).
#include "mini_kernel/kernel_fire_model.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>

#include "rcrs_protocol/urn.h"
#include "mini_kernel/kernel_engine.h"

namespace rcrs::kernel {
namespace {

const std::filesystem::path kTestMap = std::filesystem::path(RCRS_SHARED_DIR) / "rcrs-maps/test/map";

class KernelFireModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kTestMap / "map.gml")) GTEST_SKIP() << "needs ../shared (rcrs-maps/test)";
    scenario_ = load_kernel_scenario(kTestMap, KernelConfig{});
  }
  KernelFireModel model(std::uint64_t seed = 23) const {
    return KernelFireModel(scenario_.world, FireParams::from_config(KernelConfig{}), seed);
  }
  KernelScenario scenario_;
};

bool on_fire(const KernelFireModel& m, EntityId id) {
  const auto f = m.find(id)->fieryness;
  return f >= 1 && f <= 3;
}

/// The calibration runs' kernel drew 3 floors for 936 (gis.map.floor-placement.random); the GML says 1.
void make_936_three_floors(EntityTable& world) {
  Entity* b = world.find_mutable(936);
  b->set(urn::prop::kFloors, std::int32_t{3});
  b->set(urn::prop::kBuildingAreaTotal, std::int32_t{3 * b->ground_area().value_or(0)});
}

TEST_F(KernelFireModelTest, BuildingsAreSizedByTotalArea) {
  make_936_three_floors(scenario_.world);
  auto m = model();
  const BuildingFire* b936 = m.find(936);
  ASSERT_NE(b936, nullptr);
  EXPECT_EQ(b936->total_area, 843);
  EXPECT_NEAR(b936->initial_fuel, 843 * 3 * 2400.0, 1);  // fs_initial_fuel of the calibration CSV: 6.07e6
  EXPECT_NEAR(b936->capacity, 843 * 3 * 1.1, 1e-6);      // fs_energy_capacity: 2782
  EXPECT_FALSE(m.find(298)->flammable);                  // a refuge
}

TEST_F(KernelFireModelTest, YoungSmallFireDiesWithOneSpray) {
  auto m = model();
  ASSERT_TRUE(m.ignite(949));  // 50 m², wood
  m.step();
  m.step();
  EXPECT_TRUE(on_fire(m, 949));
  m.add_water(949, 3000);
  m.step();
  EXPECT_FALSE(on_fire(m, 949));
  EXPECT_EQ(m.find(949)->fieryness, 5);
}

/// Steps building `id` ignited at step 1 with k brigades of a `tank`, each spraying 3000 a step from step
/// `start`; the number of steps until it is out, or -1 when it still burns `window` steps after `start`.
int steps_to_put_out(const KernelFireModel& base, EntityId id, int k, int start, int tank = 15000,
                     int window = 40) {
  KernelFireModel m = base;
  m.ignite(id);
  for (int t = 1; t < start + window; ++t) {
    if (t >= start && tank >= 3000 && on_fire(m, id)) {
      m.add_water(id, 3000.0 * k);
      tank -= 3000;
    }
    m.step();
    if (t >= start && !on_fire(m, id)) return t - start + 1;
  }
  return -1;
}

TEST_F(KernelFireModelTest, BigBuildingNeedsSeveralBrigadesAtOnce) {
  make_936_three_floors(scenario_.world);
  auto m = model();
  // Measured (water_effectiveness.csv, 936 from step 3, unlimited tanks): k 1 still burning after 48 steps
  // (at fuel 0.016), k 2 out in 6 steps (36000), k 4 in 2 steps (24000, within normal tanks).
  EXPECT_EQ(steps_to_put_out(m, 936, 1, 3, 1000000, 30), -1)
      << "one brigade must not put out the 843 m² fire";
  const int two = steps_to_put_out(m, 936, 2, 3, 1000000);
  const int four = steps_to_put_out(m, 936, 4, 3);
  std::printf("936 (843 m²) from step 3: 2 brigades %d steps, 4 brigades %d steps\n", two, four);
  EXPECT_GT(two, 0);
  EXPECT_LE(two, 10);
  EXPECT_GT(four, 0);
  EXPECT_LE(four, 3);
}

TEST_F(KernelFireModelTest, LargeOneFloorBuildingNeedsMoreThanOneTank) {
  auto m = model();
  // 249 (500 m², wood) from step 10. Measured: k 1 needs 20 steps / 60000 water (more than one tank),
  // k 3 4 steps / 36000; k 5 3 steps.
  EXPECT_EQ(steps_to_put_out(m, 249, 1, 10), -1);
  const int four = steps_to_put_out(m, 249, 4, 10);
  std::printf("249 (500 m²) from step 10: 4 brigades %d steps; 1 brigade unlimited %d steps\n", four,
              steps_to_put_out(m, 249, 1, 10, 1000000));
  EXPECT_GT(four, 0);
  EXPECT_LE(four, 5);
}

TEST_F(KernelFireModelTest, FreeBurnSpreadsAcrossSmallGapsOnly) {
  auto m = model();
  for (EntityId id : {956, 937, 945}) ASSERT_TRUE(m.ignite(id));
  int first_f2_956 = 0, first_f8_956 = 0, caught_957 = 0, ever = 3;
  std::set<EntityId> ignited{956, 937, 945};
  for (int t = 1; t <= 150; ++t) {
    m.step();
    const int f = m.find(956)->fieryness;
    if (f == 2 && !first_f2_956) first_f2_956 = t;
    if (f == 8 && !first_f8_956) first_f8_956 = t;
    if (on_fire(m, 957) && !caught_957) caught_957 = t;
    for (const auto& b : m.buildings()) {
      if (b.fieryness >= 1 && b.fieryness <= 3 && ignited.insert(b.id).second) ++ever;
    }
  }
  std::printf("free burn: 956 fieryness 2 at %d, 8 at %d; 957 caught at %d; %d buildings burnt\n",
              first_f2_956, first_f8_956, caught_957, ever);
  // Measured: 956 fieryness 2 at step 11, burnt out at 56; 957 (1 m gap) caught at 15; 15 buildings in all.
  // Since issue 9's recalibration on resq-fire's table2-301..310 do-nothing games (which burn 17-37 of the
  // 37 buildings in 100 steps) the spread is faster: about 31 buildings here.
  EXPECT_GE(first_f2_956, 6);
  EXPECT_LE(first_f2_956, 20);
  EXPECT_GE(first_f8_956, 40);
  EXPECT_LE(first_f8_956, 100);
  EXPECT_GE(caught_957, 8);
  EXPECT_LE(caught_957, 25);
  EXPECT_GE(ever, 8);
  EXPECT_LE(ever, 34);
  for (EntityId far : {247, 248, 249, 250}) EXPECT_EQ(ignited.count(far), 0u) << far;
  EXPECT_EQ(ignited.count(298), 0u);  // refuge
}

TEST_F(KernelFireModelTest, DeterministicForASeed) {
  auto run = [&](std::uint64_t seed) {
    auto m = model(seed);
    m.ignite(956);
    for (int t = 0; t < 40; ++t) m.step();
    std::vector<double> e;
    for (const auto& b : m.buildings()) e.push_back(b.energy);
    return e;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

}  // namespace
}  // namespace rcrs::kernel
