#pragma once
/// @file Execution of one brigade's decision (rcrs-protocol.md §10): extinguish a target in range with
/// water = min(max-sum, tank) when that is > 0 (building targets only, distance from the brigade's own X,Y to
/// the building's centroid ≤ max-distance, §10.1); otherwise move along passable areas to the nearest area
/// from which the target is in range; refill at the nearest refuge or hydrant when the tank is low and rest
/// there until it is full enough (§10.3); search when there is nothing to do.

#include <cstdint>
#include <string>
#include <vector>

#include "agent/area_router.h"
#include "agent/world_model.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// The fire rules of the kernel config (§9), with the test map's values as defaults.
struct FireRules {
  int max_sum = 3000;        ///< fire.extinguish.max-sum: water per brigade per step.
  int max_distance = 50000;  ///< fire.extinguish.max-distance, mm.
  int tank_max = 15000;      ///< fire.tank.maximum.
};

/// One action command, before it is stamped and sent.
struct FireAction {
  /// The action kinds a brigade uses.
  enum class Kind { kRest, kMove, kExtinguish };
  Kind kind = Kind::kRest;     ///< What to do.
  std::vector<EntityId> path;  ///< kMove: area ids from the current area.
  EntityId target = 0;         ///< kExtinguish: the building.
  int water = 0;               ///< kExtinguish: water, 0 < water ≤ min(max-sum, tank).
  std::string why;             ///< Short reason for the decision log ("extinguish", "approach", "refill").
};

/// Settings of execution.
struct ExecutorSettings {
  double refill_low = 0.25;        ///< Start refilling below this share of the tank.
  double refill_full = 0.95;       ///< Refill until this share.
  double range_margin = 0.9;       ///< Approach to this share of max-distance.
  double search_range_mm = 18000;  ///< Approach a search goal this close (inside line of sight).
};

/// True when a brigade at (x, y) may extinguish building b (§10.1: integer-exact distance to the centroid).
bool in_extinguish_range(const WorldModel& world, std::pair<std::int64_t, std::int64_t> from,
                         EntityId building, int max_distance);

/// Turns a target (or a search goal) into one action, and keeps the refill state between cycles.
class FireExecutor {
 public:
  /// An executor over a router (which must outlive it).
  FireExecutor(const AreaRouter* router, FireRules rules, ExecutorSettings settings);

  /// The action of this cycle for the agent `world.self()`: `target` is a building to put out (0 = none),
  /// `search_goal` a building to go and look at when there is no target (0 = none).
  FireAction act(const WorldModel& world, EntityId target, EntityId search_goal);
  /// True while the brigade is on its way to, or resting at, a water source.
  bool refilling() const { return refilling_; }
  /// The rules in force.
  const FireRules& rules() const { return rules_; }

 private:
  FireAction move_along(const AreaPath& path, const char* why) const;

  const AreaRouter* router_;
  FireRules rules_;
  ExecutorSettings settings_;
  bool refilling_ = false;
};

}  // namespace rcrs::agent
