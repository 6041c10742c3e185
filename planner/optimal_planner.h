#pragma once
/// @file Optimal: exact finite-horizon value iteration of the full Rescue-SPATAP MMDP (paper Table 1).
///
/// States are joint agent positions (|V|^n) x fire states (2^B, B = flammable buildings); joint actions are
/// every combination of stay / move-to-neighbour; transitions and rewards are exactly Dynamics' (parameters
/// d, p). V is a (2^B x |V|^n) Eigen matrix; a sweep is W = r + gamma V_{k-1}, then U = T_M W per group of
/// positions sharing the same occupied-building mask M (sparse x dense products), then V_k = max over joint
/// actions of the columns of U. The model depends only on the world, the agent count and the parameters, so
/// it is solved once and reused; the value functions of all k <= horizon are kept so any `steps_left` is
/// answered exactly. When the joint state space exceeds `max_joint_states` (or the kept values would exceed
/// `max_memory_mb`), plan() returns kInvalidInput with a message naming the size (and the greedy fallback). A
/// deadline during the sweeps returns kTimeout with the best shorter-horizon policy so far; the next call
/// resumes the sweeps.

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planner/planner.h"

namespace rcrs::planner {

/// The Optimal planner "optimal".
class OptimalPlanner final : public Planner {
 public:
  /// Declares d, p, gamma, horizon, max_joint_states, max_fire_buildings, max_memory_mb.
  explicit OptimalPlanner(std::shared_ptr<const World> world);
  ~OptimalPlanner() override;
  /// The optimal expected discounted reward over `horizon` steps from `state` (solving as needed); NaN with
  /// `error` set when the model is too large or invalid.
  double optimal_value(const State& state, int horizon, std::string* error = nullptr);

 protected:
  Plan solve(const State& state, const Deadline& deadline) override;

 private:
  struct Model;
  /// Builds the model for `agents` agents if needed; empty on success, else the reason.
  std::string prepare(int agents);
  /// Runs sweeps until `k` are done or the deadline passes; returns sweeps available.
  int sweep_to(int k, const Deadline& deadline);
  // The steps of prepare(): flammable buildings as fire bits, the size check, columns grouped by the mask of
  // occupied buildings, fire transitions per group, single-agent moves, rewards per fire state.
  void index_fire_buildings(Model& m) const;
  std::string check_size(const Model& m) const;
  static void group_columns(Model& m);
  std::vector<double> ignition_probabilities(const Model& m) const;
  static void build_transitions(Model& m, const std::vector<double>& q);
  void build_moves(Model& m) const;
  void build_rewards(Model& m) const;
  /// Adds the targets of the policy's roll-out on the most likely fire course (no new ignitions).
  void roll_out_targets(int col, std::uint32_t fire_state, int steps, Plan& plan) const;
  // The solved model (the value functions of every horizon so far), rebuilt when the agent count or a
  // parameter changes; later calls only add sweeps, so no call's result depends on the calls before it.
  std::unique_ptr<Model> model_;
};

}  // namespace rcrs::planner
