#pragma once
/// @file The fire-brigade allocation as a DCOP (after RMASBench, Kleiner et al. 2013), shared by the four
/// DCOP allocators (`dcop_greedy`, `dsa`, `max_sum`, `binary_max_sum`).
///
/// Variables: one per brigade, x_i = the fire it attacks, from a bounded domain D_i (its `domain_size` most
/// valuable fires among the 2 x domain_size nearest by path length). Objective (maximised):
///   G(x) = sum_i u_i(x_i) + sum_f F_f(n_f(x)),
///   u_i(f) = w_f * travel_discount^hops(i, f),  w_f = confidence_f * area_f / total building area,
///   F_f(n) = -over_penalty * v_f * max(0, n - c_f) - under_penalty * v_f * (c_f - n) [0 < n < c_f],
/// where hops(i, f) is the number of moves along i's shortest path (by length) to f, v_f = max_i u_i(f) the
/// best utility a brigade can earn on f (so the penalties are in the utilities' units: a brigade beyond c_f
/// never gains with over_penalty >= 1, the nearest brigade still gains alone with under_penalty < 1), n_f the
/// brigades on f and c_f the brigades f's water need calls for (`target_capacity`: 1, or
/// ceil(need / water_per_agent_step) with `multi_agent_targets`). F_f depends on the count only (a cardinality potential): over-assigning
/// wastes brigades, under-assigning a big fire wastes the water of the few sent there. An untouched fire
/// costs nothing beyond the utility it does not earn. The model uses dense "model agents" (brigades with a
/// non-empty domain) and "fires" (burning buildings that appear in some domain).

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "planner/planner.h"
#include "planner/shortest_paths.h"

namespace rcrs::planner {

/// Model parameters, read from the planner's parameters at every plan().
struct DcopOptions {
  int domain_size = 8;                 ///< K: fires per brigade's domain.
  double travel_discount = 0.5;        ///< Utility factor per move on the way to the fire.
  double over_penalty = 1.0;           ///< Per brigade beyond c_f, times v_f.
  double under_penalty = 0.5;          ///< Per missing brigade below c_f (when n_f > 0), times v_f.
  bool multi_agent_targets = true;     ///< c_f from the water need (false: 1 per fire).
  double water_per_agent_step = kRcrsWaterPerAgentStep;  ///< Water one brigade delivers per step.
};

/// One value of a brigade's domain.
struct DcopCandidate {
  int fire = -1;        ///< Fire index into DcopModel::fire_vertex.
  double utility = 0;   ///< u_i(f).
  int first_step = -1;  ///< The brigade's next vertex on its shortest path to f.
};

/// The DCOP: fires, their cardinality potentials, and the brigades' domains.
struct DcopModel {
  std::vector<int> fire_vertex;                    ///< Per fire, its building vertex.
  std::vector<double> value;                       ///< Per fire, v_f (the penalties' scale).
  std::vector<int> capacity;                       ///< Per fire, c_f >= 1.
  double over_penalty = 1.0;                       ///< See the file comment.
  double under_penalty = 0.5;                      ///< See the file comment.
  std::vector<int> agent;                          ///< Per model agent, its index in the State.
  std::vector<std::vector<DcopCandidate>> domain;  ///< Per model agent, non-empty, best utility first.
  /// Per fire, the (model agent, slot) pairs whose domain holds it; filled by index().
  std::vector<std::vector<std::pair<int, int>>> members;

  /// Number of model agents.
  int agent_count() const { return static_cast<int>(domain.size()); }
  /// Number of fires.
  int fire_count() const { return static_cast<int>(fire_vertex.size()); }
  /// Builds `members` from the domains (call after filling a model by hand).
  void index();
  /// F_f(n).
  double fire_term(int f, int n) const;
  /// Brigades per fire under an assignment (slot per model agent).
  std::vector<int> counts(const std::vector<int>& slots) const;
  /// G(x) for an assignment (slot per model agent).
  double evaluate(const std::vector<int>& slots) const;
  /// Change of G when agent a moves from its slot to `to`, given the counts of the current assignment.
  double move_gain(int a, int from, int to, const std::vector<int>& counts) const;
  /// Agent a's best slot other than `from` given the others (counts include a at `from`) and its gain
  /// (ties: lowest slot); (-1, -inf) when the domain has one value.
  std::pair<int, double> best_alternative(int a, int from, const std::vector<int>& counts) const;
};

/// Builds the model for a state. Agents whose domain search did not run before the deadline are left out
/// and flagged in `searched` (0); agents searched without any reachable fire are left out with searched 1.
class DcopModelBuilder {
 public:
  /// Binds to a world (it must outlive this object).
  explicit DcopModelBuilder(const World& world);
  /// Builds the model; `searched` gets one flag per state agent.
  DcopModel build(const State& state, const DcopOptions& options, const Deadline& deadline,
                  std::vector<std::uint8_t>& searched);

