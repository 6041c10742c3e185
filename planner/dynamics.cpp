#include "planner/dynamics.h"

#include <algorithm>
#include <stdexcept>

namespace rcrs::planner {

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Dynamics::Dynamics(std::shared_ptr<const World> world, FireModel model)
    : world_(std::move(world)), model_(model) {
  if (!world_) {
    throw std::invalid_argument("Dynamics: null world");
  }
  if (!(model_.spread_probability >= 0 && model_.spread_probability <= 1)) {
    throw std::invalid_argument("Dynamics: p (spread_probability) must be in [0,1]");
  }
  if (!(model_.spread_distance_m >= 0)) {
    throw std::invalid_argument("Dynamics: d (spread_distance_m) must be >= 0");
  }
  if (model_.spread_distance_m > world_->near_radius_m() && model_.spread_probability > 0 &&
      world_->buildings().size() > 1) {
    throw std::invalid_argument(
        "Dynamics: d (spread_distance_m) = " + std::to_string(model_.spread_distance_m) +
        " m exceeds the world's near radius " + std::to_string(world_->near_radius_m()) +
        " m (call World::compute_near_buildings with a larger radius)");
  }
}

double Dynamics::reward(std::span<const std::uint8_t> burning) const {
  const double total = world_->total_building_area_m2();
  if (total <= 0) {
    return 1.0;
  }
  double fire = 0;
  for (int b : world_->buildings()) {
    if (burning[static_cast<std::size_t>(b)]) {
      fire += world_->vertex(b).area_m2;
    }
  }
  return (total - fire) / total;
}

std::vector<double> Dynamics::ignition_probabilities(std::span<const std::uint8_t> burning) const {
  std::vector<double> q(static_cast<std::size_t>(world_->size()), 0.0);
  for (int b : world_->buildings()) {
    if (burning[static_cast<std::size_t>(b)] || !world_->vertex(b).flammable) {
      continue;
    }
    int n = 0;
    for (const NearBuilding& nb : world_->near_buildings(b)) {
      if (nb.distance_m > model_.spread_distance_m) {
        break;
      }
      if (burning[static_cast<std::size_t>(nb.vertex)]) {
        ++n;
      }
    }
    q[static_cast<std::size_t>(b)] = std::min(1.0, model_.spread_probability * n);
  }
  return q;
}

bool Dynamics::valid_move(int from, int to) const {
  return world_->valid(from) && world_->valid(to) && (from == to || world_->adjacent(from, to));
}

bool Dynamics::valid_joint_move(const State& s, std::span<const int> next) const {
  if (next.size() != s.agent_vertex.size()) {
    return false;
  }
  for (std::size_t i = 0; i < next.size(); ++i) {
    if (!valid_move(s.agent_vertex[i], next[i])) {
      return false;
    }
  }
  return true;
}

State Dynamics::successor(const State& s, std::span<const int> next, std::vector<std::uint8_t> burning) {
  State out = s;
  out.agent_vertex.assign(next.begin(), next.end());
  out.burning = std::move(burning);
  if (out.steps_left > 0) {
    --out.steps_left;
  }
  ++out.cycle;
  return out;
}

namespace {

// 1 for every vertex an agent moves to (its building is being put out, so it does not burn next step).
std::vector<std::uint8_t> occupied_vertices(const World& world, std::span<const int> next) {
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(world.size()), 0);
  for (int v : next) {
    occupied[static_cast<std::size_t>(v)] = 1;
  }
  return occupied;
}

}  // namespace

State Dynamics::sample(const State& s, std::span<const int> next, std::mt19937_64& rng) const {
  if (!valid_joint_move(s, next)) {
    throw std::invalid_argument("Dynamics::sample: invalid joint move");
  }
  const std::vector<double> q = ignition_probabilities(s.burning);
  const std::vector<std::uint8_t> occupied = occupied_vertices(*world_, next);
  std::vector<std::uint8_t> burning(s.burning.size(), 0);
  // Buildings in ascending order; one uniform draw per candidate (deterministic for a seed).
  for (int b : world_->buildings()) {
    const auto i = static_cast<std::size_t>(b);
    if (occupied[i]) {
      continue;
    }
    if (s.burning[i]) {
      burning[i] = 1;
    } else if (q[i] > 0) {
      burning[i] = uniform01(rng) < q[i] ? 1 : 0;
    }
  }
  return successor(s, next, std::move(burning));
}

std::vector<FireOutcome> Dynamics::distribution(const State& s, std::span<const int> next,
                                                int max_random_buildings) const {
  if (!valid_joint_move(s, next)) {
    throw std::invalid_argument("Dynamics::distribution: invalid joint move");
  }
  const std::vector<double> q = ignition_probabilities(s.burning);
  const std::vector<std::uint8_t> occupied = occupied_vertices(*world_, next);
  std::vector<std::uint8_t> base(s.burning.size(), 0);
  std::vector<int> random;
  for (int b : world_->buildings()) {
    const auto i = static_cast<std::size_t>(b);
    if (occupied[i]) {
      continue;
    }
    if (s.burning[i] || q[i] >= 1.0) {
      base[i] = 1;  // keeps burning, or certainly ignites
    } else if (q[i] > 0) {
      random.push_back(b);
    }
  }
  if (static_cast<int>(random.size()) > max_random_buildings) {
    throw std::length_error(
        "Dynamics::distribution: " + std::to_string(random.size()) +
        " buildings may ignite, more than max_random_buildings = " + std::to_string(max_random_buildings));
  }
  std::vector<FireOutcome> out;
  const std::uint64_t count = std::uint64_t{1} << random.size();
  out.reserve(count);
  for (std::uint64_t mask = 0; mask < count; ++mask) {
    FireOutcome o{base, 1.0};
    for (std::size_t k = 0; k < random.size(); ++k) {
      const auto i = static_cast<std::size_t>(random[k]);
      if (mask >> k & 1U) {
        o.burning[i] = 1;
        o.probability *= q[i];
      } else {
        o.probability *= 1.0 - q[i];
      }
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace rcrs::planner
