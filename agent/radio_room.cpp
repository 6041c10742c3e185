#include "agent/radio_room.h"

#include <algorithm>

#include "agent/team_planner.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

TeammateReport to_teammate_report(const ReportMessage& report) {
  TeammateReport out;
  out.time = report.time;
  out.position = report.position;
  out.water = report.water;
  out.immobile = report.immobile;
  out.out_of_play = report.out_of_play;
  out.sprayed = Spray{report.sprayed, report.sprayed_water};
  out.says_target = report.says_target;
  out.target = report.target;
  out.sightings.reserve(report.fires.size());
  for (const FireReportEntry& f : report.fires) {
    out.sightings.push_back({f.building, f.fieryness, report.time - f.age, f.temperature});
  }
  return out;
}

namespace {

// report_entries and relay_entries: `own` keeps only the agent's own observations nobody has bettered.
std::vector<FireReportEntry> entries_of(const WorldModel& world, bool own) {
  struct Item {
    FireReportEntry e;
    int area;
    bool burning;
  };
  const int now = world.now();
  std::vector<Item> items;
  const std::vector<EntityId>& buildings = world.buildings();
  const std::vector<BuildingKnowledge>& known = world.known_buildings();
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    const EntityId b = buildings[i];
    const BuildingKnowledge& k = known[i];
    const int seen = own ? k.self_seen_at : k.observed_at;
    if (seen < 0 || (own && k.self_seen_at != k.observed_at)) continue;  // someone knows newer
    const int age = now - seen;
    if (age > RadioCodec::kMaxAge) continue;
    if (k.burning()) {
      const Entity* e = world.entity(b);
      const int temp = k.temperature_at == seen ? k.temperature : -1;
      items.push_back({{b, k.fieryness, age, temp}, e ? e->total_area().value_or(0) : 0, true});
    } else if (k.changed_at >= 0 && now - k.changed_at <= 3 && k.fieryness != 0) {
      items.push_back({{b, k.fieryness, age, -1}, 0, false});
    }
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.burning != b.burning) return a.burning;
    if (a.e.age != b.e.age) return a.e.age < b.e.age;
    return a.area > b.area;
  });
  std::vector<FireReportEntry> out;
  out.reserve(items.size());
  for (const auto& i : items) out.push_back(i.e);
  return out;
}

}  // namespace

std::vector<FireReportEntry> report_entries(const WorldModel& world) {
  return entries_of(world, true);
}

std::vector<FireReportEntry> relay_entries(const WorldModel& world) {
  return entries_of(world, false);
}

ReportMessage relay_of(const WorldModel& world) {
  ReportMessage r;
  r.time = world.now();
  r.position = world.self();  // a station is a building, an area of the map
  r.fires = relay_entries(world);
  return r;
}

ReportMessage report_of(const WorldModel& world, bool say_target) {
  const Entity* me = world.entity(world.self());
  ReportMessage r;
  r.time = world.now();
  r.position = me != nullptr ? me->position().value_or(0) : 0;
  r.water = me != nullptr ? me->water().value_or(0) : 0;
  r.immobile = world.self_immobile();
  r.out_of_play = world.self_out_of_play();
  r.fires = report_entries(world);
  if (const auto s = world.sprays().of(world.self(), world.now())) {
    r.sprayed = s->building;
    r.sprayed_water = s->water;
  }
  if (say_target) {
    r.says_target = true;
    r.target = world.said_target(world.self(), 0);
  }
  return r;
}

AssignmentMessage assignments_of(const TeamPlan& plan, const std::vector<EntityId>& brigades, int time) {
  AssignmentMessage a;
  a.time = time;
  for (const EntityId fb : brigades) {
    if (plan.targets.count(fb) == 0) continue;  // position unknown: not planned for
    a.assignments.push_back({fb, plan.target_of(fb)});
  }
  std::stable_partition(a.assignments.begin(), a.assignments.end(),
                        [](const Assignment& x) { return x.target != 0; });
  return a;
}

SharedTargets targets_of(const AssignmentMessage& a) {
  auto targets = std::make_shared<TeamTargets>();
  for (const Assignment& x : a.assignments) {
    (*targets)[x.brigade] = x.target != 0 ? std::vector<EntityId>{x.target} : std::vector<EntityId>{};
  }
  return targets;
}

