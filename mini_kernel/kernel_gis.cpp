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
  const std::uint32_t set_cap = java_copied_table(n), map_cap = java_grown_table(n);
  std::stable_sort(ids.begin(), ids.end(), [&](EntityId a, EntityId b) {
    const std::uint32_t sa = java_bucket(a, set_cap), sb = java_bucket(b, set_cap);
    if (sa != sb) return sa < sb;
    return java_bucket(a, map_cap) < java_bucket(b, map_cap);
  });
  // The GIS's draw: nextInt over the rates' sum, + 1, then the first value whose cumulative rate reaches it.
  const auto draw = [&rng](const std::vector<int>& cum, int from, int to) {
    const int r = rng.next_int(cum[to]) + 1;
    for (int k = from; k <= to; ++k) {
      if (r <= cum[k]) return k;
    }
    return to;
  };
  for (EntityId id : ids) {
    Entity* e = world.find_mutable(id);
    std::int32_t floors = std::min(max_floor, e->get_int(u::prop::kFloors).value_or(1));
    if (floors_random) floors = draw(floor_cum, 1, max_floor);
    std::int32_t code = std::min(max_code, e->get_int(u::prop::kBuildingCode).value_or(0));
    if (codes_random) code = draw(code_cum, 0, max_code);
    e->set(u::prop::kFloors, floors);
    e->set(u::prop::kBuildingCode, code);
    if (const auto ground = e->ground_area()) e->set(u::prop::kBuildingAreaTotal, *ground * floors);
  }
  return static_cast<int>(ids.size());
}

}  // namespace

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