 private:
  struct Found {
    int vertex;
    double utility;
    double distance;
    int first_step;
  };
  // The agent's domain: its domain_size best fires of the 2 x domain_size nearest, best first.
  void search(const State& state, int agent, const DcopOptions& options, std::vector<Found>& found);
  const World* world_;
  IncrementalDijkstra search_;
  std::vector<int> fire_of_vertex_;  // -1 between calls
};

/// What an allocator returns: a slot per model agent and how it got there.
struct DcopResult {
  std::vector<int> slots;  ///< Best assignment found (slot per model agent).
  double value = 0;        ///< G(slots).
  int iterations = 0;      ///< Iterations run.
  bool finished = true;    ///< False when the deadline cut the iterations short.
  /// Keeps `candidate` when its value `g` beats the best so far (the anytime rule of every DCOP solver).
  void offer(const std::vector<int>& candidate, double g) {
    if (g > value + 1e-15) {
      value = g;
      slots = candidate;
    }
  }
};

/// RMASBench's greedy DCOP baseline: agents in index order each take the value of best marginal gain given
/// the choices before them.
DcopResult dcop_greedy_assignment(const DcopModel& model);

/// Message of a cardinality factor F(n), n = number of its binary variables set to 1, to each variable:
/// out[i] = max over the others of [F(n | x_i = 1) + sum_j in_j x_j] - max [F(n | x_i = 0) + ...], where
/// in[j] = incoming message difference (value of x_j = 1 minus x_j = 0). `factor[n]` for n = 0..size.
/// Sorting once: O(n log n) per factor (Tarlow et al. 2010; Pujol-Gonzalez et al. 2015).
std::vector<double> cardinality_messages(const std::vector<double>& in, const std::vector<double>& factor);

/// The same messages by sorting the others for every variable: O(n^2 log n), for the standard Max-Sum.
std::vector<double> cardinality_messages_naive(const std::vector<double>& in,
                                               const std::vector<double>& factor);

/// F_f(0..n) for fire f, n = members of f.
std::vector<double> fire_factor_table(const DcopModel& model, int f);

/// Small seeded perturbations of the utilities (ties broken the same way for a seed): scale 1e-9 x max.
std::vector<std::vector<double>> perturbed_utilities(const DcopModel& model, std::uint64_t seed);

/// Base of the four DCOP planners: shared parameters, model building, plan output. Subclasses implement
/// allocate(); the best assignment is turned into targets and one move along the shortest path.
class DcopPlanner : public Planner {
 public:
  /// Pure: the plan depends on the world, the parameters and the state only (a plan memo may serve it).
  bool pure() const override { return true; }
  /// The DCOP planner `name`; declares domain_size, travel_discount, over_penalty, under_penalty
  /// (multi_agent_targets on by default).
  DcopPlanner(std::string name, std::shared_ptr<const World> world);

 protected:
  /// Builds the model, calls allocate() and turns its assignment into targets and moves.
  Plan solve(const State& state, const Deadline& deadline) final;
  /// Solves the model built from `state` within the deadline (anytime: the best assignment so far).
  virtual DcopResult allocate(const DcopModel& model, const State& state, const Deadline& deadline) = 0;

 private:
  DcopModelBuilder builder_;
};

/// "dcop_greedy": RMASBench's greedy baseline over the DCOP model.
class DcopGreedyPlanner final : public DcopPlanner {
 public:
  /// Declares the shared DCOP parameters only.
  explicit DcopGreedyPlanner(std::shared_ptr<const World> world)
      : DcopPlanner("dcop_greedy", std::move(world)) {}

 protected:
  DcopResult allocate(const DcopModel& model, const State& state, const Deadline& deadline) override;
};

}  // namespace rcrs::planner
