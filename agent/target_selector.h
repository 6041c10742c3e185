#pragma once
/// @file A brigade's choice of target for one cycle (architecture.md, "Centre mode"). In centre mode the
/// brigade first runs its own plan (same planner, fresher picture: the station's assignment rests on reports
/// two cycles old) when `own_plan_first` and the cycle's budget allows; the station's newest assignment,
/// while fresh, serves a brigade that plan leaves without fire; with the budget spent the last target is kept
/// while it still burns; otherwise the brigade's own plan decides ("fallback" in centre mode,
/// "decentralised").

#include <map>
#include <optional>
#include <string>
#include <vector>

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
};

/// One cycle's choice, with what the decision log shows of it.
struct TargetChoice {
  EntityId target = 0;              ///< Building to put out, 0: none (search).
  std::vector<EntityId> searchers;  ///< Brigades the plan or assignment left without fire (not sorted).
  std::string mode;          ///< "own plan (centre)", "assigned", "kept (budget spent)", "fallback", ...
  std::string status = "-";  ///< Planner status, "skipped" when the target was kept, "-" no plan.
  double plan_ms = 0;        ///< Planner wall time, ms.
  int fires = 0;             ///< Fires planned for.
  std::map<EntityId, std::vector<EntityId>>
      targets;                       ///< Brigade → ordered targets of the plan or assignment.
  std::optional<PlanStep> own_step;  ///< This brigade's entry of the own plan, when it ran and covered it.
  std::string warning;               ///< The planner's message when its input was invalid.
  std::vector<EntityId> held;        ///< Fires the own plan holds this cycle (crew in range too thin), ascending.
  /// Every fire of `targets`, ascending, without repeats.
  std::vector<EntityId> planned_fires() const;
};

/// Chooses a brigade's target each cycle; keeps the last target for "kept (budget spent)".
class TargetSelector {
 public:
  /// Selects with `planner` (which must outlive it).
  TargetSelector(TeamPlanner* planner, SelectorSettings settings) : planner_(planner), settings_(settings) {}

  /// The choice of cycle `world.now()` for `world.self()`, given the newest station assignment heard (if
  /// any) and the process's planning budget.
  TargetChoice select(const WorldModel& world, const std::optional<AssignmentMessage>& heard,
                      CycleBudget& budget);

  /// Cycles in which the brigade planned for itself although in centre mode.
  int fallback_cycles() const { return fallback_cycles_; }
  /// Cycles in which it followed an assignment.
  int assigned_cycles() const { return assigned_cycles_; }

 private:
  void plan_own(const WorldModel& world, CycleBudget& budget, TargetChoice& c);
  bool follow(const WorldModel& world, const AssignmentMessage& a, TargetChoice& c);
  bool keep_last(const WorldModel& world, TargetChoice& c) const;

  TeamPlanner* planner_;
  SelectorSettings settings_;
  EntityId last_target_ = 0;
  int fallback_cycles_ = 0;
  int assigned_cycles_ = 0;
};

}  // namespace rcrs::agent
