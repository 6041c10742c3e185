#pragma once
/// @file Area geometry of the mini kernel: outlines, passable crossings, a uniform grid for range queries,
/// wall occlusion for line-of-sight perception and the bounded walk of AKMove (rcrs-protocol.md §5.7).

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::kernel {

/// One area's geometry.
struct AreaGeometry {
  EntityId id = 0;                                    ///< Entity id.
  std::int32_t urn = 0;                               ///< Entity type.
  double cx = 0, cy = 0;                              ///< Centroid (the entity's X, Y), mm.
  std::vector<Edge> edges;                            ///< Outline.
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  ///< Bounding box, mm.
};

/// The result of walking an AKMove.
struct MoveOutcome {
  bool valid = false;                 ///< False: the path is rejected as a whole (agent stays).
  EntityId area = 0;                  ///< Area the agent ends in.
  double x = 0, y = 0;                ///< End point, mm.
  double travelled = 0;               ///< Distance moved, mm.
  std::vector<std::int32_t> history;  ///< Points passed (x0, y0, x1, y1, …), including the end point.
};

/// Geometry of every area of a world, with spatial indexes.
class KernelGeometry {
 public:
  /// Indexes every area entity (roads, hydrants, buildings) of `world`; `cell_mm` is the grid cell size.
  explicit KernelGeometry(const EntityTable& world, double cell_mm = 30000);

  /// The area, or nullptr.
  const AreaGeometry* area(EntityId id) const;
  /// The midpoint of a passable edge of `from` whose neighbour is `to`; nullopt when they share none.
  std::optional<std::pair<double, double>> crossing(EntityId from, EntityId to) const;
  /// What the real kernel's LineOfSightPerception sees from (x, y): `rays` rays of length `range` at angles
  /// 2πi/rays (direction (sin, cos)); each ray takes every area whose edge it crosses, nearest first, up to and
  /// including the first building wall (a building edge with no neighbour). Edges crossed at the same
  /// distance are taken in the order of the kernel's nearby set. Ids ascending.
  std::vector<EntityId> visible_areas(double x, double y, double range, int rays) const;
  /// True when the segment from (x0, y0) to (x1, y1) crosses a building wall at a point after its start (the
  /// real kernel's test for seeing a human: the ray's visible length is below 1).
  bool sight_blocked(double x0, double y0, double x1, double y1) const;

  /// Validates a path as §5.7 (leading entries equal to the current area skipped; each next entry shares a
  /// passable edge with the previous; a destination with an empty path is rejected) and walks it for at most
  /// `max_distance` mm through the crossing midpoints to the destination ((-1, -1) = last area's centroid).
  MoveOutcome walk(EntityId current, double x, double y, const std::vector<EntityId>& path,
                   std::int32_t dest_x, std::int32_t dest_y, double max_distance) const;

 private:
  struct Wall {
    double x0, y0, x1, y1;
    EntityId owner;
  };
  std::vector<std::size_t> cells_for(double min_x, double min_y, double max_x, double max_y) const;

  std::vector<AreaGeometry> areas_;
  std::unordered_map<EntityId, std::size_t> index_;
  std::vector<Wall> walls_;
  double cell_;
  double origin_x_ = 0, origin_y_ = 0;
  std::size_t nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::size_t>> area_cells_;  // cell → area indices
  std::vector<std::vector<std::size_t>> wall_cells_;  // cell → wall indices
};

}  // namespace rcrs::kernel
