#pragma once
/// @file SPATAP-Ext (Aşık & Akın 2016), per decision step, each approximation a switchable parameter:
///  1. `clustering`: burning buildings closer than `d_c` join one task cluster (contracted into one node
///     whose reward is the members' summed weighted area);
///  2. cluster assignment: every agent solves the static-task model over the clustered graph and lists the
///     clusters by priority; agents are matched to clusters (capacity = members' summed target capacity).
///     Score of a task for an agent = reward x `score_discount`^moves (0.5: a near fire also frees the agent
///     sooner), a cluster's reward divided by its capacity (`cluster_share`: one agent earns one slot of
///     it). `optimal_assignment` (default) matches by the largest total score among the matchings placing
///     the most agents (min-cost flow); off: rounds of first choices, higher scores first (former default);
///  3. inside its cluster: `pruning` (shortest-path vertices only), `dynamic_horizon` (BFS until `k` burning
///     vertices; else fixed `horizon`), value iteration with `gamma`, capped by `horizon_cap`;
///  4. `presence_mass`: Boltzmann policies (`tau`) of the other agents of the same level / cluster discount
///     values;
///  5. `priority_order`: a depth-first walk of the value function orders the agent's targets and it walks
///     towards the first one (off: it acts on the value function directly, like SPATAP).
/// Targets inside a cluster are matched the same way. Coordination: two agents never share a target unless
/// `multi_agent_targets` is on and the building's water need calls for more (capacity ceil(need /
/// water_per_agent_step)); beyond the paper. Off by default, tried on the real kernel's Table 2: `cluster_k`
/// (inside a cluster the BFS looks for every fire, up to cluster_k), `target_share` (a fire's score per agent
/// slot) and `spray_range` (a fire within it of the agent's area counts no moves). When all capacity is taken, a spare agent joins its first
/// choice. With clustering off, step 2 is skipped and all agents plan over all burning buildings at once.
/// Model size = all local models' states and sweeps (both levels).

#include <memory>
#include <vector>

#include "planner/planner.h"
#include "planner/static_task_model.h"

namespace rcrs::planner {

/// The SPATAP-Ext planner "spatap_ext".
class SpatapExtPlanner final : public Planner {
 public:
  /// Pure: the plan depends on the world, the parameters and the state only (a plan memo may serve it).
  bool pure() const override { return true; }
  /// Declares the parameters listed in registry.h.
  explicit SpatapExtPlanner(std::shared_ptr<const World> world);

 protected:
  Plan solve(const State& state, const Deadline& deadline) override;

 private:
  struct Config;
  struct AgentModel;
  struct TargetSlots;
  /// The parameters of this call.
  Config read_config() const;
  /// Steps 1-2 (clusters contracted): every agent's cluster (-1: none) into `cluster_of_agent` and the plan.
  bool assign_clusters(const State& state, const std::vector<std::vector<int>>& clusters, const Config& config,
                       const Deadline& deadline, Plan& plan, std::vector<int>& cluster_of_agent);
  /// Steps 3-5 for the `members` of one cluster: local models, target matching, moves.
  bool plan_cluster(const State& state, const std::vector<int>& cluster, const std::vector<int>& members,
                    const Config& config, const Deadline& deadline, TargetSlots& slots, Plan& plan);
  /// Local models, presence mass and ranked tasks of `agents` over `reward` (one level); false on deadline.
  bool solve_level(const State& state, const std::vector<int>& agents, const std::vector<double>& reward,
                   const Config& config, const Deadline& deadline, std::vector<AgentModel>& out,
                   ModelSize& size);
  /// Step 3: every agent's local model and its values without presence mass (`solved` false: the model alone,
  /// no values, no occupancy).
  bool build_models(const State& state, const std::vector<int>& agents, const std::vector<double>& reward,
                    const Config& config, const Deadline& deadline, std::vector<AgentModel>& out,
                    ModelSize& size, bool solved = true);
  /// Step 4: the others' presence mass discounts every agent's values (with `only`, the values of the
  /// agents it marks; the field is every agent's).
  bool apply_presence_mass(const Config& config, const Deadline& deadline, std::vector<AgentModel>& models,
                           ModelSize& size, const std::vector<char>* only = nullptr);
  /// Step 5: the agent's tasks in priority order (or by value) with their coordination scores.
  void rank_tasks(const Config& config, AgentModel& model) const;
  /// The tasks of `order` (local indices) the agent can reach (`hops`: hop_distances of the model), with their
  /// coordination scores: reward x score_discount^moves, no moves for a fire within spray_range.
  std::vector<std::pair<int, double>> scored(const Config& config, const LocalModel& model,
                                             const std::vector<int>& hops, const std::vector<int>& order) const;
  /// The target list and first move of an agent matched to `target`.
  static void act_on_target(const AgentModel& model, int target, const Config& config, AgentPlan& out);
  /// An agent whose cluster lies beyond its horizon heads for the cluster's nearest member.
  void head_for_cluster(int from, const std::vector<int>& cluster, AgentPlan& out) const;

  // Scratch reused between calls; no call's result depends on what the previous one left in them.
  NodeGraph graph_;  // contracted only inside assign_clusters
  LocalModelScratch scratch_;
  PresenceField field_;
};

/// Matches agents to tasks: round r gives every unassigned agent its r-th listed task if it has capacity
/// left, higher scores first; agents left over join their first choice. lists[i] = (task, score) in priority
/// order. Returns the task per agent (-1 for an empty list); `load` (per task id) is updated.
std::vector<int> coordinate_targets(const std::vector<std::vector<std::pair<int, double>>>& lists,
                                    const std::vector<int>& capacity, std::vector<int>& load);

/// Matches agents to tasks with the largest total score among the matchings that place the most agents
/// (min-cost flow over agent -> listed task arcs, task capacity minus `load`); agents left over join their
/// first choice (with `spares_open`, they are left -1 and `load` counts only the placed ones). Same inputs and
/// outputs as coordinate_targets.
std::vector<int> assign_targets(const std::vector<std::vector<std::pair<int, double>>>& lists,
                                const std::vector<int>& capacity, std::vector<int>& load,
                                bool spares_open = false);

}  // namespace rcrs::planner
