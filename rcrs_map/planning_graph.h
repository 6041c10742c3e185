#pragma once
/// @file The planning graph built from an entity table (KAConnectOK or GML import): every area (road,
/// hydrant, building family) a vertex of `planner::World`, passable edges as adjacency with centroid-distance
/// lengths (mm), buildings with their footprint (the edge polygon, mm) and total area, and near-building
/// lists (fire neighbours) within a radius. The id ↔ index maps live here: the planner only sees dense
/// indices.

#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "planner/world.h"
#include "rcrs_map/id_index.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::map {

/// How to build the planning graph.
struct PlanningGraphOptions {
  double near_radius_m = 50;  ///< Radius of the near-building lists (≥ max(d, d_c) of the planner).
  bool centres_flammable =
      false;  ///< Refuges, fire/police/ambulance stations burn (resq-fire *_inflammable).
};

/// What the builder saw that a caller may want to log.
struct PlanningGraphStats {
  std::size_t vertices = 0;   ///< Areas turned into vertices.
  std::size_t buildings = 0;  ///< Of which buildings.
  std::size_t edges = 0;      ///< Undirected adjacency edges.
  std::size_t dangling_neighbours =
      0;  ///< Passable edges whose neighbour is not an area of the table (skipped).
};

/// A planner::World built from entities, with the kernel-id ↔ vertex-index maps.
class PlanningGraph {
 public:
  /// Builds the graph from every area of `entities` (vertices in ascending id order). Areas without X/Y are
  /// an std::invalid_argument naming the id; neighbours that are not areas are skipped and counted.
  static PlanningGraph build(const EntityTable& entities, const PlanningGraphOptions& options = {});

  /// The world, shared read-only with planners.
  const std::shared_ptr<const planner::World>& world() const { return world_; }
  /// Number of vertices.
  int size() const { return static_cast<int>(areas_->size()); }
  /// Vertex index of an area id, or -1 when the id is not a vertex.
  int index_of(EntityId id) const { return areas_->index_of(id); }
  /// Entity id of a vertex index (must be valid).
  EntityId id_of(int index) const { return areas_->ids()[static_cast<std::size_t>(index)]; }
  /// Entity ids of all vertices, by index (ascending ids).
  std::span<const EntityId> ids() const { return areas_->ids(); }
  /// The numbering of the map's areas the vertices follow (vertex i = area i), to share with the router and
  /// the radio codec.
  const std::shared_ptr<const IdIndex>& areas() const { return areas_; }
  /// What the build saw.
  const PlanningGraphStats& stats() const { return stats_; }

 private:
  std::shared_ptr<const planner::World> world_;
  std::shared_ptr<const IdIndex> areas_ = std::make_shared<const IdIndex>();
  PlanningGraphStats stats_;
};

}  // namespace rcrs::map
