#include "agent/search_planner.h"

#include <algorithm>
#include <limits>

namespace rcrs::agent {

bool SearchPlanner::uncovered(const WorldModel& world, EntityId building) const {
  const auto i = world.index_of(building);
  return i && stale(world, world.coverage()[*i]);
}

bool SearchPlanner::stale(const WorldModel& world, int covered_at) const {
  if (covered_at < 0) return true;
  return world.now() - covered_at > settings_.stale_after;
}

std::unordered_map<EntityId, EntityId> SearchPlanner::goals(const WorldModel& world,
                                                            std::vector<EntityId> searchers) const {
  std::sort(searchers.begin(), searchers.end());
  std::vector<std::pair<EntityId, std::pair<std::int64_t, std::int64_t>>> candidates;
  const std::vector<int>& coverage = world.coverage();
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    if (!stale(world, coverage[i])) continue;
    const EntityId b = world.buildings()[i];
    if (const auto p = world.xy(b)) candidates.emplace_back(b, *p);
  }
  std::unordered_map<EntityId, EntityId> out;
  std::vector<std::pair<std::int64_t, std::int64_t>> taken;
  std::vector<bool> used(candidates.size(), false);
  const double spread2 = settings_.spread_mm * settings_.spread_mm;
  for (const EntityId s : searchers) {
    std::optional<std::pair<std::int64_t, std::int64_t>> from;
    if (s == world.self()) {
      from = world.xy(s);
    } else if (const BrigadeKnowledge* k = world.brigade(s); k != nullptr && k->position != 0) {
      from = world.xy(k->position);
    }
    if (!from) continue;
    // Nearest candidate away from the goals taken; else nearest unused.
    double best = std::numeric_limits<double>::infinity(), best_any = best;
    std::size_t pick = candidates.size(), pick_any = candidates.size();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (used[i]) continue;
      const double dx = static_cast<double>(candidates[i].second.first - from->first);
      const double dy = static_cast<double>(candidates[i].second.second - from->second);
      const double d = dx * dx + dy * dy;
      if (d < best_any) {
        best_any = d;
        pick_any = i;
      }
      if (d >= best) continue;
      bool far = true;
      for (const auto& t : taken) {
        const double tx = static_cast<double>(candidates[i].second.first - t.first);
        const double ty = static_cast<double>(candidates[i].second.second - t.second);
        if (tx * tx + ty * ty < spread2) {
          far = false;
          break;
        }
      }
      if (far) {
        best = d;
        pick = i;
      }
    }
    if (pick == candidates.size()) pick = pick_any;
    if (pick == candidates.size()) continue;
    used[pick] = true;
    taken.push_back(candidates[pick].second);
    out[s] = candidates[pick].first;
  }
  return out;
}

EntityId SearchPlanner::goal_for_self(const WorldModel& world, const std::vector<EntityId>& searchers) {
  if (current_ != 0 && uncovered(world, current_)) return current_;
  // Only the searchers up to and including self matter for self's pick.
  std::vector<EntityId> upto;
  for (const EntityId s : searchers) {
    if (s <= world.self()) upto.push_back(s);
  }
  if (std::find(upto.begin(), upto.end(), world.self()) == upto.end()) upto.push_back(world.self());
  const auto g = goals(world, upto);
  const auto it = g.find(world.self());
  current_ = it == g.end() ? 0 : it->second;
  return current_;
}

}  // namespace rcrs::agent
