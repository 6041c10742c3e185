#include "agent/area_router.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

namespace {
// The bound of an unguided search (Dijkstra): nothing known of where the goals lie.
constexpr auto kUnguided = [](std::uint32_t) { return 0.0; };
}  // namespace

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

template <typename Goal, typename Bound>
std::optional<AreaPath> AreaRouter::search(EntityId from, Goal&& goal, const AreaPenalty& penalty,
                                           Bound&& bound) const {
  const int from_node = node_of(from);
  if (from_node < 0) return std::nullopt;
  const auto start = static_cast<std::uint32_t>(from_node);
  const std::size_t n = areas_->size();
  constexpr auto kNone = std::numeric_limits<std::uint32_t>::max();
  // The search's arrays are the thread's, kept between calls (a brigade routes every cycle).
  using Item = std::pair<double, std::uint32_t>;  // (cost so far + bound, area)
  thread_local std::vector<double> dist;
  thread_local std::vector<std::uint32_t> prev;
  thread_local std::vector<std::uint8_t> done;
  thread_local std::vector<Item> open;  // a binary heap, smallest first
  dist.assign(n, std::numeric_limits<double>::infinity());
  prev.assign(n, kNone);
  done.assign(n, 0);
  open.clear();
  const auto push = [&](double d, std::uint32_t v) {
    open.emplace_back(d + bound(v), v);
    std::push_heap(open.begin(), open.end(), std::greater<>{});
  };
  dist[start] = 0;
  push(0, start);
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>{});
    const std::uint32_t u = open.back().second;
    open.pop_back();
    if (done[u]) continue;  // a stale entry: u was settled through a cheaper one
    done[u] = 1;
    const double d = dist[u];
    if (goal(u)) {
      AreaPath p;
      p.cost = d;
      for (std::uint32_t v = u; v != kNone; v = prev[v]) p.areas.push_back(areas_->id_of(v));
      std::reverse(p.areas.begin(), p.areas.end());
      return p;
    }
    for (const auto& a : arcs_[u]) {
      if (done[a.to]) continue;
      const double factor = penalty ? penalty(areas_->id_of(a.to)) : 1.0;
      if (!(factor < std::numeric_limits<double>::infinity())) continue;
      const double nd = d + a.cost * std::max(1.0, factor);
      if (nd < dist[a.to]) {
        dist[a.to] = nd;
        prev[a.to] = u;
        push(nd, a.to);
      }
    }
  }
  return std::nullopt;
}

std::optional<AreaPath> AreaRouter::path_to(EntityId from, const std::function<bool(EntityId)>& goal,
                                            const AreaPenalty& penalty) const {
  const auto id_goal = [&](std::uint32_t u) { return goal(areas_->id_of(u)); };
  return search(from, id_goal, penalty, kUnguided);
}

std::optional<AreaPath> AreaRouter::path_to_range(EntityId from, std::int64_t x, std::int64_t y,
                                                  double range_mm, const AreaPenalty& penalty) const {
  // Every area a search reaches is routable (placed), so the goals read its centroid directly.
  const double r2 = range_mm * range_mm;
  const auto gap2 = [&](std::uint32_t i) {
    const double dx = static_cast<double>(x_[i] - x);
    const double dy = static_cast<double>(y_[i] - y);
    return dx * dx + dy * dy;
  };
  // An arc costs at least the straight line between its centroids (buildings and penalties only add), so the
  // straight line to the range is a consistent bound; it is 0 inside the range, where every goal lies.
  const auto to_range = [&](std::uint32_t i) { return std::max(0.0, std::sqrt(gap2(i)) - range_mm); };
  const auto in_range = [&](std::uint32_t i, bool roads_only) {
    return (!roads_only || road_[i]) && gap2(i) <= r2;
  };
  const auto road_in_range = [&](std::uint32_t i) { return in_range(i, true); };
  if (auto p = search(from, road_in_range, penalty, to_range)) return p;
  return search(from, [&](std::uint32_t i) { return in_range(i, false); }, penalty, to_range);
}

std::optional<AreaPath> AreaRouter::path_to_any(EntityId from, const std::vector<EntityId>& targets,
                                                const AreaPenalty& penalty) const {
  std::vector<std::uint32_t> nodes;
  for (const EntityId t : targets) {
    if (const int j = node_of(t); j >= 0) nodes.push_back(static_cast<std::uint32_t>(j));
  }
  std::sort(nodes.begin(), nodes.end());
  return search(from, [&](std::uint32_t u) { return std::binary_search(nodes.begin(), nodes.end(), u); },
                penalty, kUnguided);
}

}  // namespace rcrs::agent
