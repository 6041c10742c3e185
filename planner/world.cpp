#include "planner/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace rcrs::planner {
namespace {

double point_segment_distance(PointMm p, PointMm a, PointMm b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double cross(PointMm o, PointMm a, PointMm b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool segments_intersect(PointMm a, PointMm b, PointMm c, PointMm d) {
  const double d1 = cross(c, d, a);
  const double d2 = cross(c, d, b);
  const double d3 = cross(a, b, c);
  const double d4 = cross(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool point_in_polygon(PointMm p, std::span<const PointMm> poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if (((poly[i].y > p.y) != (poly[j].y > p.y)) &&
        (p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)) {
      inside = !inside;
    }
  }
  return inside;
}

struct Box {
  double x0, y0, x1, y1;
};

Box bounds(const Vertex& v) {
  if (v.footprint.empty()) {
    return {v.centroid.x, v.centroid.y, v.centroid.x, v.centroid.y};
  }
  Box b{v.footprint[0].x, v.footprint[0].y, v.footprint[0].x, v.footprint[0].y};
  for (const PointMm& p : v.footprint) {
    b.x0 = std::min(b.x0, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

double box_gap_mm(const Box& a, const Box& b) {
  const double dx = std::max({0.0, a.x0 - b.x1, b.x0 - a.x1});
  const double dy = std::max({0.0, a.y0 - b.y1, b.y0 - a.y1});
  return std::hypot(dx, dy);
}

}  // namespace

double polygon_distance_mm(std::span<const PointMm> a, std::span<const PointMm> b) {
  if (a.empty() || b.empty()) {
    throw std::invalid_argument("polygon_distance_mm: empty polygon");
  }
  if (a.size() == 1 && b.size() == 1) {
    return std::hypot(a[0].x - b[0].x, a[0].y - b[0].y);
  }
  if (a.size() >= 3 && point_in_polygon(b[0], a)) {
    return 0.0;
  }
  if (b.size() >= 3 && point_in_polygon(a[0], b)) {
    return 0.0;
  }
  double best = std::numeric_limits<double>::infinity();
  const std::size_t na = a.size();
  const std::size_t nb = b.size();
  for (std::size_t i = 0; i < na; ++i) {
    const PointMm a0 = a[i];
    const PointMm a1 = a[(i + 1) % na];
    for (std::size_t j = 0; j < nb; ++j) {
      const PointMm b0 = b[j];
      const PointMm b1 = b[(j + 1) % nb];
      if (segments_intersect(a0, a1, b0, b1)) {
        return 0.0;
      }
      best = std::min({best, point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1),
                       point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)});
    }
  }
  return best;
}

int World::add_vertex(Vertex v) {
  if (!(v.area_m2 >= 0)) {
    throw std::invalid_argument("World::add_vertex: negative or NaN area_m2");
  }
  const int index = size();
  if (v.kind == VertexKind::kBuilding) {
    building_slot_.push_back(static_cast<int>(buildings_.size()));
    buildings_.push_back(index);
    total_area_m2_ += v.area_m2;
  } else {
    building_slot_.push_back(-1);
  }
  vertices_.push_back(std::move(v));
  adjacency_.emplace_back();
  near_.emplace_back();
  return index;
}

void World::add_edge(int a, int b, double length_mm) {
  if (!valid(a) || !valid(b)) {
    throw std::invalid_argument("World::add_edge: vertex index out of range (" + std::to_string(a) + ", " +
                                std::to_string(b) + ")");
  }
  if (a == b) {
    throw std::invalid_argument("World::add_edge: self-loop on vertex " + std::to_string(a));
  }
  if (!(length_mm > 0)) {
    length_mm = std::max(1.0, centroid_distance_mm(a, b));
  }
  auto insert = [&](int from, int to) {
    auto& list = adjacency_[static_cast<std::size_t>(from)];
    auto it = std::lower_bound(list.begin(), list.end(), to,
                               [](const Neighbour& n, int v) { return n.vertex < v; });
    if (it != list.end() && it->vertex == to) {
      it->length_mm = std::min(it->length_mm, length_mm);
    } else {
      list.insert(it, Neighbour{to, length_mm});
    }
  };
  insert(a, b);
  insert(b, a);
}

bool World::adjacent(int a, int b) const {
  return edge_length_mm(a, b) >= 0;
}

double World::edge_length_mm(int a, int b) const {
  if (!valid(a) || !valid(b)) {
    return -1;
  }
  const auto list = neighbours(a);
  auto it =
      std::lower_bound(list.begin(), list.end(), b, [](const Neighbour& n, int v) { return n.vertex < v; });
  return (it != list.end() && it->vertex == b) ? it->length_mm : -1.0;
}

double World::centroid_distance_mm(int a, int b) const {
  const PointMm& p = vertex(a).centroid;
  const PointMm& q = vertex(b).centroid;
  return std::hypot(p.x - q.x, p.y - q.y);
}

double World::building_distance_m(int a, int b) const {
  const Vertex& va = vertex(a);
  const Vertex& vb = vertex(b);
  if (va.footprint.empty() || vb.footprint.empty()) {
    return centroid_distance_mm(a, b) / 1000.0;
  }
  return polygon_distance_mm(va.footprint, vb.footprint) / 1000.0;
}

void World::compute_near_buildings(double radius_m) {
  if (!(radius_m >= 0)) {
    throw std::invalid_argument("World::compute_near_buildings: negative radius_m");
  }
  for (auto& list : near_) {
    list.clear();
  }
  near_radius_m_ = radius_m;
  if (buildings_.empty()) {
    return;
  }
  std::vector<Box> boxes;
  boxes.reserve(buildings_.size());
  double max_extent = 0;
  for (int b : buildings_) {
    boxes.push_back(bounds(vertex(b)));
    max_extent = std::max({max_extent, boxes.back().x1 - boxes.back().x0, boxes.back().y1 - boxes.back().y0});
  }
  // Spatial hash on box centres; a cell is at least (radius + largest extent) wide, so candidates lie in the
  // 3x3 neighbourhood of a building's cell.
  const double cell = std::max(1.0, radius_m * 1000.0 + max_extent);
  auto key = [](std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffffLL); };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  std::vector<std::pair<std::int64_t, std::int64_t>> cell_of(buildings_.size());
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    const double cx = (boxes[i].x0 + boxes[i].x1) / 2;
    const double cy = (boxes[i].y0 + boxes[i].y1) / 2;
    cell_of[i] = {static_cast<std::int64_t>(std::floor(cx / cell)),
                  static_cast<std::int64_t>(std::floor(cy / cell))};
    grid[key(cell_of[i].first, cell_of[i].second)].push_back(static_cast<int>(i));
  }
  const double radius_mm = radius_m * 1000.0;
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto it = grid.find(key(cell_of[i].first + dx, cell_of[i].second + dy));
        if (it == grid.end()) {
          continue;
        }
        for (int j : it->second) {
          const auto uj = static_cast<std::size_t>(j);
          if (uj > i && box_gap_mm(boxes[i], boxes[uj]) <= radius_mm) {
            add_if_near(buildings_[i], buildings_[uj], radius_m);
          }
        }
      }
    }
  }
  for (auto& list : near_) {
    std::sort(list.begin(), list.end(), [](const NearBuilding& x, const NearBuilding& y) {
      return x.distance_m < y.distance_m || (x.distance_m == y.distance_m && x.vertex < y.vertex);
    });
  }
}

