// The mini kernel's resq-fire model: java.util.Random's sequence, the physics on hand-drawn buildings, and the
// whole model against resq-fire's own trace of a 150-step free burn on the test map (../shared/calibration),
// which it repeats to single precision.
#include "mini_kernel/kernel_resq_fire.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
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

TEST(JavaRandom, RepeatsJavaUtilRandom) {
  // Values printed by java.util.Random (OpenJDK 17) for these seeds.
  JavaRandom r(1023);
  EXPECT_EQ(r.next(32), -1239744586);
  EXPECT_DOUBLE_EQ(r.next_double(), 0.7494966442996145);
  EXPECT_DOUBLE_EQ(r.next_gaussian(), -0.5852126297518162);
  EXPECT_DOUBLE_EQ(r.next_gaussian(), 0.0806060900677707);
  EXPECT_DOUBLE_EQ(r.next_gaussian(), 0.8982238556166066);
  JavaRandom q(-5);
  EXPECT_DOUBLE_EQ(q.next_double(), 0.26930095796932485);
  EXPECT_DOUBLE_EQ(q.next_gaussian(), -1.537318444200694);
}

/// A rectangle building of `w` × `h` mm at (x, y), with `floors` and `code`.
Entity box_building(EntityId id, std::int32_t urn_type, int x, int y, int w, int h, int floors = 1,
                    int code = 0) {
  Entity e(id, urn_type);
  std::vector<Edge> edges = {
      {x, y, x + w, y, 0}, {x + w, y, x + w, y + h, 0}, {x + w, y + h, x, y + h, 0}, {x, y + h, x, y, 0}};
  e.set(u::prop::kEdges, edges);
  e.set(u::prop::kX, std::int32_t{x + w / 2});
  e.set(u::prop::kY, std::int32_t{y + h / 2});
  e.set(u::prop::kBuildingAreaGround, std::int32_t{w / 1000 * (h / 1000)});
  e.set(u::prop::kBuildingAreaTotal, std::int32_t{w / 1000 * (h / 1000) * floors});
  e.set(u::prop::kFloors, std::int32_t{floors});
  e.set(u::prop::kBuildingCode, std::int32_t{code});
  return e;
}

/// Three 10 × 10 m wooden buildings of `floors`: 1 and 2 one metre apart, 3 far away; a refuge 4 beside 2.
EntityTable row_world(int floors = 1) {
  EntityTable t;
  t.insert(box_building(1, u::entity::kBuilding, 0, 0, 10000, 10000, floors));
  t.insert(box_building(2, u::entity::kBuilding, 11000, 0, 10000, 10000, floors));
  t.insert(box_building(3, u::entity::kBuilding, 150000, 150000, 10000, 10000, floors));
  t.insert(box_building(4, u::entity::kRefuge, 11000, 11000, 10000, 10000, floors));
  return t;
}

TEST(ResqFireModel, SizesBuildingsAsResqFire) {
  EntityTable t;
  t.insert(box_building(7, u::entity::kBuilding, 0, 0, 20000, 10000, 3, 1));  // steel, 200 m², 3 floors
  ResqFireModel m(t, ResqFireParams{}, 1023);
  const BuildingFire* b = m.find(7);
  ASSERT_NE(b, nullptr);
  EXPECT_FLOAT_EQ(b->capacity, 200 * 3 * 3 * 1.0f);        // volume 1,800 m³ × steel's 1.0
  EXPECT_FLOAT_EQ(b->initial_fuel, 200 * 3 * 3 * 800.0f);  // × steel's 800 per m³
  EXPECT_EQ(m.find(8), nullptr);
  EXPECT_FALSE(m.ignite(8));
  EXPECT_FALSE(m.add_water(8, 100));
}

