#include "mini_kernel/kernel_collapse.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mini_kernel/java_random.h"
#include "mini_kernel/kernel_config.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
namespace {

namespace u = rcrs::urn;

constexpr const char* kCodes[3] = {"wood", "steel", "concrete"};

}  // namespace

EarthquakeResult apply_earthquake(EntityTable& world, const KernelConfig& config) {
  EarthquakeResult result;
  if (!config.get_bool("kernel-collapse.earthquake", true)) return result;
  // collapse.cfg: per building code the cumulative chance of destroyed, severe, moderate, slight.
  static constexpr std::array<std::array<double, 4>, 3> kP = {
      {{0.2, 0.15, 0.15, 0.1}, {0.2, 0.2, 0.2, 0.2}, {0.35, 0.25, 0.2, 0.1}}};
  static constexpr const char* kDegrees[4] = {"destroyed", "severe", "moderate", "slight"};
  static constexpr std::array<double, 4> kMean = {100, 75, 50, 25};
  std::array<std::array<double, 4>, 3> cum{};
  for (int c = 0; c < 3; ++c) {
    double acc = 0;
    for (int d = 0; d < 4; ++d) {
      const std::string key = std::string("collapse.") + kCodes[c] + ".p-" + kDegrees[d];
      // The simulator reads these as floats.
      const double p = static_cast<float>(config.get_double(key, kP[c][d]));
      if (!(p >= 0 && p <= 1)) throw std::runtime_error(key + ": a probability must be in 0..1");
      acc += p;
      cum[c][d] = acc;
    }
  }
  std::array<double, 4> mean{}, sd{};
  for (int d = 0; d < 4; ++d) {
    mean[d] =
        static_cast<float>(config.get_double(std::string("collapse.") + kDegrees[d] + ".mean", kMean[d]));
    sd[d] = static_cast<float>(config.get_double(std::string("collapse.") + kDegrees[d] + ".sd", 5));
  }
  std::vector<EntityId> all, buildings;
  for (const auto& [id, e] : world.entities()) {
    all.push_back(id);
    if (u::is_building_type(e.urn())) buildings.push_back(id);
  }
  std::sort(all.begin(), all.end());
  std::sort(buildings.begin(), buildings.end());
  const std::uint32_t model_cap = java_grown_table(all.size());
  const std::uint32_t set_cap = java_grown_table(buildings.size());
  // The collapse simulator's building set, filled from its entity map (bucket order, then the map's).
  std::stable_sort(buildings.begin(), buildings.end(), [&](EntityId a, EntityId b) {
    const std::uint32_t sa = java_bucket(a, set_cap), sb = java_bucket(b, set_cap);
    if (sa != sb) return sa < sb;
    return java_bucket(a, model_cap) < java_bucket(b, model_cap);
  });
  // Each simulator process has its own Config and so its own generator of the same seed.
  JavaMersenneTwister collapse = config_random(config);
  for (EntityId id : buildings) {
    Entity* b = world.find_mutable(id);
    const int code = std::clamp(b->get_int(u::prop::kBuildingCode).value_or(0), 0, 2);
    const double d = collapse.next_double();
    int damage = 0;
    for (int k = 0; k < 4; ++k) {
      if (d < cum[code][k]) {
        damage = static_cast<int>(collapse.next_gaussian() * sd[k] + mean[k]);
        break;
      }
    }
    damage = std::clamp(damage, 0, 100);
    b->set(u::prop::kBrokenness, std::int32_t{damage});
    result.broken_buildings += damage > 0 ? 1 : 0;
  }
  // The misc simulator: one java.util.Random per human, seeded by its own twister's nextLong in the order of
  // its entity map; a human in a newly broken building is buried when the first draw is below the rate.
  std::vector<EntityId> by_map = all;
  std::stable_sort(by_map.begin(), by_map.end(), [&](EntityId a, EntityId b) {
    return java_bucket(a, model_cap) < java_bucket(b, model_cap);
  });
  JavaMersenneTwister misc = config_random(config);
  static constexpr const char* kBury[4] = {"none", "partial", "half", "all"};
  static constexpr std::array<std::array<double, 4>, 3> kRate = {
      {{0, 1, 1, 1}, {0, 0.008, 0.008, 0.008}, {0, 0.008, 0.008, 0.008}}};
  static constexpr std::array<std::array<int, 4>, 3> kValue = {
      {{0, 20, 30, 60}, {0, 20, 35, 70}, {0, 35, 60, 80}}};
  for (EntityId id : by_map) {
    Entity* h = world.find_mutable(id);
    if (!u::is_human_type(h->urn())) continue;
    JavaRandom own(misc.next_long());
    const Entity* at = h->position() ? world.find(*h->position()) : nullptr;
    if (at == nullptr || !u::is_building_type(at->urn()) || at->urn() == u::entity::kRefuge) continue;
    const int brokenness = at->get_int(u::prop::kBrokenness).value_or(0);
    if (brokenness <= 0) continue;
    const int degree = brokenness <= 25 ? 1 : (brokenness <= 50 ? 2 : 3);
    const int code = std::clamp(at->get_int(u::prop::kBuildingCode).value_or(0), 0, 2);
    const std::string key = std::string("misc.buriedness.") + kCodes[code] + "." + kBury[degree];
    const double rate = static_cast<float>(config.get_double(key + ".rate", kRate[code][degree]));
    const auto value = static_cast<std::int32_t>(config.get_int(key + ".value", kValue[code][degree]));
    if (own.next_double() < rate && value > 0) {
      h->set(u::prop::kBuriedness, std::int32_t{h->get_int(u::prop::kBuriedness).value_or(0) + value});
      result.buried.push_back(id);
    }
  }
  std::sort(result.buried.begin(), result.buried.end());
  return result;
}

}  // namespace rcrs::kernel
