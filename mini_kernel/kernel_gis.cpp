#include "mini_kernel/kernel_gis.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "mini_kernel/kernel_config.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
namespace {

namespace u = rcrs::urn;
constexpr int kN = 624, kM = 397;
constexpr std::uint32_t kUpper = 0x80000000u, kLower = 0x7fffffffu, kMatrix = 0x9908b0dfu;

std::uint32_t table_size_for(std::uint32_t cap) {
  std::uint32_t n = 1;
  while (n < cap) n <<= 1;
  return n;
}

}  // namespace

JavaMersenneTwister::JavaMersenneTwister(const std::array<std::uint8_t, 16>& seed) {
  std::array<std::uint32_t, 4> key{};
  for (int k = 0; k < 4; ++k) {
    key[k] = (std::uint32_t{seed[4 * k]} << 24) | (std::uint32_t{seed[4 * k + 1]} << 16) |
             (std::uint32_t{seed[4 * k + 2]} << 8) | std::uint32_t{seed[4 * k + 3]};
  }
  mt_[0] = 19650218u;
  for (int i = 1; i < kN; ++i)
    mt_[i] = 1812433253u * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
  int i = 1, j = 0;
  for (int k = kN; k > 0; --k) {
    mt_[i] =
        (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1664525u)) + key[j] + static_cast<std::uint32_t>(j);
    ++i;
    ++j;
    if (i >= kN) {
      mt_[0] = mt_[kN - 1];
      i = 1;
    }
    if (j >= 4) j = 0;
  }
  for (int k = kN - 1; k > 0; --k) {
    mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1566083941u)) - static_cast<std::uint32_t>(i);
    ++i;
    if (i >= kN) {
      mt_[0] = mt_[kN - 1];
      i = 1;
    }
  }
  mt_[0] = kUpper;
  index_ = kN;
}

std::array<std::uint8_t, 16> JavaMersenneTwister::seed_from_config(const std::string& value) {
  if (value.empty()) throw std::invalid_argument("random.seed is empty");
  bool negative = value[0] == '-';
  std::string digits = value.substr(negative || value[0] == '+' ? 1 : 0);
  if (digits.empty() || digits.size() > 31)
    throw std::invalid_argument("random.seed '" + value + "': not a seed");
  unsigned __int128 magnitude = 0;
  for (char c : digits) {
    int d;
    if (c >= '0' && c <= '9')
      d = c - '0';
    else if (c >= 'a' && c <= 'f')
      d = c - 'a' + 10;
    else if (c >= 'A' && c <= 'F')
      d = c - 'A' + 10;
    else
      throw std::invalid_argument("random.seed '" + value + "': not hexadecimal");
    magnitude = magnitude * 16 + static_cast<unsigned>(d);
  }
  // BigInteger.toByteArray: the fewest big-endian bytes holding the value in two's complement.
  const unsigned __int128 twos = negative ? ~magnitude + 1 : magnitude;
  int bytes = 1;
  while (bytes < 16) {
    const int shift = 8 * bytes - 1;
    const unsigned __int128 top = twos >> shift;  // bits from the would-be sign bit up
    const unsigned __int128 all = (~static_cast<unsigned __int128>(0)) >> shift;
    if ((!negative && top == 0) || (negative && top == all)) break;
    ++bytes;
  }
  std::array<std::uint8_t, 16> seed{};
  for (int k = 0; k < bytes; ++k) seed[k] = static_cast<std::uint8_t>(twos >> (8 * (bytes - 1 - k)));
  return seed;
}

std::uint32_t JavaMersenneTwister::next(int bits) {
  if (index_ >= kN) {
    int kk = 0;
    auto twist = [&](int a, int b, int c) {
      const std::uint32_t y = (mt_[a] & kUpper) | (mt_[b] & kLower);
      mt_[a] = mt_[c] ^ (y >> 1) ^ ((y & 1u) ? kMatrix : 0u);
    };
    for (; kk < kN - kM; ++kk) twist(kk, kk + 1, kk + kM);
    for (; kk < kN - 1; ++kk) twist(kk, kk + 1, kk + (kM - kN));
    twist(kN - 1, 0, kM - 1);
    index_ = 0;
  }
  std::uint32_t y = mt_[index_++];
  y ^= y >> 11;
  y ^= (y << 7) & 0x9d2c5680u;
  y ^= (y << 15) & 0xefc60000u;
  y ^= y >> 18;
  return y >> (32 - bits);
}

std::int32_t JavaMersenneTwister::next_int(std::int32_t n) {
  if ((n & -n) == n) return static_cast<std::int32_t>((static_cast<std::int64_t>(n) * next(31)) >> 31);
  std::int32_t bits, val;
  do {
    bits = static_cast<std::int32_t>(next(31));
    val = bits % n;
  } while (bits - val + (n - 1) < 0);
  return val;
}

