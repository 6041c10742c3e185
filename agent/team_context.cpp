#include "agent/team_context.h"

#include <algorithm>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

std::shared_ptr<const MapData> MapCache::get(const EntityTable& world, double building_penalty,
                                             double near_radius_m) {
  std::vector<EntityId> ids;
  for (const auto& [id, e] : world.entities()) {
    if (urn::is_area_type(e.urn()) || e.urn() == urn::entity::kFireBrigade) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  std::uint64_t h = 1469598103934665603ull;
  for (const EntityId id : ids) {
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(id));
    h *= 1099511628211ull;
  }
  if (const auto it = cache_.find(h); it != cache_.end()) return it->second;
  auto data = std::make_shared<MapData>();
  map::PlanningGraphOptions opt;
  opt.near_radius_m = near_radius_m;
  data->graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(world, opt));
  data->router = AreaRouter(world, building_penalty);
  data->codec = RadioCodec(world);
  ++builds_;
  cache_[h] = data;
  return data;
}

void CycleBudget::configure(double budget_ms, int planners) {
  budget_ms_ = std::max(0.0, budget_ms);
  planners_ = std::max(1, planners);
}

void CycleBudget::begin(int t) {
  if (t != cycle_) {
    cycle_ = t;
    used_ = 0;
    start_ = std::chrono::steady_clock::now();
  }
}

bool CycleBudget::exhausted(int t) const {
  if (t != cycle_) return false;
  return std::chrono::steady_clock::now() >=
         start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double, std::milli>(budget_ms_));
}

planner::Deadline CycleBudget::next(int t) {
  begin(t);
  const auto now = std::chrono::steady_clock::now();
  const auto end = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double, std::milli>(budget_ms_));
  const int left = std::max(1, planners_ - used_);
  ++used_;
  if (now >= end) return planner::Deadline::expired();
  const auto slice = (end - now) / left;
  return planner::Deadline::at(now + slice);
}

}  // namespace rcrs::agent
