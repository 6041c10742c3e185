// The resq-fire growth model against traces of the real fire simulator (its energy log, paper-201 fire-only
// at the kernel's default seed).
#include "agent/fire_growth.h"

#include <gtest/gtest.h>

#include <vector>

namespace rcrs::agent {
namespace {

TEST(FireGrowth, WaterPerDegreeIsTheMaterialsCapacityOverThreeMetreFloors) {
  // resq-fire: capacity = volume x 1.1 (wood), 1.0 (steel), 1.5 (concrete); one unit of water takes 20.
  // Building 960 of the test map (244 m², one floor, wood) has capacity 805.2: 805.2 / 20 / 244 = 0.165.
  EXPECT_NEAR(water_per_m2_degree(Material::kWood), 805.2 / 20.0 / 244.0, 1e-9);
  EXPECT_NEAR(water_per_m2_degree(Material::kSteel), 0.15, 1e-9);
  EXPECT_NEAR(water_per_m2_degree(Material::kConcrete), 0.225, 1e-9);
  EXPECT_EQ(material_of(0), Material::kWood);
  EXPECT_EQ(material_of(1), Material::kSteel);
  EXPECT_EQ(material_of(2), Material::kConcrete);
  EXPECT_EQ(material_of(7), Material::kWood);  // an unknown code: the map default
}

TEST(FireGrowth, WoodGrowsFasterThanSteelAndSteelThanConcreteWhileFuelLasts) {
  for (const double t : {60.0, 150.0, 300.0, 500.0}) {
    const double wood = growth_per_step(Material::kWood, 1, t);
    const double steel = growth_per_step(Material::kSteel, 1, t);
    const double concrete = growth_per_step(Material::kConcrete, 1, t);
    EXPECT_GT(wood, steel) << t;
    EXPECT_GT(steel, concrete) << t;
    EXPECT_GT(concrete, 1.0) << t;
  }
  // A young wood fire grows by a third of its temperature a step, an old one by much less.
  EXPECT_NEAR(growth_per_step(Material::kWood, 1, 90), 1.34, 0.01);
  EXPECT_LT(growth_per_step(Material::kWood, 1, 450), 1.15);
  // Past fieryness 1 it hardly grows; at fieryness 3 it cools.
  EXPECT_LT(growth_per_step(Material::kWood, 2, 300), 1.05);
  EXPECT_LT(growth_per_step(Material::kWood, 3, 300), 1.0);
}

TEST(FireGrowth, CarriesAWateredFireForwardAsTheRealSimulatorDid) {
  // Building 956 (50 m², three floors of wood) at 299.6 degrees took one spray of 3000 a step for three steps:
  // resq-fire logged 248.2, 197.4 and 116.8 degrees after them.
  const std::vector<double> real = {248.2, 197.4, 116.8};
  for (std::size_t n = 1; n <= real.size(); ++n) {
    const FireEstimate e = carry_forward(Material::kWood, 1, 299.6, 150, std::vector<double>(n, 3000.0));
    EXPECT_FALSE(e.out);
    EXPECT_NEAR(e.temperature, real[n - 1], 0.1 * real[n - 1]) << n << " sprays";
  }
  // The linear estimate (the water's degrees taken from the temperature, 25 degrees gained a step) would have
  // had it out after them: 299.6 + 3 x 25 - 3 x 3000 / 24.75 < 47.
  EXPECT_LT(299.6 + 3 * 25 - 3 * 3000 / (0.165 * 150), 47.0);
}

TEST(FireGrowth, OneSprayDoesNotPutOutWhatTwoDo) {
  // Building 960 (244 m², one floor, wood) seen at 97 degrees: resq-fire's first spray of 3000 left it at 49
  // degrees, still burning, the second put it out.
  const double need = water_to_put_out(Material::kWood, 1, 97, 244);
  EXPECT_GT(need, 3000.0);
  EXPECT_LT(need, 6000.0);
  EXPECT_FALSE(carry_forward(Material::kWood, 1, 97, 244, {3000}).out);
  const FireEstimate two = carry_forward(Material::kWood, 1, 97, 244, {3000, 3000});
  EXPECT_TRUE(two.out);
  EXPECT_GE(two.temperature, 0.0);
  // Water that covers the need puts it out in the coming step, less does not.
  EXPECT_TRUE(carry_forward(Material::kWood, 1, 97, 244, {need + 1}).out);
  EXPECT_FALSE(carry_forward(Material::kWood, 1, 97, 244, {need - 100}).out);
}

TEST(FireGrowth, AnUnwateredFireGrowsAndOutIsFinal) {
  const FireEstimate grown = carry_forward(Material::kWood, 1, 100, 100, {0, 0, 0});
  EXPECT_FALSE(grown.out);
  EXPECT_GT(grown.temperature, 100 * 1.3 * 1.3 * 1.2);
  // Put out in the first step, it stays out whatever follows.
  const FireEstimate out = carry_forward(Material::kWood, 1, 60, 50, {9000, 0, 0, 0});
  EXPECT_TRUE(out.out);
  EXPECT_EQ(out.temperature, 0.0);
  // No water and no steps: the sighting itself.
  EXPECT_EQ(carry_forward(Material::kSteel, 1, 250, 80, {}).temperature, 250.0);
  // Cooling it further than just out takes the water of the extra degrees; no target above the ignition point.
  EXPECT_NEAR(
      water_to_put_out(Material::kWood, 1, 97, 244, 20) - water_to_put_out(Material::kWood, 1, 97, 244),
      27 * 0.165 * 244, 1e-6);
  EXPECT_EQ(water_to_put_out(Material::kWood, 1, 97, 244, 80), water_to_put_out(Material::kWood, 1, 97, 244));
  // A cold building needs nothing.
  EXPECT_EQ(water_to_put_out(Material::kWood, 1, 20, 100), 0.0);
}

TEST(FireGrowth, AFireCarriedForwardStopsAtItsMaterialsPeak) {
  // A wood fire seen at 450 degrees 30 cycles ago: the growth alone would give 450 × 1.14^30, some 23,000
  // degrees; resq-fire's wood fires peak below 900.
  const FireEstimate old = carry_forward(Material::kWood, 1, 450, 200, std::vector<double>(30, 0.0));
  EXPECT_FALSE(old.out);
  EXPECT_EQ(old.temperature, peak_temperature(Material::kWood));
  EXPECT_LT(peak_temperature(Material::kConcrete), peak_temperature(Material::kSteel));
  EXPECT_LT(peak_temperature(Material::kSteel), peak_temperature(Material::kWood));
  // The need of a fire at its peak is that of the peak, not of a step's growth beyond it.
  const double at_peak = water_to_put_out(Material::kSteel, 1, 500, 100);
  EXPECT_NEAR(at_peak, 0.15 * 100 * (500 - kIgnitionDegrees), 1e-6);
  // A sighting hotter than the peak is believed, and not grown further.
  EXPECT_EQ(carry_forward(Material::kSteel, 1, 620, 100, {0, 0}).temperature, 620.0);
  EXPECT_NEAR(water_to_put_out(Material::kSteel, 1, 620, 100), 0.15 * 100 * (620 - kIgnitionDegrees), 1e-6);
  // Water still cools a fire held at its peak.
  EXPECT_NEAR(carry_forward(Material::kWood, 1, 900, 100, {1650}).temperature, 800.0, 1e-9);
}

}  // namespace
}  // namespace rcrs::agent
