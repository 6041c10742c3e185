#pragma once
/// @file A brigade's choice of target for one cycle (architecture.md, "Centre mode"). In centre mode the
/// brigade first runs its own plan (same planner, fresher picture: the station's assignment rests on reports
/// two cycles old) when `own_plan_first` and the cycle's budget allows (between its turns on the own plans'
/// clock, a change of its own is met by a fresh assignment that gives it a fire it knows burning, with
/// `station_between_turns`); the station's newest assignment, while fresh, serves a brigade that plan leaves
/// without fire; with the budget spent the last target is kept while it still burns; otherwise the brigade's
/// own plan decides ("fallback" in centre mode, "decentralised").

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <spdlog/logger.h>

#include "agent/decision_log.h"
#include "agent/plan_key.h"
#include "agent/radio_codec.h"
#include "agent/team_context.h"
#include "agent/team_planner.h"
#include "agent/world_model.h"

namespace rcrs::agent {

/// What the selector needs to know of the team's settings.
struct SelectorSettings {
  bool centre = false;         ///< Follow a station's assignments (centre mode with a station on the map).
  bool own_plan_first = true;  ///< centre.own-plan-first.
  int assignment_timeout = 5;  ///< centre.assignment-timeout: cycles an assignment stays fresh.
  PlanKeySettings keep;        ///< When the last own plan is kept instead of planning again (plan_key.h).
  /// centre.station-between-turns: with own_plan_first and a planning interval above 1, a change that
  /// concerns the brigade itself between its turns is met by the station's fresh assignment when that gives
  /// it a fire it knows burning, instead of an own plan out of turn.
  bool station_between_turns = true;
  /// centre.follow-known: with own_plan_first, a brigade whose own plan leaves it without a fire follows the
  /// station's assignment to a fire it knows burning (true), or only to a fire it does not know burning
  /// (false: its own, fresher plan weighed the fires it knows and left it without one).
  bool follow_known = true;
};

/// One cycle's choice, with what the decision log shows of it.
struct TargetChoice {
  EntityId target = 0;              ///< Building to put out, 0: none (search).
  std::vector<EntityId> searchers;  ///< Brigades the plan or assignment left without fire (not sorted).
  std::string mode;          ///< "own plan (centre)", "assigned", "kept (budget spent)", "fallback", ...
  std::string status = "-";  ///< Planner status, "skipped" when the target was kept, "reused" when the last
                             ///< own plan was kept (nothing that matters changed), "-" no plan.
  double plan_ms = 0;        ///< Planner wall time, ms.
  int fires = 0;             ///< Fires planned for.
  SharedTargets targets;     ///< Brigade → ordered targets of the plan or assignment (null: none).
  std::optional<PlanStep> own_step;  ///< This brigade's entry of the own plan, when it ran and covered it.
  std::string warning;               ///< The planner's message when its input was invalid.
  std::vector<EntityId> held;        ///< Fires the own plan holds this cycle (crew in range too thin), ascending.
  std::string replan;                ///< Why the own plan called the planner rather than keeping the last.
  /// Every fire of `targets`, ascending, without repeats.
  std::vector<EntityId> planned_fires() const;
};

/// Chooses a brigade's target each cycle; keeps the last target for "kept (budget spent)".
class TargetSelector {
 public:
  /// Selects with `planner` (which must outlive it). With the planner's `graph`, the last own plan is kept
  /// while nothing that matters changed (settings.keep); without it every own plan calls the planner.
  TargetSelector(TeamPlanner* planner, SelectorSettings settings,
                 std::shared_ptr<const map::PlanningGraph> graph = nullptr,
                 std::shared_ptr<spdlog::logger> logger = nullptr);

  /// The choice of cycle `world.now()` for `world.self()`, given the newest station assignment heard (if
  /// any) and the process's planning budget.
  TargetChoice select(const WorldModel& world, const std::optional<AssignmentMessage>& heard,
                      CycleBudget& budget);

  /// Cycles in which the brigade planned for itself although in centre mode.
  int fallback_cycles() const { return fallback_cycles_; }
  /// Cycles in which it followed an assignment.
  int assigned_cycles() const { return assigned_cycles_; }
  /// Cycles in which a change of its own between its turns was met by the station's assignment.
  int deferred_cycles() const { return deferred_cycles_; }
  /// Own plans that called the planner.
  int planner_calls() const { return planner_calls_; }
  /// Own plans that kept the last plan (nothing that matters changed).
  int reused_plans() const { return reused_plans_; }
  /// Why the last own plan called the planner instead of keeping the last one ("" none yet / kept).
  const std::string& replan_reason() const { return replan_reason_; }

 private:
  /// The own plan into `c`: the kept one while it fits, else the planner's. With `defer_to`, a change that
  /// concerns the brigade between its turns is met by that assignment instead (true: `c` follows it).
  bool plan_own(const WorldModel& world, CycleBudget& budget, TargetChoice& c,
                const AssignmentMessage* defer_to = nullptr);
  /// What reuse() made of the last own plan.
  enum class Reuse {
    kKept,                   ///< nothing that matters changed: kept (`c` filled)
    kReplan,                 ///< plan again (no plan yet, too old, or changed on the brigade's turn)
    kOwnChangeBetweenTurns,  ///< plan again: a change that concerns the brigade itself, between its turns
  };
  /// Keeps the last own plan when nothing that matters changed since (fills `c`); `key`: the key of now,
  /// taken from `input` (the state of now, which brings a kept plan up to this cycle).
  Reuse reuse(const WorldModel& world, const PlanKey& key, const TeamState& input, TargetChoice& c);
  /// The key of the state the planner would get now (`input`: that state).
  PlanKey key_now(const WorldModel& world, TeamState& input) const;
  /// reuse() on the key of now, when no plan follows (the state is not needed after).
  bool reuse_now(const WorldModel& world, TargetChoice& c);
  /// `p` into `c`; `targets`: p's targets, made from them (null) or the ones made when `p` was first taken.
  void take(const WorldModel& world, const TeamPlan& p, SharedTargets targets, TargetChoice& c) const;
  bool follow(const WorldModel& world, const AssignmentMessage& a, TargetChoice& c);
  bool keep_last(const WorldModel& world, TargetChoice& c) const;
  /// True when `a` gives this brigade a target it knows burning.
  bool assigns_burning(const WorldModel& world, const AssignmentMessage& a) const;

  TeamPlanner* planner_;
  SelectorSettings settings_;
  std::shared_ptr<const map::PlanningGraph> graph_;
  std::shared_ptr<spdlog::logger> log_;
  EntityId last_target_ = 0;
  std::optional<TeamPlan> kept_;                    // the last own plan from the planner
  SharedTargets kept_targets_;                      // its targets as take() made them
  PlanKey kept_key_;                                // its key
  int kept_at_ = -1;                                // its cycle
  std::unordered_map<EntityId, EntityId> kept_first_;  // brigade -> first target in it
  std::string replan_reason_;
  int planner_calls_ = 0;
  int reused_plans_ = 0;
  int fallback_cycles_ = 0;
  int assigned_cycles_ = 0;
  int deferred_cycles_ = 0;
};

}  // namespace rcrs::agent