TEST(ResqFireModel, IgnitionBurnsAndSpreadsToTheNeighbourOnly) {
  ResqFireModel m(row_world(3), ResqFireParams{}, 1023);
  EXPECT_GT(m.connection(1, 2), 0.05);  // a quarter of 1's rays leave through the wall facing 2
  EXPECT_EQ(m.connection(1, 3), 0.0);
  ASSERT_TRUE(m.ignite(1));
  EXPECT_FALSE(m.ignite(4));  // a refuge does not burn
  EXPECT_NEAR(m.find(1)->temperature(), 47 * 1.5, 1e-3);
  int caught = -1;
  for (int t = 1; t <= 80 && caught < 0; ++t) {
    m.step();
    if (m.find(2)->fieryness == 1) caught = t;
  }
  EXPECT_GT(caught, 3) << "the neighbour heats up over several cycles";
  EXPECT_LT(caught, 40) << "one metre away, it catches";
  EXPECT_EQ(m.find(3)->fieryness, 0);
  EXPECT_EQ(m.find(4)->fieryness, 0);
  EXPECT_GT(m.find(4)->temperature(), 0.0) << "the refuge warms without burning";
  EXPECT_GT(m.air_temperature(5000, 5000), 0.0);
  EXPECT_EQ(m.air_temperature(-1e6, 0), 0.0);
}

TEST(ResqFireModel, WaterPutsAYoungFireOutAndStaysInTheStore) {
  ResqFireModel m(row_world(), ResqFireParams{}, 1023);
  ASSERT_TRUE(m.ignite(1));
  m.step();
  const BuildingFire* b = m.find(1);
  ASSERT_EQ(b->fieryness, 1);
  const double energy = b->energy;
  // 3,000 units remove up to 60,000 energy: more than the 100 m² fire holds, so it goes out at 0 degrees
  // and the unused water stays in the building.
  ASSERT_LT(energy, 3000 * 20.0);
  ASSERT_TRUE(m.add_water(1, 3000));
  m.step();
  EXPECT_EQ(b->fieryness, 5);
  EXPECT_LT(b->temperature(), 1.0);
  EXPECT_GT(b->water, 0.0);
  EXPECT_TRUE(b->ever_watered);
  for (int t = 0; t < 30; ++t) m.step();
  EXPECT_EQ(m.find(2)->fieryness, 0) << "put out in time, the fire never reached its neighbour";
}

TEST(ResqFireModel, DeterministicForASeedAndTheBurnRateDependsOnIt) {
  auto run = [](std::int64_t seed) {
    ResqFireModel m(row_world(), ResqFireParams{}, seed);
    m.ignite(1);
    for (int t = 0; t < 20; ++t) m.step();
    return m.find(1)->fuel;
  };
  EXPECT_EQ(run(1023), run(1023));
  EXPECT_NE(run(1023), run(7));
}

TEST(ResqFireModel, RaysFromACacheFileThatMatchesAndSampledOtherwise) {
  const EntityTable world = row_world();
  ResqFireModel sampled(world, ResqFireParams{}, 1023);
  EXPECT_FALSE(sampled.rays_from_cache());
  const auto dir = std::filesystem::temp_directory_path() / ("resq-rays-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream out(dir / (std::to_string(sampled.map_hash()) + ".rays"));
    out << "0.0025\n";
    // building centroids (x, y), then (x, y, weight) per connected building
    out << "5000\n5000\n1\n16000\n5000\n0.25\n";
    out << "16000\n5000\n1\n5000\n5000\n0.125\n";
    out << "155000\n155000\n0\n";
    out << "16000\n16000\n0\n";
  }
  ResqFireParams p;
  p.rays_dir = dir.string();
  ResqFireModel cached(world, p, 1023);
  EXPECT_TRUE(cached.rays_from_cache());
  EXPECT_FLOAT_EQ(cached.connection(1, 2), 0.25f);
  EXPECT_FLOAT_EQ(cached.connection(2, 1), 0.125f);
  EXPECT_EQ(cached.connection(2, 4), 0.0);
  // A file of that name naming a building the map does not have is not used.
  {
    std::ofstream out(dir / (std::to_string(sampled.map_hash()) + ".rays"));
    out << "0.0025\n5000\n5000\n1\n99999\n5000\n0.25\n";
  }
  ResqFireModel mismatched(world, p, 1023);
  EXPECT_FALSE(mismatched.rays_from_cache());
  EXPECT_DOUBLE_EQ(mismatched.connection(1, 2), sampled.connection(1, 2));
  std::filesystem::remove_all(dir);
}

