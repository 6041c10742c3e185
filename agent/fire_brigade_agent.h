#pragma once
/// @file A fire brigade (architecture.md, "The per-cycle path of one brigade"): merges its sense and the
/// radio reports into its world model, picks its target — from the station's newest assignment in centre
/// mode, else (decentralised, or no assignment for `centre.assignment-timeout` cycles) from the planner run
/// for the whole team on its own model — executes it (extinguish / approach / refill / search), and reports
/// what it sees on radio.

#include <memory>
#include <optional>

#include "agent/base_agent.h"
#include "agent/decision_log.h"
#include "agent/fire_executor.h"
#include "agent/search_planner.h"
#include "agent/team_planner.h"

namespace rcrs::agent {

/// The fire brigade agent.
class FireBrigadeAgent : public BaseAgent {
 public:
  /// A brigade on a link.
  FireBrigadeAgent(std::shared_ptr<KernelLink> link, std::shared_ptr<TeamContext> context,
                   std::shared_ptr<spdlog::logger> logger, int request_id);

  /// True when this brigade follows a station's assignments (centre mode with a station on the map).
  bool centre_mode() const { return centre_; }
  /// Cycles in which the brigade planned for itself although in centre mode.
  int fallback_cycles() const { return fallback_cycles_; }
  /// Cycles in which it followed an assignment.
  int assigned_cycles() const { return assigned_cycles_; }

 protected:
  std::vector<std::int32_t> requested_types() const override;
  void handle_start(const KAConnectOK& ok) override;
  CycleOutput handle_sense(const KASense& sense) override;

 private:
  void hear(const KASense& sense);
  void plan_own(DecisionRecord& rec, EntityId& target, std::vector<EntityId>& searchers);

  std::shared_ptr<const MapData> map_;
  std::unique_ptr<TeamPlanner> planner_;
  std::unique_ptr<FireExecutor> executor_;
  SearchPlanner search_;
  RadioSetup radio_;
  bool centre_ = false;
  bool subscribed_ = false;
  std::optional<AssignmentMessage> assignment_;
  int assignment_heard_at_ = -1;
  EntityId last_target_ = 0;
  int fallback_cycles_ = 0;
  int assigned_cycles_ = 0;
};

}  // namespace rcrs::agent
