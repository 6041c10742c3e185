#pragma once
/// @file Execution of one brigade's decision (rcrs-protocol.md §10): extinguish a target in range with
/// water = min(max-sum, tank) when that is > 0 (building targets only, distance from the brigade's own X,Y to
/// the building's centroid ≤ max-distance, §10.1); otherwise move along passable areas to the nearest area
/// from which the target is in range; refill at the nearest refuge or hydrant when the tank is low and rest
/// there until it is full enough (§10.3); search when there is nothing to do.

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "agent/area_router.h"
#include "agent/world_model.h"
#include "planner/parameters.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// The fire rules of the kernel config (§9), with the test map's values as defaults.
struct FireRules {
  int max_sum = planner::kRcrsWaterPerAgentStep;  ///< fire.extinguish.max-sum: water per brigade per step.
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
  double blocked_cover = 0.5;      ///< A road this much covered by known blockades is avoided (cost × 50).
  int block_memory = 20;           ///< Cycles an area that stopped a move stays out of the routes.
  int trapped_after = 3;           ///< Moves in a row without progress after which the brigade stays put.
  int trapped_cycles = 8;          ///< Cycles it then only sprays in range before trying to move again.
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
  /// `planned` are the fires the team's plan covers: when the target is out of range, a planned fire within
  /// range is sprayed first (every fire in range when `planned` is empty), as a brigade that walks past a
  /// fire it could put out loses the step it walks. With finite water (no refuge or hydrant) only a planned
  /// fire is: an empty plan left the known fires out on purpose (beyond saving, or not worth the water).
  /// `held` are fires the plan holds this cycle (their crew in range is too thin to beat their growth): a
  /// brigade in range of a held target waits for the others.
  FireAction act(const WorldModel& world, EntityId target, EntityId search_goal,
                 const std::vector<EntityId>& planned = {}, const std::vector<EntityId>& held = {});
  /// True while the brigade is on its way to, or resting at, a water source.
  bool refilling() const { return refilling_; }
  /// Moves in a row that made no progress (blockades, §traffic3 gives no error).
  int stuck_moves() const { return stuck_; }
  /// Areas currently kept out of the routes because a move into them made no progress.
  std::size_t blocked_areas(int now) const;
  /// The rules in force.
  const FireRules& rules() const { return rules_; }

 private:
  /// Where the brigade stands this cycle and what it carries.
  struct Here {
    EntityId pos = 0;
    std::pair<std::int64_t, std::int64_t> xy{0, 0};
    int now = 0;
    int water = 0;
    int shot = 0;  // water for one extinguish: min(max-sum, tank)
    bool trapped = false;
    bool finite = false;  // no refuge or hydrant: water is spent on planned fires only
    AreaPenalty avoid;
  };
  void update_refill(const WorldModel& world, int water);
  std::optional<FireAction> refill(const WorldModel& world, const Here& h);
  std::optional<FireAction> approach(const WorldModel& world, const Here& h, EntityId target,
                                     const std::vector<EntityId>& planned);
  std::optional<FireAction> search(const WorldModel& world, const Here& h, EntityId goal);
  FireAction moving(const AreaPath& path, const char* why, int now);
  FireAction move_along(const AreaPath& path, const char* why);
  void note_progress(EntityId pos, std::pair<std::int64_t, std::int64_t> xy, int now);
  double penalty(const WorldModel& world, EntityId area) const;
  /// The cheapest fire in spray range seen fresh: among `only` when given (an empty list: none), never one of
  /// `held`.
  EntityId fire_in_range(const WorldModel& world, std::pair<std::int64_t, std::int64_t> xy,
                         const std::vector<EntityId>* only = nullptr,
                         const std::vector<EntityId>* held = nullptr) const;

  const AreaRouter* router_;
  FireRules rules_;
  ExecutorSettings settings_;
  bool refilling_ = false;
  std::vector<EntityId> last_path_;              // the last move's path (empty: the last action was no move)
  std::pair<std::int64_t, std::int64_t> last_xy_{0, 0};
  int last_move_at_ = -1;
  int stuck_ = 0;
  int trapped_until_ = -1;
  std::unordered_map<EntityId, int> blocked_until_;  // area -> last cycle it is avoided
};

}  // namespace rcrs::agent
