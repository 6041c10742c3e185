#pragma once
/// @file The bridge from one agent's world model to the planner: builds the Rescue-SPATAP state (burning
/// buildings with confidence and water need, brigade positions and water), calls `plan(state, deadline)` of
/// the configured planner and maps the dense indices back to kernel ids. With no refuge or hydrant on the
/// map the team's water is finite: fires are then ranked by building area saved per unit of water needed and
/// only those the team's remaining water can cover are planned for.

#include <spdlog/logger.h>

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "agent/fire_executor.h"
#include "agent/planning_graph.h"
#include "agent/world_model.h"
#include "planner/planner.h"

namespace rcrs::agent {

/// Settings of the team planner.
struct TeamPlannerSettings {
  std::string planner = "spatap_ext";         ///< Registered planner name.
  std::map<std::string, std::string> params;  ///< Planner parameter overrides.
  double water_per_m2 = 12.0;                 ///< Water a young fire needs per m² of total area.
  double water_growth = 0.12;                 ///< Relative extra need per cycle burnt.
  double confidence_min = 0.15;               ///< Fires below this confidence are left out.
  int timesteps = 300;                        ///< Run length (for steps_left).
  double spread_risk_m = 20.0;                ///< Near buildings within this count as area a fire threatens.
};

/// The team's plan as kernel ids.
struct TeamPlan {
  planner::PlannerStatus status = planner::PlannerStatus::kApproximate;  ///< The planner's status.
  std::string message;                                                   ///< The planner's message.
  double plan_ms = 0;                                                    ///< Wall time of plan(), ms.
  std::unordered_map<EntityId, std::vector<EntityId>> targets;           ///< Brigade → ordered buildings.
  int fires = 0;                 ///< Burning buildings given to the planner.
  int fires_left_for_water = 0;  ///< Known fires left out because the finite water cannot cover them.
  /// The brigade's first target, or 0.
  EntityId target_of(EntityId brigade) const;
};

/// Plans for a set of brigades on one agent's world model.
class TeamPlanner {
 public:
  /// A planner over a shared planning graph; throws std::invalid_argument (naming planner or parameter) when
  /// the planner or a parameter is unknown.
  TeamPlanner(std::shared_ptr<const PlanningGraph> graph, TeamPlannerSettings settings, FireRules rules,
              std::shared_ptr<spdlog::logger> logger = nullptr);

  /// Plans for `brigades` (those with a known position) by `deadline`; never throws.
  TeamPlan plan(const WorldModel& world, const std::vector<EntityId>& brigades,
                const planner::Deadline& deadline);

  /// The state the planner would get, and the brigade ids in its agent order (exposed for tests).
  planner::State build_state(const WorldModel& world, const std::vector<EntityId>& brigades,
                             std::vector<EntityId>& order, int& left_for_water) const;
  /// The water a known fire still needs (RCRS units).
  double water_need(const WorldModel& world, const KnownFire& fire) const;

 private:
  std::shared_ptr<const PlanningGraph> graph_;
  TeamPlannerSettings settings_;
  FireRules rules_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<planner::Planner> planner_;
};

}  // namespace rcrs::agent
