#pragma once
/// @file Greedy (paper Table 1): every agent goes to the nearest burning building (Dijkstra over edge
/// lengths); two agents never take the same target (unless `multi_agent_targets` lets a building's water need
/// call for several). Also the fallback every other planner uses when its budget runs out.
///
/// The assignment is a global greedy matching by path length: the (agent, free target) pair with the shortest
/// path is fixed first, then the next, each agent's Dijkstra resuming only as far as its next free target.
/// Agents left over (more agents than target capacity) join their nearest burning building.

#include <memory>
#include <span>
#include <vector>

#include "planner/planner.h"
#include "planner/shortest_paths.h"

namespace rcrs::planner {

/// How many agents a target may take: 1, or ceil(need / water_per_agent_step) when multi-agent targets are
/// on.
int target_capacity(const State& s, int v, bool multi_agent_targets, double water_per_agent_step);

/// The greedy nearest-free-target assignment (reusable scratch space, one per planner).
class GreedyAssigner {
 public:
  /// Binds to a world (it must outlive this object).
  explicit GreedyAssigner(const World& world) : world_(&world) {}
  /// Plans agents `agents` (indices into s.agent_vertex) into `plans` (sized to the agent count). `load[v]`
  /// counts agents already heading to v (sized world.size()); it is updated.
  void assign(const State& s, std::span<const int> agents, std::vector<int>& load, bool multi_agent_targets,
              double water_per_agent_step, std::vector<AgentPlan>& plans);
  /// Shortest-path searches kept between calls (at most kKeptSearches: each is sized to the world, and a
  /// process of 48 agents, each with its own planner, kept 48 of them per planner, 21 MB on Sakae).
  std::size_t kept_searches() const { return searches_.size(); }
  /// The most searches kept between calls.
  static constexpr std::size_t kKeptSearches = 4;

 private:
  // An agent that got no free target joins its nearest burning building (or stays when none is reachable).
  static void join_nearest(const State& s, int agent, const IncrementalDijkstra& search, int nearest,
                           std::vector<int>& load, std::vector<AgentPlan>& plans);
  const World* world_;
  std::vector<std::unique_ptr<IncrementalDijkstra>> searches_;
};

/// The Greedy baseline.
class GreedyPlanner final : public Planner {
 public:
  /// Pure: the plan depends on the world, the parameters and the state only (a plan memo may serve it).
  bool pure() const override { return true; }
  /// The shared parameters only (multi_agent_targets off: the paper's one agent per target).
  explicit GreedyPlanner(std::shared_ptr<const World> world);

 protected:
  Plan solve(const State& state, const Deadline& deadline) override;

 private:
  GreedyAssigner assigner_;
};

}  // namespace rcrs::planner
