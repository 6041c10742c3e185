#include "agent/fire_brigade_agent.h"

#include <algorithm>
#include <chrono>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

namespace {

Message to_message(const FireAction& a) {
  switch (a.kind) {
    case FireAction::Kind::kMove: {
      AKMove m;
      m.path = a.path;
      return m;
    }
    case FireAction::Kind::kExtinguish: {
      AKExtinguish m;
      m.target = a.target;
      m.water = a.water;
      return m;
    }
    case FireAction::Kind::kRest:
      break;
  }
  return AKRest{};
}

const char* action_name(FireAction::Kind k) {
  switch (k) {
    case FireAction::Kind::kMove:
      return "move";
    case FireAction::Kind::kExtinguish:
      return "extinguish";
    case FireAction::Kind::kRest:
      return "rest";
  }
  return "?";
}

}  // namespace

FireBrigadeAgent::FireBrigadeAgent(std::shared_ptr<KernelLink> link, std::shared_ptr<TeamContext> context,
                                   std::shared_ptr<spdlog::logger> logger, int request_id)
    : BaseAgent("brigade", std::move(link), std::move(context), std::move(logger), request_id) {}

std::vector<std::int32_t> FireBrigadeAgent::requested_types() const {
  return {urn::entity::kFireBrigade};
}

void FireBrigadeAgent::handle_start(const KAConnectOK& ok) {
  const AgentSettings& s = context().settings;
  const Entity* me = world().entity(id());
  if (me == nullptr || me->urn() != urn::entity::kFireBrigade) {
    throw std::runtime_error("agent " + std::to_string(id()) + " is not a fire brigade of the world");
  }
  PlanningSetup setup = make_planning_setup();
  map_ = std::move(setup.map);
  planner_ = std::move(setup.planner);
  const FireRules rules = setup.rules;
  ExecutorSettings es;
  es.refill_low = s.refill_low;
  es.refill_full = s.refill_full;
  es.range_margin = s.range_margin;
  es.search_range_mm = 0.6 * s.los_range_mm;
  executor_ = std::make_unique<FireExecutor>(&map_->router, rules, es);
  search_ = SearchPlanner(SearchSettings{s.search_spread_mm, s.report_max_age});
  radio_ = read_radio_setup(kernel_config(), s.radio_channel);
  centre_ = s.mode == "centre";
  if (centre_ && world().stations().empty()) {
    log().warn("{}: centre mode asked but the kernel offers no fire station: running decentralised",
               prefix());
    centre_ = false;
  }
  if (radio_.channel == 0)
    log().warn("{}: no radio channel in the kernel config: brigades cannot share", prefix());
  log().debug("{}: {} entities, {} brigades, radio channel {} ({} bytes)", prefix(), ok.entities.size(),
              world().brigades().size(), radio_.channel, radio_.bandwidth);
}

void FireBrigadeAgent::hear(const KASense& sense) {
  for (const AKSpeak& h : sense.hearing) {
    if (h.agent_id == id() || radio_.channel == 0 || h.channel != radio_.channel) continue;
    const auto msg = map_->codec.decode(h.message);
    if (!msg) continue;  // empty, garbled, foreign: ignored
    if (const auto* r = std::get_if<ReportMessage>(&*msg)) {
      world().apply_report(h.agent_id, *r, sense.time);
    } else if (const auto* a = std::get_if<AssignmentMessage>(&*msg)) {
      const Entity* sender = world().entity(h.agent_id);
      if (sender == nullptr || sender->urn() != urn::entity::kFireStation) continue;  // only stations assign
      if (a->time > sense.time) continue;
      if (!assignment_ || a->time > assignment_->time) {
        assignment_ = *a;
        assignment_heard_at_ = sense.time;
      }
    }
  }
}

void FireBrigadeAgent::plan_own(DecisionRecord& rec, EntityId& target, std::vector<EntityId>& searchers) {
  const int t = world().now();
  const TeamPlan p = planner_->plan(world(), world().active_brigades(), context().budget.next(t));
  target = p.target_of(id());
  rec.status = std::string(planner::to_string(p.status));
  rec.plan_ms = p.plan_ms;
  rec.fires = p.fires;
  for (const auto& [fb, list] : p.targets) {
    rec.targets[fb] = list;
    if (list.empty()) searchers.push_back(fb);
  }
  if (p.status == planner::PlannerStatus::kInvalidInput) {
    log().warn("{}: planner: invalid input: {}", prefix(), p.message);
  }
}

