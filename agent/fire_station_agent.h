#pragma once
/// @file The fire station (centre mode, architecture.md): with the brigades' radio reports already in its
/// world model (the base folds them in), it runs the planner for all brigades every cycle and speaks the
/// assignments, and with `radio.station-relay` the team's newest fires for brigades that missed a report; its
/// own action is Rest. In decentralised mode it only rests and does not listen.

#include <memory>
#include <optional>

#include "agent/base_agent.h"

namespace rcrs::agent {

/// The fire station agent.
class FireStationAgent : public RoleAgent<kStationRole> {
 public:
  using RoleAgent::RoleAgent;

  /// Assignment messages spoken so far.
  int assignments_sent() const { return assignments_sent_; }
  /// Radio reports merged so far.
  int reports_heard() const { return hearing().reports_heard(); }

 protected:
  Message decide() override;
  std::vector<Message> communicate() override;
  bool listens() const override { return centre_mode_asked(); }

 private:
  std::optional<TeamPlan> plan_;  // this cycle's plan for the team, when the station planned
  int assignments_sent_ = 0;
};

}  // namespace rcrs::agent
