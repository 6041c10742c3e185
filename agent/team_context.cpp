#include "agent/team_context.h"

#include <time.h>

#include <algorithm>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

namespace {

/// The calling thread's CPU time, ms (0 where the clock is not available).
double thread_cpu_ms() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0;
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

}  // namespace

std::size_t SharedEntities::share(std::vector<Entity>& entities) {
  const std::lock_guard lock(mutex_);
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

std::size_t SharedEntities::size() const {
  const std::lock_guard lock(mutex_);
  return kept_.size();
}

std::shared_ptr<const MapData> MapCache::get(const EntityTable& world, double building_penalty,
                                             double near_radius_m) {
  std::vector<EntityId> ids;
  for (const auto& [id, e] : world.entities()) {
    if (urn::is_area_type(e.urn()) || e.urn() == urn::entity::kFireBrigade) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  // Held while a map is built: an agent of another thread wanting the same map waits for it, not builds it
  // again.
  const std::lock_guard lock(mutex_);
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
  data->views = std::make_shared<AreaViews>();
  ++builds_;
  cache_[h] = data;
  return data;
}

std::size_t MapCache::builds() const {
  const std::lock_guard lock(mutex_);
  return builds_;
}

planner::ModelCacheStats MapCache::model_stats() const {
  const std::lock_guard lock(mutex_);
  planner::ModelCacheStats sum;
  for (const auto& [key, data] : cache_) sum += data->models->stats();
  return sum;
}

planner::PlanMemoStats MapCache::plan_stats() const {
  const std::lock_guard lock(mutex_);
  planner::PlanMemoStats sum;
  for (const auto& [key, data] : cache_) sum += data->plans->stats();
  return sum;
}

void CycleBudget::configure(double budget_ms, int planners) {
  const std::lock_guard lock(mutex_);
  budget_ms_ = std::max(0.0, budget_ms);
  planners_ = std::max(1, planners);
}

void CycleBudget::begin_locked(int t, Clock::time_point now, double cpu_ms) {
  if (t != cycle_) {
    cycle_ = t;
    used_ = 0;
    charged_ms_ = 0;
  }
  const std::thread::id me = std::this_thread::get_id();
  for (Running& r : running_) {
    if (r.thread == me) {  // begun twice without end(): the first handling is over
      r.since = now;
      r.cpu_since_ms = cpu_ms;
      return;
    }
  }
  if (running_.empty()) {
    busy_since_ =
        std::max(now, busy_until_);  // a begin read before another thread's end is not counted twice
    busy_cycle_ = t;
  }
  running_.push_back(Running{me, now, cpu_ms});
}

// The two clocks are read so that a handling's CPU interval lies inside its wall interval: the wall clock
// first at the beginning and last at the end, both before waiting for the lock. Read the other way round, a
// handling's CPU time came out up to 0.1 ms above its wall time on a virtual machine's clocks, and a cycle's
// CPU median above its wall median.
void CycleBudget::begin(int t) {
  const Clock::time_point now = Clock::now();
  const double cpu = thread_cpu_ms();
  const std::lock_guard lock(mutex_);
  begin_locked(t, now, cpu);
}

double CycleBudget::end() {
  const double cpu = thread_cpu_ms();
  const Clock::time_point now = Clock::now();
  const std::lock_guard lock(mutex_);
  const std::thread::id me = std::this_thread::get_id();
  const auto it = std::find_if(running_.begin(), running_.end(), [&](const Running& r) { return r.thread == me; });
  if (it == running_.end()) return 0;
  const double ms = std::chrono::duration<double, std::milli>(now - it->since).count();
  charged_ms_ += ms;
  times_[cycle_].handling_ms += ms;
  times_[cycle_].cpu_ms += std::max(0.0, cpu - it->cpu_since_ms);
  running_.erase(it);
  if (running_.empty()) {
    times_[busy_cycle_].busy_ms +=
        std::max(0.0, std::chrono::duration<double, std::milli>(now - busy_since_).count());
    busy_until_ = std::max(now, busy_until_);
  }
  return ms;
}

double CycleBudget::spent_locked(int t, Clock::time_point now) const {
  if (t != cycle_) return 0;
  double ms = charged_ms_;
  for (const Running& r : running_) ms += std::chrono::duration<double, std::milli>(now - r.since).count();
  return ms;
}

double CycleBudget::spent_ms(int t) const {
  const std::lock_guard lock(mutex_);
  return spent_locked(t, Clock::now());
}

bool CycleBudget::exhausted(int t) const {
  const std::lock_guard lock(mutex_);
  return spent_locked(t, Clock::now()) >= budget_ms_;
}

double CycleBudget::budget_ms() const {
  const std::lock_guard lock(mutex_);
  return budget_ms_;
}

std::map<int, CycleTimes> CycleBudget::times() const {
  const std::lock_guard lock(mutex_);
  return times_;
}

planner::Deadline CycleBudget::next(int t) {
  const std::lock_guard lock(mutex_);
  const Clock::time_point now = Clock::now();
  const std::thread::id me = std::this_thread::get_id();
  const bool running = std::any_of(running_.begin(), running_.end(), [&](const Running& r) { return r.thread == me; });
  if (t != cycle_ || !running) begin_locked(t, now, thread_cpu_ms());
  const double left_ms = budget_ms_ - spent_locked(t, now);
  const int left = std::max(1, planners_ - used_);
  ++used_;
  if (left_ms <= 0) return planner::Deadline::expired();
  return planner::Deadline::in(std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(left_ms / left)));
}

}  // namespace rcrs::agent