TEST(ResqFireModel, BadInputIsNamed) {
  EntityTable t;
  Entity flat(5, u::entity::kBuilding);
  flat.set(u::prop::kBuildingAreaGround, std::int32_t{0});
  t.insert(flat);
  EXPECT_THROW(ResqFireModel(t, ResqFireParams{}, 1), std::runtime_error);
  KernelConfig c;
  c.set("fire-model.kind", "lava");
  EXPECT_THROW(make_fire_simulation(row_world(), c, 1), std::runtime_error);
  c.set("fire-model.kind", "resq");
  EXPECT_EQ(make_fire_simulation(row_world(), c, 1)->kind(), "resq");
  c.set("fire-model.kind", "outline");
  EXPECT_EQ(make_fire_simulation(row_world(), c, 1)->kind(), "outline");
  KernelConfig bad;
  bad.set("resq-fire.cell_size", "0");
  EXPECT_THROW(ResqFireParams::from_config(bad), std::runtime_error);
}

TEST(ResqFireModel, ShippedConfigStatesResqFiresValuesAndEveryKeyIsRead) {
  KernelConfig from_file;
  from_file.load_file(std::filesystem::path(RCRS_SOURCE_DIR) / "config" / "fire-model.cfg");
  EXPECT_EQ(from_file.get("fire-model.kind"), "resq");
  const ResqFireParams shipped = ResqFireParams::from_config(from_file), built_in;
  EXPECT_EQ(shipped.cell_size, built_in.cell_size);
  EXPECT_EQ(shipped.air_to_building_flow, built_in.air_to_building_flow);
  EXPECT_EQ(shipped.energy_loss, built_in.energy_loss);
  EXPECT_EQ(shipped.radiation_coefficient, built_in.radiation_coefficient);
  EXPECT_EQ(shipped.capacity, built_in.capacity);
  EXPECT_EQ(shipped.energy, built_in.energy);
  EXPECT_EQ(shipped.ignition, built_in.ignition);
  EXPECT_EQ(shipped.burn_rate_deviation, built_in.burn_rate_deviation);
  EXPECT_EQ(shipped.max_ray_distance, built_in.max_ray_distance);
  KernelConfig changed;
  changed.set("resq-fire.energy_loss", "0.5");
  changed.set("resq-fire.steel_capacity", "2");
  changed.set("resq-fire.refuge_inflammable", "true");
  const ResqFireParams c = ResqFireParams::from_config(changed);
  EXPECT_FLOAT_EQ(c.energy_loss, 0.5f);
  EXPECT_FLOAT_EQ(c.capacity[1], 2.0f);
  EXPECT_TRUE(c.refuge_inflammable);
}

// --- Against resq-fire itself -------------------------------------------------------------------------

struct TraceRow {
  int fieryness;
  double energy;  // NaN where the trace has none
};

/// fire_free3_steps.csv: (step, building) -> fieryness and energy.
std::map<std::pair<int, EntityId>, TraceRow> read_trace(const std::filesystem::path& file) {
  std::map<std::pair<int, EntityId>, TraceRow> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() < 6) continue;
    rows[{std::stoi(cells[0]), static_cast<EntityId>(std::stoi(cells[1]))}] = {
        std::stoi(cells[2]), cells[5].empty() ? std::nan("") : std::stod(cells[5])};
  }
  return rows;
}

