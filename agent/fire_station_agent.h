#pragma once
/// @file The fire station (centre mode, architecture.md): with the brigades' radio reports already in its
/// world model (the base folds them in), it plans for all brigades and speaks the assignments every cycle;
/// its own action is Rest. When the brigades run their own plans first (centre.own-plan-first), its plan is
/// kept like theirs (a change waits for the centre clock's turn; team.keep-plan); when they only follow it,
/// it plans every cycle. In decentralised mode it only rests and does not listen.

#include <memory>
#include <optional>

#include "agent/base_agent.h"
#include "agent/target_selector.h"

namespace rcrs::agent {

/// The fire station agent.
class FireStationAgent : public RoleAgent<kStationRole> {
 public:
  using RoleAgent::RoleAgent;

  /// Assignment messages spoken so far.
  int assignments_sent() const { return assignments_sent_; }
  /// Cycles in which it called the planner (the others kept the last plan).
  int plans_made() const { return selector_ ? selector_->planner_calls() : fresh_plans_; }
  /// Radio reports merged so far.
  int reports_heard() const { return hearing().reports_heard(); }

 protected:
  Message decide() override;
  std::vector<Message> communicate() override;
  bool listens() const override { return centre_mode_asked(); }
  void handle_start(const KAConnectOK& ok) override;

 private:
  std::optional<TargetSelector> selector_;  // keeps the plan (own-plan-first centre mode)
  std::optional<TeamPlan> fresh_;           // this cycle's plan when planned without the selector
  const TeamPlan* plan_ = nullptr;          // this cycle's plan for the team (fresh_ or the selector's)
  int assignments_sent_ = 0;
  int fresh_plans_ = 0;
};

}  // namespace rcrs::agent
