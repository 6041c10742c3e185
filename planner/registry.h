#pragma once
/// @file Name -> factory registry of planners, and the names and parameters of the built-in ones.
///
/// Contract: `PlannerRegistry::builtin()` knows "random", "greedy", "sa", "spatap", "spatap_ext", "optimal",
/// and the DCOP allocators "dcop_greedy", "dsa", "max_sum", "binary_max_sum".
/// `create(name, world, overrides)` builds one and applies `name -> value` parameter strings; an unknown
/// planner or parameter, or an out-of-range value, throws std::invalid_argument naming it. New planners
/// register with `add` (see README "how to add a planner").
///
/// Parameters of the built-ins (defaults; "(ours)" = project choice, paper.md):
///  all:         seed (1), multi_agent_targets (false; true for spatap_ext and dcop_*), water_per_agent_step
///               (3000, RCRS fire.extinguish.max-sum): the base's CommonParams
///  sa, spatap:  gamma (0.95), horizon (20); spatap adds tau (0.1)
///  spatap_ext:  k (3), d_c (30 m), gamma (0.95), tau (0.1), horizon (20, used when dynamic_horizon is off),
///               horizon_cap (100), switches clustering, pruning, dynamic_horizon, presence_mass,
///               priority_order (all true), optimal_assignment (true), cluster_share (true),
///               score_discount (0.5)
///  optimal:     d (50 m), p (0.05), gamma (1.0), horizon (20), max_joint_states (1,000,000),
///               max_fire_buildings (16), max_memory_mb (1024)
///  dcop_*:      domain_size (8), travel_discount (0.5), over_penalty (1), under_penalty (0.5); dsa adds
///               variant (1 = B), activation (0.5), iterations (50), run_to_deadline (false); max_sum,
///               binary_max_sum add iterations (50), damping (0.5), run_to_deadline (false)

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planner/planner.h"
#include "planner/world.h"

namespace rcrs::planner {

/// Builds a planner for a world.
using PlannerFactory = std::function<std::unique_ptr<Planner>(std::shared_ptr<const World>)>;

/// Name -> factory.
class PlannerRegistry {
 public:
  /// The registry with the ten built-in planners.
  static const PlannerRegistry& builtin();
  /// Registers a planner (throws std::logic_error on a duplicate name).
  void add(std::string name, std::string description, PlannerFactory factory);
  /// Builds planner `name` and applies the overrides; throws std::invalid_argument naming what is wrong.
  std::unique_ptr<Planner> create(std::string_view name, std::shared_ptr<const World> world,
                                  const std::map<std::string, std::string>& overrides = {}) const;
  /// Registered names, in registration order.
  std::vector<std::string> names() const;
  /// One-line description of a planner (throws when unknown).
  const std::string& description(std::string_view name) const;
  /// True when registered.
  bool contains(std::string_view name) const;

 private:
  struct Entry {
    std::string name;
    std::string description;
    PlannerFactory factory;
  };
  const Entry& entry(std::string_view name) const;
  std::vector<Entry> entries_;
};

/// Shorthand for PlannerRegistry::builtin().create(...).
std::unique_ptr<Planner> make_planner(std::string_view name, std::shared_ptr<const World> world,
                                      const std::map<std::string, std::string>& overrides = {});

}  // namespace rcrs::planner
