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
    if (done[slot]) {
      continue;
    }
    AgentPlan& p = plans[static_cast<std::size_t>(agents[slot])];
    const int here = s.agent_vertex[static_cast<std::size_t>(agents[slot])];
    const int v = nearest[slot];
    if (v == -1) {
      p.targets.clear();
      p.next_vertex = here;  // no reachable fire: stay
      continue;
    }
    // Overflow: join the nearest burning building (its search has settled v).
    ++load[static_cast<std::size_t>(v)];
    p.targets = {v};
    p.next_vertex = searches_[slot]->first_step_to(v);
  }
}

GreedyPlanner::GreedyPlanner(std::shared_ptr<const World> world)
    : Planner(std::move(world)), assigner_(this->world()) {
  params().declare_int("seed", 1, 0, std::numeric_limits<std::int32_t>::max(),
                       "random seed (unused by greedy)");
  params().declare_bool(
      "multi_agent_targets", false,
      "several agents per target up to need / water_per_agent_step (paper: one per target)");
  params().declare_double("water_per_agent_step", 3000.0, 1.0, 1e9,
                          "water one agent delivers per step (RCRS fire.extinguish.max-sum)");
}

Plan GreedyPlanner::solve(const State& state, const Deadline& /*deadline*/) {
  Plan plan;
  plan.agents.resize(state.agent_vertex.size());
  std::vector<int> load(static_cast<std::size_t>(world().size()), 0);
  std::vector<int> all(state.agent_vertex.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    all[i] = static_cast<int>(i);
  }
  assigner_.assign(state, all, load, params().get_bool("multi_agent_targets"),
                   params().get_double("water_per_agent_step"), plan.agents);
  plan.status = PlannerStatus::kApproximate;
  return plan;
}

}  // namespace rcrs::planner
