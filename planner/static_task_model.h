#pragma once
/// @file The single-agent, static-task, deterministic-move model of SPATAP / SPATAP-Ext, step by step.
///
/// Each step is a separate function so planners switch them on and off (paper.md, SPATAP-Ext 1-5):
///  - NodeGraph: the area graph, optionally with task clusters contracted into single nodes (step 1/2);
///  - build_local_model: breadth-first search from the agent, to a fixed depth or until `k` task nodes are
///    found (dynamic horizon), then optional shortest-path pruning (step 3);
///  - solve_static_tasks: h sweeps of V(s) = max_{s' in N(s) u {s}} R(s') + gamma c_t(s') V(s') from V = 0,
///    where c_t(s') = clip(1 - f pm_t(s'), 0, 1) is the presence-mass factor (1 without presence mass)
///    (steps 3/4);
///  - boltzmann_occupancy + PresenceField: the other agents' presence mass (step 4);
///  - priority_order: depth-first walk of the value function from the agent (step 5).
/// Rewards are per node: R(s') > 0 only on task nodes (burning buildings or clusters), the node's (weighted)
/// area over the world's total building area. Node ids: world vertices keep their index; cluster c is
/// world.size() + c.

#include <Eigen/Dense>
#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "planner/world.h"

namespace rcrs::planner {

/// The area graph seen by a planner, with optional contraction of task clusters.
class NodeGraph {
 public:
  /// Binds to a world (it must outlive this object); no clusters.
  explicit NodeGraph(const World& world);
  /// Contracts each cluster (list of building vertices) into one node; an empty list removes all contraction.
  void set_clusters(const std::vector<std::vector<int>>& clusters);
  /// Number of node ids (world.size() + clusters).
  int node_count() const { return world_->size() + static_cast<int>(cluster_adjacency_.size()); }
  /// The node a world vertex belongs to.
  int node_of(int vertex) const { return node_of_[static_cast<std::size_t>(vertex)]; }
  /// True when `node` is a contracted cluster.
  bool is_cluster(int node) const { return node >= world_->size(); }
  /// Neighbours of a node (cluster members' neighbours merged, shortest edge kept; may repeat for a vertex
  /// node next to two members of one cluster).
  template <typename F>
  void for_each_neighbour(int node, F&& f) const {
    if (is_cluster(node)) {
      for (const Neighbour& n : cluster_adjacency_[static_cast<std::size_t>(node - world_->size())]) {
        f(n.vertex, n.length_mm);
      }
      return;
    }
    for (const Neighbour& n : world_->neighbours(node)) {
      f(node_of(n.vertex), n.length_mm);
    }
  }
  /// The world.
  const World& world() const { return *world_; }
  /// The contraction as a flat list (per cluster: its size, then its members); empty without clusters.
  const std::vector<int>& contraction() const { return contraction_; }

 private:
  const World* world_;
  std::vector<int> node_of_;
  std::vector<int> contraction_;
  std::vector<int> contracted_;  // vertices currently mapped to a cluster
  std::vector<std::vector<Neighbour>> cluster_adjacency_;
};

/// Which approximations build_local_model applies.
struct LocalModelOptions {
  bool dynamic_horizon = true;  ///< BFS until k task nodes (true) or to depth `horizon` (false).
  int k = 3;                    ///< Task nodes to find (paper: k = 3).
  int horizon = 20;             ///< Fixed horizon when dynamic_horizon is off.
  int horizon_cap = 100;        ///< Upper bound on any horizon.
  bool pruning = true;          ///< Keep only vertices on shortest paths agent->tasks and task->task.
  int total_tasks = -1;  ///< Task nodes in the whole graph if known (-1): the BFS stops once all are found.
};

/// Neighbour lists of a local model in one flat array (compressed rows): copying a model copies two vectors,
/// not one per state.
class LocalAdjacency {
 public:
  using Edge = std::pair<int, double>;  ///< Local neighbour and edge length, mm.
  /// Neighbours of local state `i`.
  std::span<const Edge> operator[](std::size_t i) const {
    return {edges_.data() + start_[i], edges_.data() + start_[i + 1]};
  }
  /// Number of states.
  std::size_t size() const { return start_.size() - 1; }
  /// Edges of all states.
  std::size_t edge_count() const { return edges_.size(); }
  /// Starts the next state's list (states are filled in order 0, 1, ...).
  void open_row() { start_.push_back(start_.back()); }
  /// Adds `w` to the open state's list, or shortens the edge when `w` is there already.
  void add_or_shorten(int w, double length_mm) {
    const auto first = edges_.begin() + start_[start_.size() - 2];
    const auto it = std::find_if(first, edges_.end(), [w](const Edge& e) { return e.first == w; });
    if (it == edges_.end()) {
      add(w, length_mm);
    } else {
      it->second = std::min(it->second, length_mm);
    }
  }
  /// Adds `w` to the open state's list.
  void add(int w, double length_mm) {
    edges_.emplace_back(w, length_mm);
    ++start_.back();
  }
  /// Reserves room for `states` states and `edges` edges.
  void reserve(std::size_t states, std::size_t edges) {
    start_.reserve(states + 1);
    edges_.reserve(edges);
  }
  bool operator==(const LocalAdjacency&) const = default;

