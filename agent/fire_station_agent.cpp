#include "agent/fire_station_agent.h"

#include "agent/plan_key.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

void FireStationAgent::handle_start(const KAConnectOK& /*ok*/) {
  const AgentSettings& s = context().settings;
  if (!centre_mode_asked() || !s.own_plan_first || !s.keep_plan) return;
  // The brigades plan for themselves first; the assignments serve those left without fire, so the station
  // keeps its plan on the brigades' centre clock (phase 0: it plans in the cycles they do, on the models the
  // process has just memoised).
  SelectorSettings sel{true, true, s.assignment_timeout, {}};
  sel.in_team = false;
  const std::size_t team = world().brigades().size();
  sel.keep.enabled = true;
  sel.keep.max_age = s.keep_plan_max_age;
  sel.keep.slack_mm = s.keep_plan_slack_mm;
  sel.keep.interval =
      centre_plan_interval(s.centre_plan_interval, plan_interval(s.keep_plan_interval, team), team);
  // Small teams (a clock of one cycle) plan on every change anyway: the station plans every cycle, as before.
  if (sel.keep.interval <= 1) return;
  sel.keep.max_sum = rules().max_sum;
  sel.keep.refill_below = s.refill_low * rules().tank_max;
  selector_.emplace(&planner(), sel, map().graph, logger());
}

Message FireStationAgent::decide() {
  DecisionRecord& rec = record();
  rec.action = "rest";
  plan_ = nullptr;
  fresh_.reset();
  if (!centre_mode_asked()) {
    rec.mode = "idle (decentralised)";  // brigades plan for themselves: the station only rests
    return AKRest{};
  }
  rec.mode = "centre";
  if (radio().channel == 0) return AKRest{};  // nobody would hear the assignments
  const int t = world().now();
  if (selector_) {
    TargetChoice c;
    plan_ = selector_->team_plan(world(), context().budget, c);
    rec.status = c.status;
    rec.plan_ms = c.plan_ms;
    rec.fires = c.fires;
    rec.replan = c.replan;
    if (plan_ != nullptr) return AKRest{};
  }
  fresh_ = planner().plan(world(), world().active_brigades(), context().budget.next(t));
  plan_ = &*fresh_;
  ++fresh_plans_;
  rec.status = std::string(planner::to_string(plan_->status));
  rec.plan_ms = plan_->plan_ms;
  rec.fires = plan_->fires;
  return AKRest{};
}

std::vector<Message> FireStationAgent::communicate() {
  if (!plan_) return {};
  const AssignmentMessage a = assignments_of(*plan_, world().brigades(), world().now());
  for (const Assignment& x : a.assignments) {
    record().targets[x.brigade] = x.target != 0 ? std::vector<EntityId>{x.target} : std::vector<EntityId>{};
  }
  const std::size_t budget = reporter().station_budget(context().settings.station_bandwidth_share,
                                                       world().stations().size(), world().brigades().size());
  auto out = say(reporter().speak(a, budget));
  assignments_sent_ += out.empty() ? 0 : 1;
  return out;
}

}  // namespace rcrs::agent