TEST(ResqFireModel, PlaysResqFiresOwnFreeBurnOfTheTestMap) {
  const auto map = kShared / "rcrs-maps/test/map";
  const auto calibration = kShared / "calibration";
  const auto rays = kShared / "rcrs-server/rays";
  if (!std::filesystem::exists(map / "map.gml") ||
      !std::filesystem::exists(calibration / "fire_free3_steps.csv") || !std::filesystem::exists(rays)) {
    GTEST_SKIP() << "needs ../shared (rcrs-maps/test, calibration, rcrs-server/rays)";
  }
  KernelScenario s = load_kernel_scenario(map, KernelConfig{});
  // The floors and materials that game's kernel drew, from the calibration's building list.
  {
    std::ifstream in(calibration / "fire_free3_buildings.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<std::string> c;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
      Entity* b = s.world.find_mutable(static_cast<EntityId>(std::stoi(c[0])));
      ASSERT_NE(b, nullptr) << c[0];
      b->set(u::prop::kFloors, std::int32_t{std::stoi(c[6])});
      b->set(u::prop::kBuildingCode, std::int32_t{std::stoi(c[7])});
      b->set(u::prop::kBuildingAreaTotal, std::int32_t{std::stoi(c[5])});
    }
  }
  ResqFireParams p;
  p.rays_dir = rays.string();
  ResqFireModel m(s.world, p, 1023);
  EXPECT_TRUE(m.rays_from_cache()) << "the test map's hash " << m.map_hash()
                                   << " names resq-fire's ray cache";
  for (EntityId f : {956, 937, 945}) ASSERT_TRUE(m.ignite(f));
  const auto trace = read_trace(calibration / "fire_free3_steps.csv");
  int compared = 0, same_fieryness = 0;
  double worst_relative = 0;
  for (int t = 1; t <= 150; ++t) {
    m.step();
    for (const BuildingFire& b : m.buildings()) {
      auto it = trace.find({t, b.id});
      if (it == trace.end()) continue;
      ++compared;
      same_fieryness += it->second.fieryness == b.fieryness ? 1 : 0;
      if (!std::isnan(it->second.energy) && it->second.energy > 1000) {
        worst_relative = std::max(worst_relative, std::abs(b.energy - it->second.energy) / it->second.energy);
      }
    }
    if (t == 1) {
      EXPECT_NEAR(m.find(937)->energy, trace.at({1, 937}).energy, 1.0) << "step 1, the steel 937";
    }
  }
  EXPECT_GT(compared, 30 * 150);
  // The same physics, the same rays, the same random burn rates: every building's fieryness at every step
  // as resq-fire logged it, and its energy to single precision (5e-6 relative when this was written).
  EXPECT_EQ(same_fieryness, compared);
  EXPECT_LT(worst_relative, 1e-4) << "the largest relative energy error of a building holding heat";
}

TEST(ResqFireModel, SamplesTheRaysResqFireCachedForTheTestMapAndSakae) {
  // resq-fire sampled these maps' rays once (rcrs-server/rays/<hash>.rays) with java.util.Random at the default
  // seed; the mini kernel's own sampling at that seed finds the same hits, ray for ray.
  const auto rays = kShared / "rcrs-server/rays";
  for (const char* name : {"rcrs-maps/test/map", "rcrs-maps/sakae/map"}) {
    const auto map = kShared / name;
    if (!std::filesystem::exists(map / "map.gml") || !std::filesystem::exists(rays)) {
      GTEST_SKIP() << "needs ../shared (" << name << ", rcrs-server/rays)";
    }
    const KernelScenario s = load_kernel_scenario(map, KernelConfig{});
    ResqFireParams p;
    p.rays_dir = rays.string();
    const ResqFireModel cached(s.world, p, 1023);
    const ResqFireModel sampled(s.world, ResqFireParams{}, 1023);
    ASSERT_TRUE(cached.rays_from_cache()) << name;
    ASSERT_FALSE(sampled.rays_from_cache()) << name;
    int pairs = 0, differ = 0;
    for (const BuildingFire& a : cached.buildings()) {
      for (const BuildingFire& b : cached.buildings()) {
        const double c = cached.connection(a.id, b.id), d = sampled.connection(a.id, b.id);
        if (c > 0 || d > 0) ++pairs;
        if (c != d) ++differ;
      }
    }
    EXPECT_GT(pairs, 300) << name;
    EXPECT_EQ(differ, 0) << name << ": " << differ << " of " << pairs << " connections differ";
  }
}

}  // namespace
}  // namespace rcrs::kernel