CycleOutput FireBrigadeAgent::handle_sense(const KASense& sense) {
  const auto start = std::chrono::steady_clock::now();
  const int t = sense.time;
  hear(sense);
  CycleOutput out;
  if (t < ignore_until()) return out;  // nothing would be kept (§0.5)
  const AgentSettings& s = context().settings;
  DecisionRecord rec;
  rec.cycle = t;
  rec.agent = id();
  rec.role = role();
  rec.status = "-";
  FireAction act;
  if (t < s.start_time) {
    act.why = "before start-time";
    rec.mode = "idle";
  } else {
    EntityId target = 0;
    bool planned = false;
    std::vector<EntityId> searchers;
    const bool fresh = centre_ && assignment_ && t - assignment_->time <= s.assignment_timeout;
    bool own_done = false;
    if (centre_ && s.own_plan_first && !context().budget.exhausted(t)) {
      // The station's assignment rests on reports two cycles old; a brigade whose own (same-rule) plan gives
      // it a fire acts on the fresher picture, and the assignment serves those the own plan leaves idle.
      plan_own(rec, target, searchers);
      rec.mode = "own plan (centre)";
      own_done = true;
      planned = target != 0;
    }
    if (fresh && !planned) {
      const auto mine = std::find_if(assignment_->assignments.begin(), assignment_->assignments.end(),
                                     [&](const Assignment& a) { return a.brigade == id(); });
      if (mine != assignment_->assignments.end()) {
        rec.targets.clear();
        searchers.clear();
        target = mine->target;
        // The station's picture is older than ours: drop a target we have since seen out.
        const BuildingKnowledge* k = target != 0 ? world().building(target) : nullptr;
        if (k != nullptr && !k->burning() && k->observed_at > assignment_->time) target = 0;
        for (const auto& a : assignment_->assignments) {
          if (a.target == 0) searchers.push_back(a.brigade);
          rec.targets[a.brigade] = a.target != 0 ? std::vector<EntityId>{a.target} : std::vector<EntityId>{};
        }
        rec.mode = "assigned";
        planned = true;
        ++assigned_cycles_;
      }
    }
    if (!planned && context().budget.exhausted(t) && last_target_ != 0) {
      // The cycle's planning budget is spent: keep the last target while it still burns (a late plan is never
      // worth a missed cycle).
      const BuildingKnowledge* k = world().building(last_target_);
      if (k != nullptr && k->burning()) {
        target = last_target_;
        rec.mode = "kept (budget spent)";
        rec.status = "skipped";
        planned = true;
      }
    }
    if (!planned) {
      // No fire from the own plan and no fresh assignment (centre), or decentralised: the own plan decides.
      if (!own_done) plan_own(rec, target, searchers);
      rec.mode = centre_ ? "fallback" : "decentralised";
      if (centre_) ++fallback_cycles_;
    }
    EntityId goal = 0;
    if (target == 0) {
      if (std::find(searchers.begin(), searchers.end(), id()) == searchers.end()) searchers.push_back(id());
      std::sort(searchers.begin(), searchers.end());
      goal = search_.goal_for_self(world(), searchers);
    }
    std::vector<EntityId> planned_fires;
    for (const auto& [fb, list] : rec.targets) planned_fires.insert(planned_fires.end(), list.begin(), list.end());
    std::sort(planned_fires.begin(), planned_fires.end());
    planned_fires.erase(std::unique(planned_fires.begin(), planned_fires.end()), planned_fires.end());
    act = executor_->act(world(), target, goal, planned_fires);
    last_target_ = target;
  }
  out.action = to_message(act);
  rec.action = action_name(act.kind);
  rec.target = act.target;
  rec.why = act.why;
  note_beliefs(rec, world());
  if (radio_.channel > 0) {
    if (!subscribed_) {
      out.extras.push_back(AKSubscribe{.agent_id = 0, .time = 0, .channels = {radio_.channel}});
      subscribed_ = true;
    }
    const Entity* me = world().entity(id());
    ReportMessage r;
    r.time = t;
    r.position = me != nullptr ? me->position().value_or(0) : 0;
    r.water = me != nullptr ? me->water().value_or(0) : 0;
    r.immobile = world().self_immobile();
    r.fires = world().report_entries();
    const double share = centre_ ? 1.0 - s.station_bandwidth_share : 1.0;
    const auto n = std::max<std::size_t>(1, world().brigades().size());
    const auto budget = static_cast<std::size_t>(share * radio_.bandwidth / static_cast<double>(n));
    Bytes bytes = map_->codec.encode(r, budget);
    if (!bytes.empty()) {
      rec.radio_bytes = static_cast<int>(bytes.size());
      out.extras.push_back(
          AKSpeak{.agent_id = 0, .time = 0, .channel = radio_.channel, .message = std::move(bytes)});
    }
  }
  rec.think_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (context().decisions) context().decisions->write(rec);
  log().debug("{}: {} target {} ({}), mode {}, plan {} {:.1f} ms", prefix(), rec.action, rec.target, rec.why,
              rec.mode, rec.status, rec.plan_ms);
  return out;
}

}  // namespace rcrs::agent
