#include "agent/area_router.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_set>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

AreaRouter::AreaRouter(const EntityTable& world, double building_penalty) {
  for (const auto& [id, e] : world.entities()) {
    if (urn::is_area_type(e.urn()) && e.x() && e.y()) ids_.push_back(id);
  }
  std::sort(ids_.begin(), ids_.end());
  const std::size_t n = ids_.size();
  x_.resize(n);
  y_.resize(n);
  road_.resize(n);
  arcs_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    index_.emplace(ids_[i], i);
    const Entity* e = world.find(ids_[i]);
    x_[i] = *e->x();
    y_[i] = *e->y();
    road_[i] = !urn::is_building_type(e->urn());
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const Entity* e = world.find(ids_[i]);
    for (const EntityId nb : e->neighbours()) {
      const auto j = index_.find(nb);
      if (j == index_.end() || j->second == i) continue;
      // Both sides must share the passable edge (the traffic simulator rejects a one-sided step).
      const auto back = world.find(nb)->neighbours();
      if (std::find(back.begin(), back.end(), ids_[i]) == back.end()) continue;
      const double dx = static_cast<double>(x_[i] - x_[j->second]);
      const double dy = static_cast<double>(y_[i] - y_[j->second]);
      double c = std::sqrt(dx * dx + dy * dy);
      if (!road_[j->second]) c *= building_penalty;  // entering a building
      arcs_[i].push_back({j->second, std::max(c, 1.0)});
    }
  }
}

bool AreaRouter::is_road(EntityId id) const {
  const auto it = index_.find(id);
  return it != index_.end() && road_[it->second];
}

std::vector<EntityId> AreaRouter::neighbours(EntityId id) const {
  std::vector<EntityId> out;
  const auto it = index_.find(id);
  if (it == index_.end()) return out;
  for (const auto& a : arcs_[it->second]) out.push_back(ids_[a.to]);
  return out;
}

std::optional<AreaPath> AreaRouter::path_to(EntityId from, const std::function<bool(EntityId)>& goal,
                                            const AreaPenalty& penalty) const {
  const auto start = index_.find(from);
  if (start == index_.end()) return std::nullopt;
  const std::size_t n = ids_.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> prev(n, std::numeric_limits<std::uint32_t>::max());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[start->second] = 0;
  open.push({0, start->second});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (goal(ids_[u])) {
      AreaPath p;
      p.cost = d;
      for (std::uint32_t v = u; v != std::numeric_limits<std::uint32_t>::max(); v = prev[v])
        p.areas.push_back(ids_[v]);
      std::reverse(p.areas.begin(), p.areas.end());
      return p;
    }
    for (const auto& a : arcs_[u]) {
      const double factor = penalty ? penalty(ids_[a.to]) : 1.0;
      if (!(factor < std::numeric_limits<double>::infinity())) continue;
      const double nd = d + a.cost * std::max(1.0, factor);
      if (nd < dist[a.to]) {
        dist[a.to] = nd;
        prev[a.to] = u;
        open.push({nd, a.to});
      }
    }
  }
  return std::nullopt;
}

std::optional<AreaPath> AreaRouter::path_to_range(EntityId from, std::int64_t x, std::int64_t y,
                                                  double range_mm, const AreaPenalty& penalty) const {
  const double r2 = range_mm * range_mm;
  auto in_range = [&](EntityId id, bool roads_only) {
    const auto it = index_.find(id);
    if (it == index_.end() || (roads_only && !road_[it->second])) return false;
    const double dx = static_cast<double>(x_[it->second] - x);
    const double dy = static_cast<double>(y_[it->second] - y);
    return dx * dx + dy * dy <= r2;
  };
  if (auto p = path_to(from, [&](EntityId id) { return in_range(id, true); }, penalty)) return p;
  return path_to(from, [&](EntityId id) { return in_range(id, false); }, penalty);
}

std::optional<AreaPath> AreaRouter::path_to_any(EntityId from, const std::vector<EntityId>& targets,
                                                const AreaPenalty& penalty) const {
  const std::unordered_set<EntityId> set(targets.begin(), targets.end());
  return path_to(from, [&](EntityId id) { return set.count(id) != 0; }, penalty);
}

}  // namespace rcrs::agent
