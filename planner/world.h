#pragma once
/// @file The planning graph ("graph world") of Rescue-SPATAP (paper.md, "The model").
///
/// Contract: vertices are the map's areas (buildings and roads) with dense `int` indices 0..size()-1, never
/// kernel ids (the agent keeps the id <-> index maps). Coordinates and footprints are in mm, areas in m^2
/// (RCRS `BUILDING_AREA_TOTAL`, else ground area), edge lengths in mm. Edges are undirected; an agent moves
/// along one edge per step or stays. For every building the world stores its "near buildings": other
/// buildings whose footprints (smallest polygon-to-polygon distance; centroid distance when a footprint is
/// missing) are within `near_radius_m()`. Fire spread (`d`) and task clustering (`d_c`) read this list, so
/// build it with a radius at least max(d, d_c). Build the world once (add vertices, edges, then
/// `compute_near_buildings`); it is then read-only and shared by planners through `std::shared_ptr<const
/// World>`.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rcrs::planner {

/// What an area is: only buildings burn and carry reward.
enum class VertexKind : std::uint8_t { kRoad, kBuilding };

/// A 2-D point in mm.
struct PointMm {
  double x = 0;  ///< X, mm.
  double y = 0;  ///< Y, mm.
};

/// One area of the map.
struct Vertex {
  VertexKind kind = VertexKind::kRoad;  ///< Road or building.
  PointMm centroid;                     ///< Centroid, mm.
  double area_m2 = 0;              ///< Total area (BUILDING_AREA_TOTAL, else ground area), m^2; 0 for roads.
  std::vector<PointMm> footprint;  ///< Footprint polygon (mm), possibly empty.
  bool flammable = true;           ///< False for refuges / fire stations: they never burn (RCRS config).
};

/// An adjacent vertex and the edge length to it.
struct Neighbour {
  int vertex = -1;       ///< The adjacent vertex.
  double length_mm = 0;  ///< Edge length, mm (> 0).
};

/// A building near another one, with the footprint distance.
struct NearBuilding {
  int vertex = -1;        ///< The other building.
  double distance_m = 0;  ///< Smallest footprint distance, metres.
};

/// The smallest distance (mm) between two polygons; 0 when they overlap or one contains the other.
double polygon_distance_mm(std::span<const PointMm> a, std::span<const PointMm> b);

/// The graph world: areas, adjacency with edge lengths, and near-building lists for fire spread and
/// clustering.
class World {
 public:
  /// Adds a vertex and returns its dense index. Throws std::invalid_argument on a negative area.
  int add_vertex(Vertex v);
  /// Adds an undirected edge; `length_mm` <= 0 means "centroid distance" (at least 1 mm). Throws on bad
  /// indices or a self-loop. A repeated edge keeps the shorter length.
  void add_edge(int a, int b, double length_mm = 0);
  /// Computes every building's near buildings within `radius_m` (footprint distance, spatial hashing).
  void compute_near_buildings(double radius_m);
  /// Declares a and b near each other at `distance_m` (hand-drawn worlds); raises the radius to cover it.
  void add_near_building(int a, int b, double distance_m);

  /// Number of vertices.
  int size() const { return static_cast<int>(vertices_.size()); }
  /// The vertex with index v.
  const Vertex& vertex(int v) const { return vertices_[static_cast<std::size_t>(v)]; }
  /// True when 0 <= v < size().
  bool valid(int v) const { return v >= 0 && v < size(); }
  /// True when v is a building.
  bool is_building(int v) const { return vertex(v).kind == VertexKind::kBuilding; }
  /// Adjacent vertices of v with edge lengths (sorted by vertex index).
  std::span<const Neighbour> neighbours(int v) const { return adjacency_[static_cast<std::size_t>(v)]; }
  /// True when a and b are adjacent.
  bool adjacent(int a, int b) const;
  /// Length (mm) of edge a-b, or a negative number when there is none.
  double edge_length_mm(int a, int b) const;
  /// Indices of all building vertices, ascending.
  std::span<const int> buildings() const { return buildings_; }
  /// Dense building slot of v (0..buildings().size()-1), or -1 for roads.
  int building_slot(int v) const { return building_slot_[static_cast<std::size_t>(v)]; }
  /// Buildings near building v (within near_radius_m()), sorted by distance.
  std::span<const NearBuilding> near_buildings(int v) const { return near_[static_cast<std::size_t>(v)]; }
  /// The radius the near lists cover, metres (0 before compute_near_buildings / add_near_building).
  double near_radius_m() const { return near_radius_m_; }
  /// Footprint distance between two buildings, metres (centroid distance when a footprint is missing).
  double building_distance_m(int a, int b) const;
  /// Sum of all building areas, m^2 (the reward's denominator).
  double total_building_area_m2() const { return total_area_m2_; }
  /// Straight-line centroid distance, mm.
  double centroid_distance_mm(int a, int b) const;

 private:
  // Records a and b as near each other when their distance is within radius_m.
  void add_if_near(int a, int b, double radius_m);
  std::vector<Vertex> vertices_;
  std::vector<std::vector<Neighbour>> adjacency_;
  std::vector<std::vector<NearBuilding>> near_;
  std::vector<int> buildings_;
  std::vector<int> building_slot_;
  double near_radius_m_ = 0;
  double total_area_m2_ = 0;
};

}  // namespace rcrs::planner
