#include "mini_kernel/kernel_collapse.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mini_kernel/kernel_config.h"
#include "mini_kernel/kernel_gis.h"
#include "mini_kernel/kernel_resq_fire.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
namespace {

namespace u = rcrs::urn;

std::uint32_t spread(EntityId id) {
  const auto h = static_cast<std::uint32_t>(id);
  return h ^ (h >> 16);
}
/// The table size of a java.util.HashMap/HashSet grown from 16 by insertions.
std::uint32_t grown_table(std::size_t n) {
  std::uint32_t cap = 16;
  while (static_cast<double>(n) > 0.75 * cap) cap *= 2;
  return cap;
}

/// java.util.Random's nextDouble/nextGaussian over the Mersenne Twister's bits (uncommons' RNGs extend Random).
class TwisterDraws {
 public:
  explicit TwisterDraws(JavaMersenneTwister& mt) : mt_(mt) {}
  double next_double() {
    const auto hi = static_cast<std::int64_t>(mt_.next(26));
    const auto lo = static_cast<std::int64_t>(mt_.next(27));
    return static_cast<double>((hi << 27) + lo) * 0x1.0p-53;
  }
  double next_gaussian() {
    if (have_) {
      have_ = false;
      return cached_;
    }
    double v1, v2, s;
    do {
      v1 = 2 * next_double() - 1;
      v2 = 2 * next_double() - 1;
      s = v1 * v1 + v2 * v2;
    } while (s >= 1 || s == 0);
    const double m = std::sqrt(-2 * std::log(s) / s);
    cached_ = v2 * m;
    have_ = true;
    return v1 * m;
  }
  std::int64_t next_long() {
    const auto hi = static_cast<std::int32_t>(mt_.next(32));
    const auto lo = static_cast<std::int32_t>(mt_.next(32));
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(static_cast<std::int64_t>(hi)) << 32) +
           static_cast<std::int64_t>(lo);
  }

 private:
  JavaMersenneTwister& mt_;
  double cached_ = 0;
  bool have_ = false;
};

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
  const std::uint32_t model_cap = grown_table(all.size());
  const std::uint32_t set_cap = grown_table(buildings.size());
  // The collapse simulator's building set, filled from its entity map (bucket order, then the map's).
  std::stable_sort(buildings.begin(), buildings.end(), [&](EntityId a, EntityId b) {
    const std::uint32_t sa = spread(a) & (set_cap - 1), sb = spread(b) & (set_cap - 1);
    if (sa != sb) return sa < sb;
    return (spread(a) & (model_cap - 1)) < (spread(b) & (model_cap - 1));
  });
  const std::array<std::uint8_t, 16> seed = [&] {
    try {
      return JavaMersenneTwister::seed_from_config(config.get("random.seed", "1023"));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(e.what());
    }
  }();
  JavaMersenneTwister collapse_mt(seed);
  TwisterDraws collapse(collapse_mt);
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
    return (spread(a) & (model_cap - 1)) < (spread(b) & (model_cap - 1));
  });
  JavaMersenneTwister misc_mt(seed);
  TwisterDraws misc(misc_mt);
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
