#include "agent/area_router.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_set>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

AreaRouter::AreaRouter(const EntityTable& world, double building_penalty,
                       std::shared_ptr<const map::IdIndex> areas)
    : areas_(areas ? std::move(areas) : map::IdIndex::areas(world)) {
  const std::size_t n = areas_->size();
  x_.resize(n);
  y_.resize(n);
  road_.resize(n);
  placed_.resize(n);
  arcs_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Entity* e = world.find(areas_->id_of(i));
    placed_[i] = e != nullptr && e->x() && e->y();  // an area without a centroid is not routed through
    if (!placed_[i]) continue;
    x_[i] = *e->x();
    y_[i] = *e->y();
    road_[i] = !urn::is_building_type(e->urn());
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!placed_[i]) continue;
    const EntityId id = areas_->id_of(i);
    for (const EntityId nb : world.find(id)->neighbours()) {
      const int j = node_of(nb);
      if (j < 0 || static_cast<std::uint32_t>(j) == i) continue;
      // Both sides must share the passable edge (the traffic simulator rejects a one-sided step).
      const auto back = world.find(nb)->neighbours();
      if (std::find(back.begin(), back.end(), id) == back.end()) continue;
      const auto ju = static_cast<std::size_t>(j);
      const double dx = static_cast<double>(x_[i] - x_[ju]);
      const double dy = static_cast<double>(y_[i] - y_[ju]);
      double c = std::sqrt(dx * dx + dy * dy);
      if (!road_[ju]) c *= building_penalty;  // entering a building
      arcs_[i].push_back({static_cast<std::uint32_t>(j), std::max(c, 1.0)});
    }
  }
}

int AreaRouter::node_of(EntityId id) const {
  const int i = areas_->index_of(id);
  return i >= 0 && placed_[static_cast<std::size_t>(i)] ? i : -1;
}

bool AreaRouter::is_road(EntityId id) const {
  const int i = node_of(id);
  return i >= 0 && road_[static_cast<std::size_t>(i)];
}

std::vector<EntityId> AreaRouter::neighbours(EntityId id) const {
  std::vector<EntityId> out;
  const int i = node_of(id);
  if (i < 0) return out;
  for (const auto& a : arcs_[static_cast<std::size_t>(i)]) out.push_back(areas_->id_of(a.to));
  return out;
}

std::optional<AreaPath> AreaRouter::path_to(EntityId from, const std::function<bool(EntityId)>& goal,
                                            const AreaPenalty& penalty) const {
  const int from_node = node_of(from);
  if (from_node < 0) return std::nullopt;
  const auto start = static_cast<std::uint32_t>(from_node);
  const std::size_t n = areas_->size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> prev(n, std::numeric_limits<std::uint32_t>::max());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[start] = 0;
  open.push({0, start});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (goal(areas_->id_of(u))) {
      AreaPath p;
      p.cost = d;
      for (std::uint32_t v = u; v != std::numeric_limits<std::uint32_t>::max(); v = prev[v])
        p.areas.push_back(areas_->id_of(v));
      std::reverse(p.areas.begin(), p.areas.end());
      return p;
    }
    for (const auto& a : arcs_[u]) {
      const double factor = penalty ? penalty(areas_->id_of(a.to)) : 1.0;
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
    const int i = node_of(id);
    if (i < 0 || (roads_only && !road_[static_cast<std::size_t>(i)])) return false;
    const double dx = static_cast<double>(x_[static_cast<std::size_t>(i)] - x);
    const double dy = static_cast<double>(y_[static_cast<std::size_t>(i)] - y);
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