void World::add_if_near(int a, int b, double radius_m) {
  const double dist_m = building_distance_m(a, b);
  if (dist_m <= radius_m) {
    near_[static_cast<std::size_t>(a)].push_back({b, dist_m});
    near_[static_cast<std::size_t>(b)].push_back({a, dist_m});
  }
}

void World::add_near_building(int a, int b, double distance_m) {
  if (!valid(a) || !valid(b) || !is_building(a) || !is_building(b) || a == b) {
    throw std::invalid_argument("World::add_near_building: both must be distinct buildings (" +
                                std::to_string(a) + ", " + std::to_string(b) + ")");
  }
  if (!(distance_m >= 0)) {
    throw std::invalid_argument("World::add_near_building: negative distance_m");
  }
  auto insert = [&](int from, int to) {
    auto& list = near_[static_cast<std::size_t>(from)];
    std::erase_if(list, [to](const NearBuilding& n) { return n.vertex == to; });
    list.push_back({to, distance_m});
    std::sort(list.begin(), list.end(), [](const NearBuilding& x, const NearBuilding& y) {
      return x.distance_m < y.distance_m || (x.distance_m == y.distance_m && x.vertex < y.vertex);
    });
  };
  insert(a, b);
  insert(b, a);
  near_radius_m_ = std::max(near_radius_m_, distance_m);
}

}  // namespace rcrs::planner
