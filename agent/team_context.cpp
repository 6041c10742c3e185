#include "agent/team_context.h"

#include <algorithm>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

std::size_t SharedEntities::share(std::vector<Entity>& entities) {
  std::size_t shared = 0;
  for (Entity& e : entities) {
    const auto [it, added] = kept_.try_emplace(e.id(), e);
    if (added || it->second.shares_properties_with(e)) continue;
    if (it->second == e) {
      e = it->second;  // the copy shares the kept properties; the decoded ones are freed
      ++shared;
    }
  }
  return shared;
}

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
  // One numbering of the areas for the planning graph, the router and the radio codec.
  data->router = AreaRouter(world, building_penalty, data->graph->areas());
  data->codec = RadioCodec(world, data->graph->areas());
  data->models = std::make_shared<planner::ModelCache>();
  data->plans = std::make_shared<planner::PlanMemo>();
  ++builds_;
  cache_[h] = data;
  return data;
}

planner::ModelCacheStats MapCache::model_stats() const {
  planner::ModelCacheStats sum;
  for (const auto& [key, data] : cache_) sum += data->models->stats();
  return sum;
}

planner::PlanMemoStats MapCache::plan_stats() const {
  planner::PlanMemoStats sum;
  for (const auto& [key, data] : cache_) sum += data->plans->stats();
  return sum;
}

void CycleBudget::configure(double budget_ms, int planners) {
  budget_ms_ = std::max(0.0, budget_ms);
  planners_ = std::max(1, planners);
}

void CycleBudget::begin(int t) {
  if (t != cycle_) {
    cycle_ = t;
    used_ = 0;
    charged_ms_ = 0;
  }
  running_ = Clock::now();
}

double CycleBudget::end() {
  if (!running_) return 0;
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - *running_).count();
  charged_ms_ += ms;
  running_.reset();
  return ms;
}

double CycleBudget::spent_ms(int t) const {
  if (t != cycle_) return 0;
  double ms = charged_ms_;
  if (running_) ms += std::chrono::duration<double, std::milli>(Clock::now() - *running_).count();
  return ms;
}

bool CycleBudget::exhausted(int t) const { return spent_ms(t) >= budget_ms_; }

planner::Deadline CycleBudget::next(int t) {
  if (t != cycle_ || !running_) begin(t);
  const double left_ms = budget_ms_ - spent_ms(t);
  const int left = std::max(1, planners_ - used_);
  ++used_;
  if (left_ms <= 0) return planner::Deadline::expired();
  return planner::Deadline::in(std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(left_ms / left)));
}

}  // namespace rcrs::agent
