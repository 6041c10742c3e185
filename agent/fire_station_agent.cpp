#include "agent/fire_station_agent.h"

#include <chrono>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

FireStationAgent::FireStationAgent(std::shared_ptr<KernelLink> link, std::shared_ptr<TeamContext> context,
                                   std::shared_ptr<spdlog::logger> logger, int request_id)
    : BaseAgent("station", std::move(link), std::move(context), std::move(logger), request_id) {}

std::vector<std::int32_t> FireStationAgent::requested_types() const {
  return {urn::entity::kFireStation};
}

void FireStationAgent::handle_start(const KAConnectOK& ok) {
  const AgentSettings& s = context().settings;
  const Entity* me = world().entity(id());
  if (me == nullptr || me->urn() != urn::entity::kFireStation) {
    throw std::runtime_error("agent " + std::to_string(id()) + " is not a fire station of the world");
  }
  PlanningSetup setup = make_planning_setup();
  map_ = std::move(setup.map);
  planner_ = std::move(setup.planner);
  radio_ = read_radio_setup(kernel_config(), s.radio_channel);
  centre_ = s.mode == "centre";
  if (radio_.channel == 0) {
    log().warn("{}: no radio channel in the kernel config: the station cannot assign", prefix());
  }
  log().debug("{}: {} entities, {} brigades", prefix(), ok.entities.size(), world().brigades().size());
}

CycleOutput FireStationAgent::handle_sense(const KASense& sense) {
  const auto start = std::chrono::steady_clock::now();
  const int t = sense.time;
  for (const AKSpeak& h : sense.hearing) {
    if (h.agent_id == id() || radio_.channel == 0 || h.channel != radio_.channel) continue;
    const auto msg = map_->codec.decode(h.message);
    if (!msg) continue;
    if (const auto* r = std::get_if<ReportMessage>(&*msg)) {
      world().apply_report(h.agent_id, *r, t);
      ++reports_heard_;
    }
  }
  CycleOutput out;
  if (t < ignore_until()) return out;
  out.action = AKRest{};
  DecisionRecord rec;
  rec.cycle = t;
  rec.agent = id();
  rec.role = role();
  rec.mode = "centre";
  rec.status = "-";
  rec.action = "rest";
  note_beliefs(rec, world());
  if (!centre_) {
    rec.mode = "idle (decentralised)";
    if (context().decisions) context().decisions->write(rec);
    return out;  // brigades plan for themselves: the station only rests
  }
  if (radio_.channel > 0) {
    if (!subscribed_) {
      out.extras.push_back(AKSubscribe{.agent_id = 0, .time = 0, .channels = {radio_.channel}});
      subscribed_ = true;
    }
    const TeamPlan p = planner_->plan(world(), world().active_brigades(), context().budget.next(t));
    rec.status = std::string(planner::to_string(p.status));
    rec.plan_ms = p.plan_ms;
    rec.fires = p.fires;
    AssignmentMessage a;
    a.time = t;
    for (const EntityId fb : world().brigades()) {
      const EntityId target = p.target_of(fb);
      if (p.targets.count(fb) == 0) continue;  // position unknown: not planned for
      a.assignments.push_back({fb, target});
      rec.targets[fb] = target != 0 ? std::vector<EntityId>{target} : std::vector<EntityId>{};
    }
    // Brigades with a target first, so a tight bandwidth keeps the useful part.
    std::stable_partition(a.assignments.begin(), a.assignments.end(),
                          [](const Assignment& x) { return x.target != 0; });
    const auto budget =
        static_cast<std::size_t>(context().settings.station_bandwidth_share * radio_.bandwidth);
    Bytes bytes = map_->codec.encode(a, budget);
    if (!bytes.empty()) {
      rec.radio_bytes = static_cast<int>(bytes.size());
      out.extras.push_back(
          AKSpeak{.agent_id = 0, .time = 0, .channel = radio_.channel, .message = std::move(bytes)});
      ++assignments_sent_;
    }
  }
  rec.think_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (context().decisions) context().decisions->write(rec);
  log().debug("{}: planned {} fires for {} brigades ({} {:.1f} ms), {} radio bytes", prefix(), rec.fires,
              rec.targets.size(), rec.status, rec.plan_ms, rec.radio_bytes);
  return out;
}

}  // namespace rcrs::agent
