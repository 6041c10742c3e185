#include "planner/greedy_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <tuple>

namespace rcrs::planner {

int target_capacity(const State& s, int v, bool multi_agent_targets, double water_per_agent_step) {
  if (!multi_agent_targets || water_per_agent_step <= 0) {
    return 1;
  }
  const double need = s.need(v);
  if (need <= 0) {
    return 1;
  }
  return std::max(1, static_cast<int>(std::ceil(need / water_per_agent_step - 1e-9)));
}

void GreedyAssigner::assign(const State& s, std::span<const int> agents, std::vector<int>& load,
                            bool multi_agent_targets, double water_per_agent_step,
                            std::vector<AgentPlan>& plans) {
  while (searches_.size() < agents.size()) {
    searches_.push_back(std::make_unique<IncrementalDijkstra>(*world_));
  }
  auto is_task = [&](int v) { return s.is_burning(v) && s.weight(v) > 0; };
  std::vector<int> nearest(agents.size(), -1);  // first burning found, for overflow
  // (distance, slot, target): slot indexes `agents`.
  using Cand = std::tuple<double, int, int>;
  std::priority_queue<Cand, std::vector<Cand>, std::greater<>> heap;
  auto advance = [&](int slot) {
    IncrementalDijkstra& search = *searches_[static_cast<std::size_t>(slot)];
    for (int v = search.next(); v != -1; v = search.next()) {
      if (!is_task(v)) {
        continue;
      }
      if (nearest[static_cast<std::size_t>(slot)] == -1) {
        nearest[static_cast<std::size_t>(slot)] = v;
      }
      if (load[static_cast<std::size_t>(v)] <
          target_capacity(s, v, multi_agent_targets, water_per_agent_step)) {
        heap.emplace(search.distance(v), slot, v);
        return;
      }
    }
  };
  for (std::size_t slot = 0; slot < agents.size(); ++slot) {
    searches_[slot]->reset(s.agent_vertex[static_cast<std::size_t>(agents[slot])]);
    advance(static_cast<int>(slot));
  }
  std::vector<std::uint8_t> done(agents.size(), 0);
  while (!heap.empty()) {
    auto [d, slot, v] = heap.top();
    heap.pop();
    if (load[static_cast<std::size_t>(v)] >=
        target_capacity(s, v, multi_agent_targets, water_per_agent_step)) {
      advance(slot);
      continue;
    }
    ++load[static_cast<std::size_t>(v)];
    done[static_cast<std::size_t>(slot)] = 1;
    AgentPlan& p = plans[static_cast<std::size_t>(agents[static_cast<std::size_t>(slot)])];
    p.targets = {v};
    p.next_vertex = searches_[static_cast<std::size_t>(slot)]->first_step_to(v);
  }
  for (std::size_t slot = 0; slot < agents.size(); ++slot) {
    if (!done[slot]) {
      join_nearest(s, agents[slot], *searches_[slot], nearest[slot], load, plans);
    }
  }
  if (searches_.size() > kKeptSearches) {
    searches_.resize(kKeptSearches);  // a big team's searches are made again when needed
  }
}

void GreedyAssigner::join_nearest(const State& s, int agent, const IncrementalDijkstra& search, int nearest,
                                  std::vector<int>& load, std::vector<AgentPlan>& plans) {
  AgentPlan& p = plans[static_cast<std::size_t>(agent)];
  if (nearest == -1) {
    p.targets.clear();
    p.next_vertex = s.agent_vertex[static_cast<std::size_t>(agent)];  // no reachable fire: stay
    return;
  }
  // Overflow: join the nearest burning building (its search has settled it).
  ++load[static_cast<std::size_t>(nearest)];
  p.targets = {nearest};
  p.next_vertex = search.first_step_to(nearest);
}

GreedyPlanner::GreedyPlanner(std::shared_ptr<const World> world)
    : Planner("greedy", std::move(world)), assigner_(this->world()) {}

Plan GreedyPlanner::solve(const State& state, const Deadline& /*deadline*/) {
  Plan plan;
  plan.agents.resize(state.agent_vertex.size());
  std::vector<int> load(static_cast<std::size_t>(world().size()), 0);
  std::vector<int> all(state.agent_vertex.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    all[i] = static_cast<int>(i);
  }
  assigner_.assign(state, all, load, common().multi_agent_targets, common().water_per_agent_step, plan.agents);
  plan.status = PlannerStatus::kApproximate;
  return plan;
}

}  // namespace rcrs::planner
