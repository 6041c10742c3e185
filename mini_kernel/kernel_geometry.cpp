#include "mini_kernel/kernel_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mini_kernel/java_random.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
KernelGeometry::KernelGeometry(const EntityTable& world, double cell_mm) : cell_(cell_mm) {
  std::vector<EntityId> ids;
  for (const auto& [id, e] : world.entities()) {
    if (urn::is_area_type(e.urn())) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  double gx0 = std::numeric_limits<double>::max(), gy0 = gx0, gx1 = -gx0, gy1 = -gx0;
  for (EntityId id : ids) {
    const Entity& e = *world.find(id);
    AreaGeometry a;
    a.id = id;
    a.urn = e.urn();
    a.cx = e.x().value_or(0);
    a.cy = e.y().value_or(0);
    a.edges.assign(e.edges().begin(), e.edges().end());
    a.min_x = a.max_x = a.cx;
    a.min_y = a.max_y = a.cy;
    for (const Edge& ed : a.edges) {
      a.min_x = std::min({a.min_x, double(ed.start_x), double(ed.end_x)});
      a.max_x = std::max({a.max_x, double(ed.start_x), double(ed.end_x)});
      a.min_y = std::min({a.min_y, double(ed.start_y), double(ed.end_y)});
      a.max_y = std::max({a.max_y, double(ed.start_y), double(ed.end_y)});
      if (urn::is_building_type(a.urn) && !ed.passable()) {
        walls_.push_back({double(ed.start_x), double(ed.start_y), double(ed.end_x), double(ed.end_y), id});
      }
    }
    gx0 = std::min(gx0, a.min_x);
    gy0 = std::min(gy0, a.min_y);
    gx1 = std::max(gx1, a.max_x);
    gy1 = std::max(gy1, a.max_y);
    index_[id] = areas_.size();
    areas_.push_back(std::move(a));
  }
  if (areas_.empty()) gx0 = gy0 = gx1 = gy1 = 0;
  origin_x_ = gx0;
  origin_y_ = gy0;
  nx_ = static_cast<std::size_t>((gx1 - gx0) / cell_) + 1;
  ny_ = static_cast<std::size_t>((gy1 - gy0) / cell_) + 1;
  area_cells_.assign(nx_ * ny_, {});
  wall_cells_.assign(nx_ * ny_, {});
  for (std::size_t i = 0; i < areas_.size(); ++i) {
    const auto& a = areas_[i];
    for (std::size_t c : cells_for(a.min_x, a.min_y, a.max_x, a.max_y)) area_cells_[c].push_back(i);
  }
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const auto& w = walls_[i];
    for (std::size_t c :
         cells_for(std::min(w.x0, w.x1), std::min(w.y0, w.y1), std::max(w.x0, w.x1), std::max(w.y0, w.y1))) {
      wall_cells_[c].push_back(i);
    }
  }
}

std::vector<std::size_t> KernelGeometry::cells_for(double min_x, double min_y, double max_x,
                                                   double max_y) const {
  auto clampi = [](double v, std::size_t n) {
    if (v < 0) return std::size_t{0};
    auto i = static_cast<std::size_t>(v);
    return std::min(i, n - 1);
  };
  const std::size_t x0 = clampi((min_x - origin_x_) / cell_, nx_),
                    x1 = clampi((max_x - origin_x_) / cell_, nx_);
  const std::size_t y0 = clampi((min_y - origin_y_) / cell_, ny_),
                    y1 = clampi((max_y - origin_y_) / cell_, ny_);
  std::vector<std::size_t> out;
  for (std::size_t y = y0; y <= y1; ++y) {
    for (std::size_t x = x0; x <= x1; ++x) out.push_back(y * nx_ + x);
  }
  return out;
}

const AreaGeometry* KernelGeometry::area(EntityId id) const {
  auto it = index_.find(id);
  return it == index_.end() ? nullptr : &areas_[it->second];
}

std::optional<std::pair<double, double>> KernelGeometry::crossing(EntityId from, EntityId to) const {
  const AreaGeometry* a = area(from);
  if (!a) return std::nullopt;
  for (const Edge& e : a->edges) {
    if (e.neighbour == to && e.passable()) {
      return std::make_pair((e.start_x + e.end_x) / 2.0, (e.start_y + e.end_y) / 2.0);
    }
  }
  return std::nullopt;
}

namespace {

/// rescuecore2's Line2D.getIntersection: the parameter along (ox, oy) + t (dx, dy) where it meets the other
/// line (both infinite), NaN when they are parallel.
double line_intersection(double ox, double oy, double dx, double dy, double px, double py, double qx,
                         double qy) {
  const double d = (dx * qy) - (dy * qx);
  const double t = ((px - ox) * qy) - ((py - oy) * qx);
  if (d > -1e-13 && d < 1e-13) return std::numeric_limits<double>::quiet_NaN();
  return t / d;
}

}  // namespace

