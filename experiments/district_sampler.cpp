#include "experiments/district_sampler.h"

#include <deque>
#include <stdexcept>

#include "planner/dynamics.h"

namespace rcrs::experiments {

std::size_t uniform_index(std::mt19937_64& rng, std::size_t n) {
  if (n == 0) throw std::invalid_argument("uniform_index: empty range");
  const auto i = static_cast<std::size_t>(planner::uniform01(rng) * static_cast<double>(n));
  return i < n ? i : n - 1;
}

int flammable_building_count(const planner::World& world) {
  int n = 0;
  for (int b : world.buildings()) n += world.vertex(b).flammable ? 1 : 0;
  return n;
}

std::string check_connected(const planner::World& world) {
  if (world.size() == 0) return {};
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(world.size()), 0);
  std::deque<int> queue{0};
  seen[0] = 1;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (const auto& n : world.neighbours(v)) {
      if (!seen[static_cast<std::size_t>(n.vertex)]) {
        seen[static_cast<std::size_t>(n.vertex)] = 1;
        queue.push_back(n.vertex);
      }
    }
  }
  for (int v = 0; v < world.size(); ++v) {
    if (!seen[static_cast<std::size_t>(v)])
      return "vertex " + std::to_string(v) + " is unreachable from vertex 0";
  }
  return {};
}

District induced_district(const planner::World& map, std::span<const int> vertices, double near_radius_m) {
  std::vector<int> local(static_cast<std::size_t>(map.size()), -1);
  auto world = std::make_shared<planner::World>();
  District d;
  for (int v : vertices) {
    if (!map.valid(v))
      throw std::invalid_argument("induced_district: vertex " + std::to_string(v) + " out of range");
    if (local[static_cast<std::size_t>(v)] >= 0) {
      throw std::invalid_argument("induced_district: vertex " + std::to_string(v) + " listed twice");
    }
    local[static_cast<std::size_t>(v)] = world->add_vertex(map.vertex(v));
    d.map_vertex.push_back(v);
  }
  for (int v : vertices) {
    for (const auto& n : map.neighbours(v)) {
      const int a = local[static_cast<std::size_t>(v)];
      const int b = local[static_cast<std::size_t>(n.vertex)];
      if (b > a) world->add_edge(a, b, n.length_mm);
    }
  }
  const double radius = near_radius_m > 0 ? near_radius_m : map.near_radius_m();
  world->compute_near_buildings(radius);
  d.world = std::move(world);
  return d;
}

DistrictSampler::DistrictSampler(std::shared_ptr<const planner::World> map) : map_(std::move(map)) {
  if (!map_) throw std::invalid_argument("DistrictSampler: null map");
  if (map_->buildings().empty()) throw std::invalid_argument("DistrictSampler: the map has no buildings");
}

std::vector<int> DistrictSampler::grow_region(int start, int buildings) const {
  if (!map_->valid(start)) throw std::invalid_argument("DistrictSampler::grow_region: bad start vertex");
  std::vector<int> region;
  if (buildings <= 0) return region;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(map_->size()), 0);
  std::deque<int> queue;
  int count = 0;
  auto discover = [&](int v) {
    seen[static_cast<std::size_t>(v)] = 1;
    region.push_back(v);
    if (map_->is_building(v)) ++count;
    queue.push_back(v);
  };
  discover(start);
  while (count < buildings && !queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (const auto& n : map_->neighbours(v)) {
      if (seen[static_cast<std::size_t>(n.vertex)]) continue;
      discover(n.vertex);
      if (count >= buildings) break;
    }
  }
  if (count < buildings) region.clear();
  return region;
}

District DistrictSampler::sample(int buildings, std::mt19937_64& rng, int min_flammable,
                                 int max_attempts) const {
  if (buildings <= 0) throw std::invalid_argument("DistrictSampler::sample: buildings must be > 0");
  const auto all = map_->buildings();
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    const int start = all[uniform_index(rng, all.size())];
    const std::vector<int> region = grow_region(start, buildings);
    if (region.empty()) continue;
    District d = induced_district(*map_, region);
    if (flammable_building_count(*d.world) < min_flammable) continue;
    d.start_building = start;
    return d;
  }
  throw std::runtime_error("DistrictSampler: no district of " + std::to_string(buildings) + " buildings (" +
                           std::to_string(min_flammable) + " flammable) found in " +
                           std::to_string(max_attempts) + " draws on a map of " + std::to_string(all.size()) +
                           " buildings");
}

planner::State random_initial_state(const planner::World& world, int ignitions, int agents,
                                    std::mt19937_64& rng) {
  if (ignitions < 0 || agents < 0) throw std::invalid_argument("random_initial_state: negative count");
  std::vector<int> flammable;
  for (int b : world.buildings()) {
    if (world.vertex(b).flammable) flammable.push_back(b);
  }
  if (static_cast<int>(flammable.size()) < ignitions) {
    throw std::invalid_argument("random_initial_state: " + std::to_string(ignitions) +
                                " ignitions but only " + std::to_string(flammable.size()) +
                                " flammable buildings");
  }
  // Partial Fisher-Yates: the first `ignitions` entries become a uniform random subset.
  for (int i = 0; i < ignitions; ++i) {
    const std::size_t j =
        static_cast<std::size_t>(i) + uniform_index(rng, flammable.size() - static_cast<std::size_t>(i));
    std::swap(flammable[static_cast<std::size_t>(i)], flammable[j]);
  }
  std::vector<int> fires(flammable.begin(), flammable.begin() + ignitions);
  std::vector<int> positions;
  for (int a = 0; a < agents; ++a) {
    positions.push_back(static_cast<int>(uniform_index(rng, static_cast<std::size_t>(world.size()))));
  }
  return planner::State::make(world, std::move(positions), fires);
}

}  // namespace rcrs::experiments