void RadioHearing::hear(const KASense& sense, WorldModel& world) {
  if (codec_ == nullptr || channel_ == 0) return;
  for (const AKSpeak& h : sense.hearing) {
    if (h.channel != channel_) continue;
    const auto msg = codec_->decode(h.message);
    if (!msg) continue;  // empty, garbled, foreign: ignored
    if (h.agent_id == world.self()) {
      // Its own report back: only what the team heard of its position is news.
      if (const auto* r = std::get_if<ReportMessage>(&*msg)) world.apply_own_report(to_teammate_report(*r), sense.time);
      continue;
    }
    const Entity* sender = world.entity(h.agent_id);
    const bool station = sender != nullptr && sender->urn() == urn::entity::kFireStation;
    if (const auto* r = std::get_if<ReportMessage>(&*msg)) {
      if (station) {
        world.apply_relay(to_teammate_report(*r), sense.time);  // a station's relay: sightings only
      } else {
        world.apply_teammate(h.agent_id, to_teammate_report(*r), sense.time);
      }
      ++reports_heard_;
    } else if (const auto* a = std::get_if<AssignmentMessage>(&*msg)) {
      if (!station) continue;  // only stations assign
      if (a->time > sense.time) continue;
      if (!assignment_ || a->time > assignment_->time) assignment_ = *a;
    }
  }
}

std::size_t RadioReporter::budget(double share, std::size_t speakers) const {
  const auto n = std::max<std::size_t>(1, speakers);
  return static_cast<std::size_t>(share * radio_.bandwidth / static_cast<double>(n));
}

std::size_t RadioReporter::station_budget(double share, std::size_t stations, std::size_t brigades) const {
  const std::size_t most = budget(share, stations);
  return codec_ == nullptr ? most : std::min(most, codec_->assignment_bound(brigades));
}

std::size_t RadioReporter::brigades_bytes(double share, std::size_t stations, std::size_t brigades) const {
  const std::size_t total = static_cast<std::size_t>(std::max(0, radio_.bandwidth));
  const std::size_t kept = std::min(total, stations * station_budget(share, stations, brigades));
  return total - kept;
}

std::size_t RadioReporter::relay_bytes(double relay_share, double share, std::size_t stations,
                                       std::size_t brigades, int time) const {
  if (relay_share <= 0 || stations == 0 || codec_ == nullptr) return 0;
  const std::size_t total = static_cast<std::size_t>(std::max(0, radio_.bandwidth));
  const std::size_t kept = stations * station_budget(share, stations, brigades);
  const std::size_t relay = budget(relay_share, stations);
  if (kept + stations * relay > total) return 0;
  const std::size_t rest = total - kept - stations * relay;
  const std::size_t room = codec_->report_floor(time, kRelayRoomFires);
  if (brigades > 0 && rest / brigades < room) return 0;  // the brigades' own reports come first
  return relay;
}

RadioReporter::Turns RadioReporter::turns(std::size_t bytes, std::size_t speakers, std::size_t least) {
  const std::size_t n = std::max<std::size_t>(1, speakers);
  if (least == 0 || bytes / n >= least) return {1, bytes / n};
  // As many speakers per cycle as each get `least` (at least one), every speaker once per round.
  const std::size_t per_cycle = std::clamp<std::size_t>(bytes / least, 1, n);
  const std::size_t every = (n + per_cycle - 1) / per_cycle;
  const std::size_t speaking = (n + every - 1) / every;  // the most that share one cycle
  return {every, bytes / speaking};
}

std::optional<AKSpeak> RadioReporter::wrap(Bytes bytes) const {
  if (bytes.empty()) return std::nullopt;
  return AKSpeak{.agent_id = 0, .time = 0, .channel = radio_.channel, .message = std::move(bytes)};
}

std::optional<AKSpeak> RadioReporter::speak(const ReportMessage& message, std::size_t max_bytes) const {
  if (codec_ == nullptr || radio_.channel == 0) return std::nullopt;
  return wrap(codec_->encode(message, max_bytes));
}

std::optional<AKSpeak> RadioReporter::speak(const AssignmentMessage& message, std::size_t max_bytes) const {
  if (codec_ == nullptr || radio_.channel == 0) return std::nullopt;
  return wrap(codec_->encode(message, max_bytes));
}

}  // namespace rcrs::agent