 private:
  std::vector<std::size_t> start_{0};
  std::vector<Edge> edges_;
};

/// A small single-agent model in local indices 0..size()-1.
struct LocalModel {
  std::vector<int> node;  ///< Local -> node id.
  LocalAdjacency adj;     ///< Local neighbours (no self) with edge length, mm.
  Eigen::VectorXd reward;                                ///< R per local state.
  std::vector<int> tasks;                                ///< Local indices of task nodes.
  int start = 0;                                         ///< Local index of the agent.
  int horizon = 0;                                       ///< Sweeps to run.
  /// hop_distances of the model, kept by build_local_model (empty when not known, e.g. a model made by hand);
  /// read them through hops_of().
  std::vector<int> hops;
  /// Number of states.
  int size() const { return static_cast<int>(node.size()); }
};

/// Reusable scratch for build_local_model (dense node -> local map, all -1 between calls).
struct LocalModelScratch {
  std::vector<int> local_of;  ///< Per node, local index or -1.
};

/// Builds the agent's local model. `task_reward[node]` > 0 marks task nodes (size node_count()).
LocalModel build_local_model(const NodeGraph& graph, int start_node, std::span<const double> task_reward,
                             const LocalModelOptions& options, LocalModelScratch& scratch);

/// Value functions of all sweeps: column k is V_k (k = 0..horizon).
struct StaticTaskValues {
  Eigen::MatrixXd v;  ///< size() x (horizon + 1).
  int horizon = 0;    ///< Sweeps run.
};

/// Runs `model.horizon` sweeps. `presence_factor` (optional, size() x (horizon+1)): column t is c_t, the
/// factor on V at states reached at time t (t = 1..horizon; column 0 unused); nullptr means 1 everywhere.
StaticTaskValues solve_static_tasks(const LocalModel& model, double gamma,
                                    const Eigen::MatrixXd* presence_factor);

/// W_k = R + gamma c_t V_{k-1} (t = horizon - k + 1): the value of moving into each state with k steps to go.
Eigen::VectorXd move_values(const LocalModel& model, const StaticTaskValues& values, int k, double gamma,
                            const Eigen::MatrixXd* presence_factor);
/// move_values into `out` (its storage reused: the value iteration's sweeps share one buffer).
void move_values_into(const LocalModel& model, const StaticTaskValues& values, int k, double gamma,
                      const Eigen::MatrixXd* presence_factor, Eigen::VectorXd& out);

/// Occupancy of the agent under its Boltzmann policy pi(a|s) ~ exp(Q(s,a)/tau_s), tau_s = tau * (max Q - min
/// Q) at s (uniform when all equal): column t = Pr(agent at s at time t), t = 0..horizon.
Eigen::MatrixXd boltzmann_occupancy(const LocalModel& model, const StaticTaskValues& values, double gamma,
                                    double tau);

/// Sum of agents' occupancies per node and time (times beyond an agent's horizon hold its last column).
class PresenceField {
 public:
  /// Clears and sizes for node ids < node_count and times 0..max_time.
  void reset(int node_count, int max_time);
  /// Adds an agent's occupancy (its local model and matrix).
  void add(const LocalModel& model, const Eigen::MatrixXd& occupancy);
  /// Total presence at a node at time t.
  double get(int node, int t) const;
  /// A node's presence at times 0..max_time(), or nullptr when no agent reaches it (0 everywhere).
  const double* row(int node) const;
  /// The maximum time stored.
  int max_time() const { return max_time_; }

 private:
  int max_time_ = 0;
  std::vector<int> slot_of_;
  std::vector<int> touched_;
  std::vector<double> data_;
};

/// The presence-mass factor matrix for an agent: c_t(s) = clip(1 - f (field(s,t) - own(s,t)), 0, 1).
Eigen::MatrixXd presence_factor(const LocalModel& model, const Eigen::MatrixXd& own_occupancy,
                                const PresenceField& field, double f);

/// f_i of paper eq. (3): largest reward / largest value (0 when the value is 0).
double presence_scale(const LocalModel& model, const StaticTaskValues& values);

/// Depth-first walk from the start, children in decreasing `key` order; returns local task indices in the
/// order they are discovered (the start first when it is a task).
std::vector<int> priority_order(const LocalModel& model, const Eigen::VectorXd& key);

/// Hop distances from the start inside the model (-1 when unreachable).
std::vector<int> hop_distances(const LocalModel& model);
/// The model's kept hops when it has them (build_local_model's models), else hop_distances into `scratch`.
const std::vector<int>& hops_of(const LocalModel& model, std::vector<int>& scratch);

/// The first step (local index) from the start towards local `target` along a shortest (edge-length) path
/// inside the model; the start itself when start == target; -1 when unreachable. Ties: higher `key`, then
/// lower index.
int first_step_towards(const LocalModel& model, int target, const Eigen::VectorXd& key);

}  // namespace rcrs::planner
