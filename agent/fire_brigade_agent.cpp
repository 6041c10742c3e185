#include "agent/fire_brigade_agent.h"

#include <algorithm>
#include <iterator>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

namespace {

Message to_message(const FireAction& a) {
  switch (a.kind) {
    case FireAction::Kind::kMove:
      return AKMove{.agent_id = 0, .time = 0, .path = a.path};
    case FireAction::Kind::kExtinguish:
      return AKExtinguish{.agent_id = 0, .time = 0, .target = a.target, .water = a.water};
    case FireAction::Kind::kRest:
      break;
  }
  return AKRest{};
}

const char* action_name(FireAction::Kind k) {
  static constexpr const char* kNames[] = {"rest", "move", "extinguish"};  // in the order of FireAction::Kind
  const auto i = static_cast<std::size_t>(k);
  return i < std::size(kNames) ? kNames[i] : "?";
}

/// The selector's choice as the decision log shows it (its targets move into the record).
void note_choice(DecisionRecord& rec, TargetChoice& c) {
  rec.mode = c.mode;
  rec.status = c.status;
  rec.plan_ms = c.plan_ms;
  rec.fires = c.fires;
  rec.targets = std::move(c.targets);
  rec.replan = c.replan;
  if (c.own_step) {
    rec.plan_cluster = c.own_step->cluster;
    rec.plan_fallback = c.own_step->fallback;
    rec.plan_next = c.own_step->next_area;
  }
}

}  // namespace

void FireBrigadeAgent::handle_start(const KAConnectOK& /*ok*/) {
  const AgentSettings& s = context().settings;
  ExecutorSettings es;
  es.refill_low = s.refill_low;
  es.refill_full = s.refill_full;
  es.range_margin = s.range_margin;
  es.search_range_mm = 0.6 * s.los_range_mm;
  executor_ = std::make_unique<FireExecutor>(&map().router, rules(), es);
  search_ = SearchPlanner(SearchSettings{s.search_spread_mm, s.report_max_age});
  centre_ = centre_mode_asked();
  if (centre_ && world().stations().empty()) {
    log().warn("{}: centre mode asked but the kernel offers no fire station: running decentralised",
               prefix());
    centre_ = false;
  }
  SelectorSettings sel{centre_, s.own_plan_first, s.assignment_timeout, {}};
  // A planner that carries an allocation over (dsa_distributed) runs one round every cycle: no kept plans.
  sel.keep.enabled = s.keep_plan && !planner().reads_commitments();
  sel.keep.max_age = s.keep_plan_max_age;
  sel.keep.slack_mm = s.keep_plan_slack_mm;
  sel.keep.interval = plan_interval(s.keep_plan_interval, world().brigades().size());
  if (centre_ && s.own_plan_first) {
    // The station's assignment and the kept plan cover a brigade between its own plans (on a clock of their
    // own; with centre.own-plan-stagger each brigade's turn shifted by its place in the team).
    const std::size_t team = world().brigades().size();
    sel.keep.interval = centre_plan_interval(s.centre_plan_interval, sel.keep.interval, team);
    if (s.centre_plan_stagger) sel.keep.phase = static_cast<int>(place_in_team()) % sel.keep.interval;
    sel.station_between_turns = s.station_between_turns;
    sel.follow_known = s.follow_known;
  }
  sel.keep.max_sum = rules().max_sum;
  sel.keep.refill_below = s.refill_low * rules().tank_max;
  selector_.emplace(&planner(), sel, map().graph, logger());
}

bool FireBrigadeAgent::out_of_play() const {
  if (!world().self_trapped()) return false;
  const auto xy = world().xy(id());
  if (!xy) return false;
  for (const KnownFire& f : world().fires(0.0)) {
    if (in_extinguish_range(world(), *xy, f.building, rules().max_distance)) return false;
  }
  return true;
}

std::size_t FireBrigadeAgent::place_in_team() const {
  const std::vector<EntityId>& team = world().brigades();
  return static_cast<std::size_t>(std::lower_bound(team.begin(), team.end(), id()) - team.begin());
}

FireAction FireBrigadeAgent::pursue(TargetChoice c) {
  if (!c.warning.empty()) log().warn("{}: planner: invalid input: {}", prefix(), c.warning);
  const std::vector<EntityId> planned = c.planned_fires();
  if (planner().reads_commitments()) world().note_own_target(c.target);  // what its report says
  note_choice(record(), c);
  EntityId goal = 0;
  if (c.target == 0) {
    std::vector<EntityId> searchers = c.searchers;
    if (std::find(searchers.begin(), searchers.end(), id()) == searchers.end()) searchers.push_back(id());
    std::sort(searchers.begin(), searchers.end());
    goal = search_.goal_for_self(world(), searchers);
  }
  FireAction act = executor_->act(world(), c.target, goal, planned, c.held);
  if (act.kind == FireAction::Kind::kExtinguish) {
    act.water = planner().shot_for(world(), id(), act.target, c.targets.get(), act.water);
  }
  return act;
}

Message FireBrigadeAgent::decide() {
  DecisionRecord& rec = record();
  FireAction act;
  world().set_self_out_of_play(out_of_play());  // before the plan and the report read it
  if (world().now() < context().settings.start_time) {
    act.why = "before start-time";
    rec.mode = "idle";
  } else if (world().self_immobile()) {
    // Buried or dead: the kernel drops every command, so no plan is worth its time (the team plans without
    // it); the executor still notes where it stands and rests.
    rec.mode = "immobile";
    act = executor_->act(world(), 0, 0, {}, {});
  } else if (world().self_out_of_play()) {
    // Held inside a blockade with nothing burning in range: the same, until a fire comes within range (its
    // reports tell the team, which plans without it meanwhile).
    rec.mode = "trapped";
    act = executor_->act(world(), 0, 0, {}, {});
  } else {
    act = pursue(selector_->select(world(), hearing().assignment(), context().budget));
  }
  if (act.kind == FireAction::Kind::kExtinguish) {
    world().note_own_spray(Spray{act.target, act.water});
    rec.shot = act.water;
  }
  rec.action = action_name(act.kind);
  rec.target = act.target;
  rec.why = act.why;
  if (act.kind == FireAction::Kind::kMove && !act.path.empty()) {
    rec.route_next = act.path.size() > 1 ? act.path[1] : act.path.front();  // the area it moves into
  }
  return to_message(act);
}

std::vector<Message> FireBrigadeAgent::communicate() {
  if (radio().channel == 0) return {};
  // In centre mode the stations keep what their assignments need (at most their share); the brigades split
  // the rest, in turns when it is too narrow for all of them every cycle.
  const std::vector<EntityId>& team = world().brigades();
  const AgentSettings& s = context().settings;
  const std::size_t stations = centre_ ? world().stations().size() : 0;
  const std::size_t relay =
      stations * reporter().relay_bytes(s.station_relay_share, s.station_bandwidth_share, stations,
                                        team.size(), world().now());
  const std::size_t bytes =
      reporter().brigades_bytes(s.station_bandwidth_share, stations, team.size()) - relay;
  const auto turns = RadioReporter::turns(
      bytes, team.size(), map().codec.report_floor(world().now(), context().settings.turn_fires));
  if (!turns.speaks(place_in_team(), world().now())) return {};
  return say(reporter().speak(report_of(world(), planner().reads_commitments()), turns.bytes));
}

}  // namespace rcrs::agent