namespace {

JavaMersenneTwister config_random(const KernelConfig& config) {
  try {
    return JavaMersenneTwister(JavaMersenneTwister::seed_from_config(config.get("random.seed", "1023")));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

int place(EntityTable& world, const KernelConfig& config, const std::vector<EntityId>& file_order,
          JavaMersenneTwister& rng) {
  const bool floors_random = config.get_bool("gis.map.floor-placement.random", false);
  const bool codes_random = config.get_bool("gis.map.building-code-placement.random", false);
  if (!floors_random && !codes_random) return 0;
  auto cumulative = [&](const std::string& prefix, int from, int to) {
    std::vector<int> cum(static_cast<std::size_t>(to + 1), 0);
    for (int k = from; k <= to; ++k) {
      const std::string key = prefix + std::to_string(k);
      if (!config.has(key))
        throw std::runtime_error(key + " is missing (the GIS's random placement needs it)");
      const auto rate = config.get_int(key, 0);
      if (rate < 0) throw std::runtime_error(key + " is negative");
      cum[k] = (k > 0 ? cum[k - 1] : 0) + static_cast<int>(rate);
    }
    if (cum[to] <= 0) throw std::runtime_error(prefix + "*: the rates sum to 0");
    return cum;
  };
  const int max_floor = static_cast<int>(config.get_int("gis.map.max-floor", 3));
  const int max_code = static_cast<int>(config.get_int("gis.map.max-building-code", 2));
  std::vector<int> floor_cum, code_cum;
  if (floors_random) floor_cum = cumulative("gis.map.floor-placement.random.floor-rate.", 1, max_floor);
  if (codes_random) code_cum = cumulative("gis.map.building-code-placement.random.code-rate.", 0, max_code);
  // The GIS walks a HashSet of the GML's buildings (hash = id) built from its id-keyed HashMap, which
  // it filled in file order: bucket of the set, then bucket of the map, then file order.
  std::vector<EntityId> ids;
  std::unordered_map<EntityId, std::size_t> rank;
  for (EntityId id : file_order) {
    const Entity* e = world.find(id);
    if (e && u::is_building_type(e->urn()) && rank.emplace(id, rank.size()).second) ids.push_back(id);
  }
  std::vector<EntityId> rest;
  for (const auto& [id, e] : world.entities()) {
    if (u::is_building_type(e.urn()) && !rank.contains(id)) rest.push_back(id);
  }
  std::sort(rest.begin(), rest.end());
  for (EntityId id : rest) {
    rank.emplace(id, rank.size());
    ids.push_back(id);
  }
  const auto n = static_cast<std::uint32_t>(ids.size());
  const std::uint32_t set_cap =
      table_size_for(std::max<std::uint32_t>(static_cast<std::uint32_t>(n / 0.75f) + 1, 16));
  std::uint32_t map_cap = 16;
  while (static_cast<double>(n) > 0.75 * map_cap) map_cap *= 2;
  auto spread = [](EntityId id) {
    const auto h = static_cast<std::uint32_t>(id);
    return h ^ (h >> 16);
  };
  std::stable_sort(ids.begin(), ids.end(), [&](EntityId a, EntityId b) {
    const std::uint32_t sa = spread(a) & (set_cap - 1), sb = spread(b) & (set_cap - 1);
    if (sa != sb) return sa < sb;
    return (spread(a) & (map_cap - 1)) < (spread(b) & (map_cap - 1));
  });
  for (EntityId id : ids) {
    Entity* e = world.find_mutable(id);
    std::int32_t floors = std::min(max_floor, e->get_int(u::prop::kFloors).value_or(1));
    if (floors_random) {
      const int r = rng.next_int(floor_cum[max_floor]) + 1;
      for (int k = 1; k <= max_floor; ++k) {
        if (r <= floor_cum[k]) {
          floors = k;
          break;
        }
      }
    }
    std::int32_t code = std::min(max_code, e->get_int(u::prop::kBuildingCode).value_or(0));
    if (codes_random) {
      const int r = rng.next_int(code_cum[max_code]) + 1;
      for (int k = 0; k <= max_code; ++k) {
        if (r <= code_cum[k]) {
          code = k;
          break;
        }
      }
    }
    e->set(u::prop::kFloors, floors);
    e->set(u::prop::kBuildingCode, code);
    if (const auto ground = e->ground_area()) e->set(u::prop::kBuildingAreaTotal, *ground * floors);
  }
  return static_cast<int>(ids.size());
}

}  // namespace

double JavaMersenneTwister::next_double() {
  const auto hi = static_cast<std::int64_t>(next(26));
  const auto lo = static_cast<std::int64_t>(next(27));
  return static_cast<double>((hi << 27) + lo) * 0x1.0p-53;
}

int apply_gis_placement(EntityTable& world, const KernelConfig& config,
                        const std::vector<EntityId>& file_order) {
  JavaMersenneTwister rng = config_random(config);
  return place(world, config, file_order, rng);
}

int apply_gis(EntityTable& world, const KernelConfig& config, const std::vector<EntityId>& file_order,
              ScenarioHumans& humans, std::optional<JavaMersenneTwister>* kernel_random) {
  JavaMersenneTwister rng = config_random(config);
  const int placed = place(world, config, file_order, rng);
  if (!config.get_bool("senario.human.random-id", true)) {
    if (kernel_random) *kernel_random = rng;
    return placed;
  }
  for (std::vector<EntityId>* list :
       {&humans.fire_brigades, &humans.police_forces, &humans.ambulance_teams, &humans.civilians}) {
    for (EntityId& id : *list) {
      const Entity* old = world.find(id);
      if (old == nullptr)
        throw std::runtime_error("scenario human " + std::to_string(id) + " is not in the world");
      EntityId fresh;
      do {
        fresh = rng.next_int(std::numeric_limits<std::int32_t>::max());
      } while (world.find(fresh) != nullptr);
      Entity moved(fresh, old->urn());
      for (const Property& p : old->properties()) moved.set(p.urn, p.value);
      world.erase(id);
      world.insert(std::move(moved));
      id = fresh;
    }
  }
  if (kernel_random) *kernel_random = rng;
  return placed;
}

}  // namespace rcrs::kernel
