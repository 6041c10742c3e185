#pragma once
// Hand-drawn worlds for the planner tests: vertices at metre coordinates, no footprints (centroid distances).

#include <memory>
#include <utility>
#include <vector>

#include "planner/world.h"

namespace rcrs::planner::testing {

/// One drawn vertex: building or road at (x, y) metres, with a total area.
struct DrawnVertex {
  bool building = false;  ///< Building (true) or road.
  double x_m = 0;         ///< X, m.
  double y_m = 0;         ///< Y, m.
  double area_m2 = 0;     ///< Area (buildings).
  bool flammable = true;  ///< Refuges: false.
};

/// Builds a world from drawn vertices and edges (edge length = centroid distance unless given > 0, in
/// metres).
inline std::shared_ptr<World> drawn_world(const std::vector<DrawnVertex>& vs,
                                          const std::vector<std::pair<int, int>>& edges,
                                          double near_radius_m = 50.0,
                                          const std::vector<double>& lengths_m = {}) {
  auto w = std::make_shared<World>();
  for (const DrawnVertex& d : vs) {
    Vertex v;
    v.kind = d.building ? VertexKind::kBuilding : VertexKind::kRoad;
    v.centroid = {d.x_m * 1000.0, d.y_m * 1000.0};
    v.area_m2 = d.building ? d.area_m2 : 0.0;
    v.flammable = d.flammable;
    w->add_vertex(v);
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const double len = i < lengths_m.size() ? lengths_m[i] * 1000.0 : 0.0;
    w->add_edge(edges[i].first, edges[i].second, len);
  }
  w->compute_near_buildings(near_radius_m);
  return w;
}

/// A road (shorthand).
inline DrawnVertex road(double x, double y) {
  return {false, x, y, 0, true};
}
/// A building (shorthand).
inline DrawnVertex building(double x, double y, double area) {
  return {true, x, y, area, true};
}

/// Appends roads 0..n-1 in a row along y = 0, 10 m apart, each linked to the previous one.
inline void add_road_row(int n, std::vector<DrawnVertex>& vs, std::vector<std::pair<int, int>>& edges) {
  for (int i = 0; i < n; ++i) {
    vs.push_back(road(i * 10.0, 0));
    if (i > 0) {
      edges.emplace_back(static_cast<int>(vs.size()) - 2, static_cast<int>(vs.size()) - 1);
    }
  }
}

/// A building of a row world: where it stands, its area and the road of the row its door is on.
struct RowBuilding {
  double x_m = 0;      ///< X, m.
  double y_m = 0;      ///< Y, m.
  double area_m2 = 0;  ///< Area.
  int road = 0;        ///< The road (0..roads-1) it is linked to.
};

/// Roads 0..roads-1 in a row (add_road_row), then the buildings as vertices roads, roads + 1, ..., each
/// linked to its road.
inline std::shared_ptr<World> row_world(int roads, const std::vector<RowBuilding>& buildings,
                                        double near_radius_m) {
  std::vector<DrawnVertex> vs;
  std::vector<std::pair<int, int>> edges;
  add_road_row(roads, vs, edges);
  for (const RowBuilding& b : buildings) {
    edges.emplace_back(b.road, static_cast<int>(vs.size()));
    vs.push_back(building(b.x_m, b.y_m, b.area_m2));
  }
  return drawn_world(vs, edges, near_radius_m);
}

}  // namespace rcrs::planner::testing
