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
#include <memory>
#include <string>
#include <vector>

#include "planner/planner.h"

namespace rcrs::planner {

/// The Optimal planner "optimal".
class OptimalPlanner final : public Planner {
 public:
  /// Declares d, p, gamma, horizon, max_joint_states, max_fire_buildings, max_memory_mb, seed.
  explicit OptimalPlanner(std::shared_ptr<const World> world);
  ~OptimalPlanner() override;
  std::string_view name() const override { return "optimal"; }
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
  std::unique_ptr<Model> model_;
};

}  // namespace rcrs::planner