std::vector<EntityId> KernelGeometry::visible_areas(double x, double y, double range, int rays) const {
  // The kernel's nearby set: areas whose box meets the square of ±range, in its HashSet's bucket order.
  std::vector<std::size_t> nearby;
  for (std::size_t c : cells_for(x - range, y - range, x + range, y + range)) {
    for (std::size_t i : area_cells_[c]) {
      const auto& a = areas_[i];
      if (a.min_x > x + range || a.max_x < x - range || a.min_y > y + range || a.max_y < y - range) continue;
      nearby.push_back(i);
    }
  }
  std::sort(nearby.begin(), nearby.end());
  nearby.erase(std::unique(nearby.begin(), nearby.end()), nearby.end());
  const std::uint32_t cap = java_grown_table(nearby.size());
  auto bucket = [&](std::size_t i) { return java_bucket(areas_[i].id, cap); };
  std::sort(nearby.begin(), nearby.end(), [&](std::size_t a, std::size_t b) {
    return bucket(a) != bucket(b) ? bucket(a) < bucket(b) : areas_[a].id < areas_[b].id;
  });
  struct Line {
    double px, py, qx, qy;  // origin and direction
    std::size_t near;       // index into nearby
    bool blocking;
  };
  std::vector<Line> lines;
  for (std::size_t n = 0; n < nearby.size(); ++n) {
    const AreaGeometry& a = areas_[nearby[n]];
    const bool building = urn::is_building_type(a.urn);
    for (const Edge& e : a.edges) {
      lines.push_back({double(e.start_x), double(e.start_y), double(e.end_x) - e.start_x,
                       double(e.end_y) - e.start_y, n, building && !e.passable()});
    }
  }
  std::vector<char> visible(nearby.size(), 0);
  std::vector<std::pair<double, std::size_t>> hits;
  const double step = std::numbers::pi * 2 / rays;
  for (int r = 0; r < rays; ++r) {
    const double angle = r * step;
    const double dx = std::sin(angle) * range, dy = std::cos(angle) * range;
    hits.clear();
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const Line& l = lines[k];
      const double d1 = line_intersection(x, y, dx, dy, l.px, l.py, l.qx, l.qy);
      const double d2 = line_intersection(l.px, l.py, l.qx, l.qy, x, y, dx, dy);
      if (d2 >= 0 && d2 <= 1 && d1 > 0 && d1 <= 1) hits.push_back({d1, k});
    }
    std::stable_sort(hits.begin(), hits.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [d, k] : hits) {
      visible[lines[k].near] = 1;
      if (lines[k].blocking) break;
    }
  }
  std::vector<EntityId> out;
  for (std::size_t n = 0; n < nearby.size(); ++n) {
    if (visible[n]) out.push_back(areas_[nearby[n]].id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool KernelGeometry::sight_blocked(double x0, double y0, double x1, double y1) const {
  const double dx = x1 - x0, dy = y1 - y0;
  for (std::size_t c : cells_for(std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1))) {
    for (std::size_t i : wall_cells_[c]) {
      const Wall& w = walls_[i];
      const double qx = w.x1 - w.x0, qy = w.y1 - w.y0;
      const double d1 = line_intersection(x0, y0, dx, dy, w.x0, w.y0, qx, qy);
      const double d2 = line_intersection(w.x0, w.y0, qx, qy, x0, y0, dx, dy);
      if (d2 >= 0 && d2 <= 1 && d1 > 0 && d1 <= 1) return true;
    }
  }
  return false;
}

MoveOutcome KernelGeometry::walk(EntityId current, double x, double y, const std::vector<EntityId>& path,
                                 std::int32_t dest_x, std::int32_t dest_y, double max_distance) const {
  MoveOutcome out;
  out.area = current;
  out.x = x;
  out.y = y;
  const AreaGeometry* here = area(current);
  if (!here) return out;
  std::size_t first = 0;
  while (first < path.size() && path[first] == current) ++first;
  const bool has_dest = !(dest_x == -1 && dest_y == -1);
  if (path.empty() && has_dest) return out;  // a real destination with an empty path is rejected
  // Waypoints: (x, y, area entered at this point).
  struct Wp {
    double x, y;
    EntityId area;
  };
  std::vector<Wp> wps;
  EntityId prev = current;
  for (std::size_t i = first; i < path.size(); ++i) {
    if (path[i] == prev) continue;  // repeated entry: no-op
    auto c = crossing(prev, path[i]);
    if (!c || !area(path[i])) return out;
    wps.push_back({c->first, c->second, path[i]});
    prev = path[i];
  }
  const AreaGeometry* last = area(prev);
  wps.push_back({has_dest ? double(dest_x) : last->cx, has_dest ? double(dest_y) : last->cy, prev});
  out.valid = true;
  double budget = max_distance;
  double cx = x, cy = y;
  for (const Wp& w : wps) {
    const double d = std::hypot(w.x - cx, w.y - cy);
    if (d <= budget) {
      budget -= d;
      out.travelled += d;
      cx = w.x;
      cy = w.y;
      out.area = w.area;
      if (d > 0) {
        out.history.push_back(static_cast<std::int32_t>(cx));
        out.history.push_back(static_cast<std::int32_t>(cy));
      }
      continue;
    }
    // Stop part-way along this leg, still in the area before the crossing.
    const double f = budget / d;
    cx += (w.x - cx) * f;
    cy += (w.y - cy) * f;
    out.travelled += budget;
    if (budget > 0) {
      out.history.push_back(static_cast<std::int32_t>(cx));
      out.history.push_back(static_cast<std::int32_t>(cy));
    }
    budget = 0;
    break;
  }
  out.x = cx;
  out.y = cy;
  return out;
}

}  // namespace rcrs::kernel
