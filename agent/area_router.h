#pragma once
/// @file Paths over the map's passable areas for AKMove (§5.7): a graph of areas joined by passable edges,
/// weighted by centroid distance (buildings cost more, so brigades keep to roads), and searches that stop at
/// the first area satisfying a goal (in range of a target, a water source, ...): A* towards a point, else
/// Dijkstra.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "rcrs_map/id_index.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// A path of area ids from the start area (included) to the goal area, and its cost in mm.
struct AreaPath {
  std::vector<EntityId> areas;  ///< Start first; each adjacent to the previous over a passable edge.
  double cost = 0;              ///< Weighted length, mm.
};

/// The cost factor of entering an area (1 = normal; larger = avoid; infinity = never enter), or empty for none.
using AreaPenalty = std::function<double(EntityId)>;

/// The passable-area graph of a map, built once at connect (shared by every agent of a process: it is
/// immutable; what one agent knows of blockades comes in as its own AreaPenalty).
class AreaRouter {
 public:
  /// An empty router.
  AreaRouter() = default;
  /// Builds the graph; an edge is used only when both areas exist and list each other (§5.7 rejects others).
  /// `areas`: the map's one numbering of its areas (the planning graph's); built here when null.
  explicit AreaRouter(const EntityTable& world, double building_penalty = 3.0,
                      std::shared_ptr<const map::IdIndex> areas = nullptr);

  /// The cheapest path from `from` to the first area for which `goal(area)` holds; nullopt when none is
  /// reachable. `goal(from)` gives the one-area path.
  std::optional<AreaPath> path_to(EntityId from, const std::function<bool(EntityId)>& goal,
                                  const AreaPenalty& penalty = {}) const;
  /// The cheapest path to an area whose centroid is within `range_mm` of (x, y); roads are preferred as the
  /// end (buildings only when no road qualifies).
  std::optional<AreaPath> path_to_range(EntityId from, std::int64_t x, std::int64_t y, double range_mm,
                                        const AreaPenalty& penalty = {}) const;
  /// The cheapest path to one of the `targets`.
  std::optional<AreaPath> path_to_any(EntityId from, const std::vector<EntityId>& targets,
                                      const AreaPenalty& penalty = {}) const;

  /// Number of areas.
  std::size_t size() const { return areas_ ? areas_->size() : 0; }
  /// True when the id is an area of the graph.
  bool contains(EntityId id) const { return areas_ && node_of(id) >= 0; }
  /// True when the area is a road or hydrant.
  bool is_road(EntityId id) const;
  /// Ids of the passable neighbours of an area.
  std::vector<EntityId> neighbours(EntityId id) const;

 private:
  struct Arc {
    std::uint32_t to;
    double cost;
  };
  int node_of(EntityId id) const;  // dense index of a routable area, or -1
  /// A* from `from` to the first area whose dense index satisfies `goal`, guided by `bound(i)`: a lower bound
  /// of the cost from area i to a goal area, 0 at every goal area, and never falling faster along an arc than
  /// the arc costs (a consistent heuristic; 0 everywhere is Dijkstra). The path found is a cheapest one.
  template <typename Goal, typename Bound>
  std::optional<AreaPath> search(EntityId from, Goal&& goal, const AreaPenalty& penalty, Bound&& bound) const;

  std::shared_ptr<const map::IdIndex> areas_;
  std::vector<std::int64_t> x_, y_;
  std::vector<bool> road_;
  std::vector<bool> placed_;  // the area has a centroid
  std::vector<std::vector<Arc>> arcs_;
};

}  // namespace rcrs::agent
