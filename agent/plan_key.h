#pragma once
/// @file Incremental planning (issue 11, item 3): what of a team plan's input matters, so that a brigade
/// whose known world has not changed in a way that matters keeps its last team plan instead of planning
/// again. A PlanKey is taken from the Rescue-SPATAP state the team planner would build (so the fires are the
/// ones it would plan for, after the finite-water funding): the brigades planned for and their areas, which
/// of them are refilling, and per planned fire its fieryness, the number of brigades its water need calls for
/// (in powers of two) and its confidence (in half-lives). The last plan is kept while
///  - the brigades are the same and every one is where the plan left it, or has not moved away from its
///    first target (by more than a slack), or is refilling, or had no target;
///  - the planned fires are the same, each in the same bands;
///  - it is younger than a maximum age.
/// The key is a function of the agent's own knowledge only, so brigades that know the same make the same
/// choice (and, the planner being deterministic, hold the same team plan).

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/state.h"
#include "rcrs_map/planning_graph.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

class WorldModel;

/// When a kept plan may still be used.
struct PlanKeySettings {
  bool enabled = true;      ///< team.keep-plan: keep the last plan while nothing that matters changed.
  int max_age = 10;         ///< team.keep-plan-max-age: plan again at least every this many cycles (0: never).
  /// team.keep-plan-interval: a change that does not concern the brigade itself (see `concerns_self`) waits
  /// for the next cycle that is a multiple of this (1: plan again on every change). A clock, not the plan's
  /// age, so brigades that know the same plan again in the same cycles.
  int interval = 1;
  /// This brigade's offset on that clock: it plans on the cycles t with (t + phase) a multiple of `interval`.
  /// 0 for every brigade in decentralised mode (brigades that know the same plan again in the same cycles),
  /// and by default in centre mode; `centre.own-plan-stagger` shifts each brigade by its place in the team.
  int phase = 0;
  double slack_mm = 20000;  ///< team.keep-plan-slack: a brigade may move this much away from its target.
  double max_sum = 1000;    ///< Water one brigade puts on a fire per cycle (fire.extinguish.max-sum).
  double refill_below = 0;  ///< Water below which a brigade goes refilling (refill-low × tank).
};

/// One planned fire as the key sees it.
struct KeyFire {
  EntityId building = 0;  ///< Building id.
  int fieryness = 0;      ///< 1..3.
  int need_band = 0;      ///< Bit width of the number of brigades its water need calls for.
  int weight_band = 0;    ///< Half-lives of its confidence (0: confidence above one half).
  bool operator==(const KeyFire&) const = default;
};

/// What of one team plan's input matters.
struct PlanKey {
  std::vector<EntityId> brigades;   ///< Brigades planned for (the planner's agent order).
  std::vector<EntityId> areas;      ///< Their areas.
  std::vector<bool> refilling;      ///< Their tanks are below the refill level.
  std::vector<KeyFire> fires;       ///< The planned fires, ascending by building.
  /// The key of a planning state (`order`: the brigade ids of its agents, as TeamPlanner::build_state gives).
  static PlanKey of(const planner::State& state, const std::vector<EntityId>& order,
                    const map::PlanningGraph& graph, const WorldModel& world, const PlanKeySettings& settings);
};

/// The planning interval for a team of `brigades`: `configured` when it is 1 or more; 0 (auto) gives 1 for up to
/// 16 brigades and 2 above: in a big team most changes happen far from a brigade that has a fire, and every
/// brigade plans the whole team, so the work of a change grows with the team's size twice over (on Sakae, 48
/// brigades, interval 2 cuts the planner calls from 4,324 to 2,735 in 100 steps). Every agent of the team
/// knows the same number of brigades, so all choose the same interval and plan in the same cycles.
int plan_interval(int configured, std::size_t brigades);

/// The clock of a brigade's own plans in centre mode (centre.own-plan-interval): `configured` when set (≥ 1);
/// else 4 above 16 brigades (measured on Sakae's 48 with the station: 13-15 own plans a cycle instead of 21,
/// the scores no worse), and the team's interval (`plan_interval`) for smaller teams.
int centre_plan_interval(int configured, int team_interval, std::size_t brigades);

/// Why a plan made for `kept` no longer fits the world of `now`, or an empty string when it does.
/// `first_target`: every brigade's first target in the kept plan (0 or absent: none).
std::string plan_change(const PlanKey& kept, const PlanKey& now,
                        const std::unordered_map<EntityId, EntityId>& first_target,
                        const map::PlanningGraph& graph, const PlanKeySettings& settings);

/// True when the change from `kept` to `now` concerns brigade `self` itself, so that it should not wait for
/// the planning interval: its first target is no longer planned for, its tank crossed the refill level, it
/// had no fire and a fire is new, or it is no longer among the brigades.
bool concerns_self(const PlanKey& kept, const PlanKey& now, EntityId self,
                   const std::unordered_map<EntityId, EntityId>& first_target);

}  // namespace rcrs::agent
