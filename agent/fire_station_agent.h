#pragma once
/// @file The fire station (centre mode, architecture.md): merges the brigades' radio reports into its world
/// model, runs the planner for all brigades every cycle and speaks the assignments; its own action is Rest.

#include <memory>

#include "agent/base_agent.h"
#include "agent/team_planner.h"

namespace rcrs::agent {

/// The fire station agent.
class FireStationAgent : public BaseAgent {
 public:
  /// A station on a link.
  FireStationAgent(std::shared_ptr<KernelLink> link, std::shared_ptr<TeamContext> context,
                   std::shared_ptr<spdlog::logger> logger, int request_id);

  /// Assignment messages spoken so far.
  int assignments_sent() const { return assignments_sent_; }
  /// Radio reports merged so far.
  int reports_heard() const { return reports_heard_; }

 protected:
  std::vector<std::int32_t> requested_types() const override;
  void handle_start(const KAConnectOK& ok) override;
  CycleOutput handle_sense(const KASense& sense) override;

 private:
  std::shared_ptr<const MapData> map_;
  std::unique_ptr<TeamPlanner> planner_;
  RadioSetup radio_;
  bool subscribed_ = false;
  bool centre_ = true;
  int assignments_sent_ = 0;
  int reports_heard_ = 0;
};

}  // namespace rcrs::agent
