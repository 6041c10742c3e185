#pragma once
/// @file District sampling from a map's area graph, and random scenarios on a district (paper.md, "District
/// sampling", the paper's Fig. 3: "the random extraction of districts from a city map").
///
/// A district of N buildings: pick a building uniformly at random; grow a breadth-first region over the area
/// graph from it (neighbours in ascending index order), adding vertices in the order they are discovered,
/// until the region holds N buildings; keep the induced subgraph (the buildings and the roads reached, every
/// map edge between two kept vertices, with its length). Every kept vertex was discovered from a kept vertex,
/// so the district is connected. When the start's connected component has fewer than N buildings (or fewer
/// flammable buildings than a scenario needs), another start is drawn, up to `max_attempts` times.

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "planner/state.h"
#include "planner/world.h"

namespace rcrs::experiments {

/// A district: its own world plus the map vertex of each of its vertices.
struct District {
  std::shared_ptr<const planner::World> world;  ///< The induced subgraph, as a world of its own.
  std::vector<int> map_vertex;                  ///< District vertex -> vertex of the map it was cut from.
  int start_building = -1;                      ///< Map vertex the BFS started from.
};

/// The world induced by `vertices` of `map` (in that order): vertices copied, every map edge between two of
/// them kept with its length, near buildings recomputed with `near_radius_m` (0: the map's radius). Throws
/// std::invalid_argument on an out-of-range or repeated vertex.
District induced_district(const planner::World& map, std::span<const int> vertices, double near_radius_m = 0);

/// Samples districts of a given size from one map.
class DistrictSampler {
 public:
  /// Samples from `map` (throws std::invalid_argument when null or without buildings).
  explicit DistrictSampler(std::shared_ptr<const planner::World> map);

  /// The map vertices of the BFS region grown from `start` until it holds `buildings` buildings, in discovery
  /// order; empty when the component of `start` has fewer buildings.
  std::vector<int> grow_region(int start, int buildings) const;
  /// A random district of `buildings` buildings with at least `min_flammable` flammable ones. Throws
  /// std::runtime_error (naming the sizes) when no start in `max_attempts` draws gives one.
  District sample(int buildings, std::mt19937_64& rng, int min_flammable = 0, int max_attempts = 200) const;
  /// The map.
  const planner::World& map() const { return *map_; }

 private:
  std::shared_ptr<const planner::World> map_;
};

/// A uniformly random index in [0, n) from the engine (platform-independent; n > 0).
std::size_t uniform_index(std::mt19937_64& rng, std::size_t n);

/// A random initial state: `ignitions` distinct flammable buildings burning, `agents` agents on uniformly
/// random vertices (roads or buildings; several agents may share one). Throws std::invalid_argument when the
/// world has fewer flammable buildings than `ignitions`.
planner::State random_initial_state(const planner::World& world, int ignitions, int agents,
                                    std::mt19937_64& rng);

/// Number of flammable buildings of a world.
int flammable_building_count(const planner::World& world);

/// Empty when every vertex of `world` is reachable from vertex 0, else a message naming an unreachable
/// vertex.
std::string check_connected(const planner::World& world);

}  // namespace rcrs::experiments
