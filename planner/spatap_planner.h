#pragma once
/// @file SA and SPATAP baselines (paper Table 1).
///
/// SA ("sa"): every agent solves the static-task model over the whole graph within `horizon` hops, as if
/// alone, and acts on its value function; agents on the same vertex do not pick the same best move. SPATAP
/// ("spatap", Claes et al. 2015): SA plus presence mass (Boltzmann policies of the others discount the value
/// of the states they will occupy), same coordination. Both report the ball sizes and sweeps solved. An agent
/// with no task inside its horizon gets the greedy fallback.

#include <memory>
#include <vector>

#include "planner/planner.h"
#include "planner/static_task_model.h"

namespace rcrs::planner {

/// Shared implementation of SA and SPATAP.
class ValueFunctionPlanner : public Planner {
 public:
  /// Pure: the plan depends on the world, the parameters and the state only (a plan memo may serve it).
  bool pure() const override { return true; }
  /// `presence_mass` selects SPATAP (true) or SA (false).
  ValueFunctionPlanner(std::string name, std::shared_ptr<const World> world, bool presence_mass);

 protected:
  Plan solve(const State& state, const Deadline& deadline) override;

 private:
  struct Models;
  /// Every agent's model and values without presence mass, until the deadline; returns how many.
  int build_models(const State& state, const std::vector<double>& reward, const Deadline& deadline, Models& m,
                   ModelSize& size);
  /// SPATAP: the others' presence mass discounts the values; returns the agents planned in time.
  int apply_presence_mass(const Deadline& deadline, Models& m, ModelSize& size);
  /// The first `solved` agents act on their value functions.
  static void act_on_values(const State& state, const Models& m, int solved, Plan& plan);

  bool presence_mass_;
  NodeGraph graph_;
  LocalModelScratch scratch_;
  PresenceField field_;
};

/// The single-agent baseline "sa".
class SingleAgentPlanner final : public ValueFunctionPlanner {
 public:
  /// Declares gamma and horizon (besides the shared parameters).
  explicit SingleAgentPlanner(std::shared_ptr<const World> world)
      : ValueFunctionPlanner("sa", std::move(world), false) {}
};

/// The SPATAP baseline "spatap" (single agent + presence mass + static tasks, fixed horizon).
class SpatapPlanner final : public ValueFunctionPlanner {
 public:
  /// Declares gamma, horizon and tau (besides the shared parameters).
  explicit SpatapPlanner(std::shared_ptr<const World> world)
      : ValueFunctionPlanner("spatap", std::move(world), true) {}
};

/// Reward of putting out building v in the static-task models: weighted area / total area (tiny when area 0).
double task_reward(const World& world, const State& state, int v);

}  // namespace rcrs::planner
