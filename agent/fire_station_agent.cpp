#include "agent/fire_station_agent.h"

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

Message FireStationAgent::decide() {
  DecisionRecord& rec = record();
  rec.action = "rest";
  plan_.reset();
  if (!centre_mode_asked()) {
    rec.mode = "idle (decentralised)";  // brigades plan for themselves: the station only rests
    return AKRest{};
  }
  rec.mode = "centre";
  if (radio().channel == 0) return AKRest{};  // nobody would hear the assignments
  const int t = world().now();
  plan_ = planner().plan(world(), world().active_brigades(), context().budget.next(t));
  rec.status = std::string(planner::to_string(plan_->status));
  rec.plan_ms = plan_->plan_ms;
  rec.fires = plan_->fires;
  return AKRest{};
}

std::vector<Message> FireStationAgent::communicate() {
  if (!plan_) return {};
  const AssignmentMessage a = assignments_of(*plan_, world().brigades(), world().now());
  record().targets = targets_of(a);
  const std::size_t budget = reporter().station_budget(context().settings.station_bandwidth_share,
                                                       world().stations().size(), world().brigades().size());
  auto out = say(reporter().speak(a, budget));
  assignments_sent_ += out.empty() ? 0 : 1;
  // The relay: the team's newest fires, for brigades that missed a teammate's report.
  const AgentSettings& s = context().settings;
  const std::size_t relay =
      reporter().relay_bytes(s.station_relay_share, s.station_bandwidth_share, world().stations().size(),
                             world().brigades().size(), world().now());
  if (relay > 0) {
    const ReportMessage r = relay_of(world());
    if (!r.fires.empty()) {
      if (auto speak = reporter().speak(r, relay)) {
        record().radio_bytes += static_cast<int>(speak->message.size());
        out.push_back(std::move(*speak));
      }
    }
  }
  return out;
}

}  // namespace rcrs::agent
