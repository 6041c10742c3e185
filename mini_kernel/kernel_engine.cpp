#include "mini_kernel/kernel_engine.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "mini_kernel/kernel_collapse.h"
#include "mini_kernel/kernel_gis.h"
#include "rcrs_map/scenario.h"
#include "rcrs_protocol/logging.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
namespace u = rcrs::urn;

namespace {

int round_to(int value, int precision) {
  if (precision <= 1) return value;
  // nearest multiple, halves up
  const double q = std::floor(static_cast<double>(value) / precision + 0.5);
  return static_cast<int>(q) * precision;
}

bool is_action_urn(std::int32_t urn) {
  return urn == u::cmd::kRest || urn == u::cmd::kMove || urn == u::cmd::kLoad || urn == u::cmd::kUnload ||
         urn == u::cmd::kRescue || urn == u::cmd::kClear || urn == u::cmd::kClearArea ||
         urn == u::cmd::kExtinguish;
}

struct CmdInfo {
  std::int32_t urn = 0;
  EntityId agent = 0;
  std::int32_t time = 0;
  bool command = false;
};

CmdInfo info_of(const Message& m) {
  CmdInfo i;
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        i.urn = T::kUrn;
        if constexpr (requires { c.time; } && !std::is_same_v<T, KASense>) {
          i.agent = c.agent_id;
          i.time = c.time;
          i.command = true;
        }
      },
      m);
  return i;
}

void copy_props(const Entity& from, Entity& to, std::initializer_list<std::int32_t> props) {
  for (std::int32_t p : props) {
    if (const Property* pr = from.find(p); pr && pr->defined()) to.set(p, pr->value);
  }
}

double fieryness_factor(int f) {
  static const double kFactor[9] = {1.0, 0.66, 0.33, 0.0, 0.90, 0.75, 0.5, 0.25, 0.0};
  return (f >= 0 && f <= 8) ? kFactor[f] : 1.0;
}

}  // namespace

KernelScenario load_kernel_scenario(const std::filesystem::path& dir, const KernelConfig& config) {
  map::GmlImportOptions gml;
  gml.include_hidden = true;
  map::ScenarioOptions so;
  so.tank_maximum = static_cast<int>(config.get_int("fire.tank.maximum", 15000));
  so.include_hidden = true;
  map::LoadedMap loaded = map::load_map_directory(dir, gml, so);
  KernelScenario ks;
  ks.world = std::move(loaded.map.entities);
  // The GIS's draws: floors and materials, then the scenario humans' ids, from one generator.
  ScenarioHumans humans{loaded.placement.fire_brigades, loaded.placement.police_forces,
                        loaded.placement.ambulance_teams, loaded.placement.civilians};
  apply_gis(ks.world, config, loaded.map.buildings_in_file_order, humans, &ks.kernel_random);
  for (EntityId id : humans.fire_brigades) ks.agents.push_back({id, u::entity::kFireBrigade, false});
  for (EntityId id : loaded.scenario.fire_stations) ks.agents.push_back({id, u::entity::kFireStation, false});
  ks.fires = loaded.scenario.fires;
  return ks;
}

int apply_buildings(EntityTable& world, const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("buildings file " + csv.string() + ": cannot be read");
  struct Change {
    Entity* building;
    std::int32_t floors;
    std::optional<std::int32_t> code;
  };
  std::vector<Change> todo;  // applied once the whole file has been read
  std::string line;
  int line_no = 0;
  const auto number = [](std::string_view text, long long& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return !text.empty() && ec == std::errc{} && end == text.data() + text.size();
  };
  while (std::getline(in, line)) {
    ++line_no;
    const auto where = [&] {
      return "buildings file " + csv.string() + " line " + std::to_string(line_no) + ": ";
    };
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#' || line.rfind("building,", 0) == 0) continue;
    std::vector<std::string_view> cells;
    std::string_view rest(line);
    for (auto comma = rest.find(','); comma != std::string_view::npos; comma = rest.find(',')) {
      cells.push_back(rest.substr(0, comma));
      rest.remove_prefix(comma + 1);
    }
    cells.push_back(rest);
    long long id = 0, floors = 0, code = 0;
    if (cells.size() < 2 || cells.size() > 3 || !number(cells[0], id) || !number(cells[1], floors) ||
        (cells.size() == 3 && !number(cells[2], code))) {
      throw std::runtime_error(where() + "expected 'building,floors[,code]', got '" + line + "'");
    }
    Entity* e = id > 0 && id <= std::numeric_limits<EntityId>::max() ? world.find_mutable(static_cast<EntityId>(id))
                                                                     : nullptr;
    if (e == nullptr || !u::is_building_type(e->urn())) {
      throw std::runtime_error(where() + std::to_string(id) + " is not a building of the map");
    }
    if (floors < 1 || floors > 100) {
      throw std::runtime_error(where() + "floors " + std::to_string(floors) + " outside 1..100");
    }
    if (code < 0 || code > 2) {
      throw std::runtime_error(where() + "building code " + std::to_string(code) + " outside 0..2");
    }
    todo.push_back({e, static_cast<std::int32_t>(floors),
                    cells.size() == 3 ? std::optional<std::int32_t>(static_cast<std::int32_t>(code)) : std::nullopt});
  }
  for (const Change& c : todo) {
    c.building->set(u::prop::kFloors, c.floors);
    if (const auto ground = c.building->ground_area()) c.building->set(u::prop::kBuildingAreaTotal, *ground * c.floors);
    if (c.code) c.building->set(u::prop::kBuildingCode, *c.code);
  }
  return static_cast<int>(todo.size());
}

EngineOptions EngineOptions::from_config(const KernelConfig& c) {
  EngineOptions o;
  o.ignore_until = static_cast<int>(c.get_int("kernel.agents.ignoreuntil", o.ignore_until));
  o.max_sum = static_cast<int>(c.get_int("fire.extinguish.max-sum", o.max_sum));
  o.max_distance = static_cast<int>(c.get_int("fire.extinguish.max-distance", o.max_distance));
  o.tank_maximum = static_cast<int>(c.get_int("fire.tank.maximum", o.tank_maximum));
  o.refill_rate = static_cast<int>(c.get_int("fire.tank.refill_rate", o.refill_rate));
  o.hydrant_rate = static_cast<int>(c.get_int("fire.tank.refill_hydrant_rate", o.hydrant_rate));
  o.los_range = c.get_double("perception.los.max-distance", o.los_range);
  o.los_rays = static_cast<int>(c.get_int("perception.los.ray-count", o.los_rays));
  if (o.los_rays < 1 || o.los_rays > 100000)
    throw std::runtime_error("perception.los.ray-count must be 1..100000");
  o.precision_hp = static_cast<int>(c.get_int("perception.los.precision.hp", o.precision_hp));
  o.precision_damage = static_cast<int>(c.get_int("perception.los.precision.damage", o.precision_damage));
  o.move_per_step = c.get_double("kernel-move.distance-per-step", o.move_per_step);
  o.seed = static_cast<std::uint64_t>(c.get_int("random.seed", static_cast<std::int64_t>(o.seed)));
  return o;
}

KernelEngine::KernelEngine(KernelScenario scenario, const KernelConfig& config,
                           std::shared_ptr<spdlog::logger> logger)
    : world_(std::move(scenario.world)),
      agents_(std::move(scenario.agents)),
      fires_(std::move(scenario.fires)),
      config_(config),
      options_(EngineOptions::from_config(config)),
      log_(or_null_logger(std::move(logger))),
      geometry_(world_),
      fire_(make_fire_simulation(world_, config, options_.seed, log_)),
      comms_(config, options_.seed * 7919 + 17, scenario.kernel_random) {
  for (const auto& [id, e] : world_.entities()) {
    if (u::is_human_type(e.urn())) humans_.push_back(id);
    static constexpr std::pair<std::int32_t, int AgentCounts::*> kCountOf[] = {
        {u::entity::kFireBrigade, &AgentCounts::fb},   {u::entity::kFireStation, &AgentCounts::fs},
        {u::entity::kAmbulanceTeam, &AgentCounts::at}, {u::entity::kAmbulanceCentre, &AgentCounts::ac},
        {u::entity::kPoliceForce, &AgentCounts::pf},   {u::entity::kPoliceOffice, &AgentCounts::po}};
    for (const auto& [urn, count] : kCountOf) {
      if (e.urn() == urn) ++(counts_.*count);
    }
  }
  std::sort(humans_.begin(), humans_.end());
  for (const auto& a : agents_) {
    const Entity* e = world_.find(a.id);
    if (!e || e->urn() != a.urn)
      throw std::runtime_error("agent " + std::to_string(a.id) + " is not in the world");
  }
  for (EntityId f : fires_) {
    const Entity* e = world_.find(f);
    if (!e || !u::is_building_type(e->urn())) {
      throw std::runtime_error("scenario fire " + std::to_string(f) + " is not a building");
    }
  }
  // Hidden building properties of the ground truth: defined from the start.
  for (const BuildingFire& b : fire_->buildings()) {
    Entity* e = world_.find_mutable(b.id);
    if (!e->is_defined(u::prop::kFieryness)) e->set(u::prop::kFieryness, std::int32_t{0});
    if (!e->is_defined(u::prop::kBrokenness)) e->set(u::prop::kBrokenness, std::int32_t{0});
    if (!e->find(u::prop::kTemperature)) e->undefine(u::prop::kTemperature);
  }
}

std::optional<EntityId> KernelEngine::claim(const std::vector<std::int32_t>& requested_types) {
  for (std::int32_t type : requested_types) {
    for (auto& a : agents_) {
      if (a.urn == type && !a.claimed) {
        a.claimed = true;
        return a.id;
      }
    }
  }
  return std::nullopt;
}

void KernelEngine::release(EntityId id) {
  for (auto& a : agents_) {
    if (a.id == id) a.claimed = false;
  }
}

Config KernelEngine::agent_config() const {
  Config c;
  for (auto& [k, v] : config_.agent_config(counts_)) c.set(k, v);
  return c;
}

KAConnectOK KernelEngine::connect_ok(EntityId agent, std::int32_t request_id) const {
  KAConnectOK ok;
  ok.request_id = request_id;
  ok.agent_id = agent;
  std::vector<EntityId> ids;
  for (const auto& [id, e] : world_.entities()) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  for (EntityId id : ids) {
    const Entity& e = *world_.find(id);
    const std::int32_t t = e.urn();
    if (id == agent) {
      Entity self(id, t);
      for (const Property& p : e.properties()) {
        if (p.defined() && p.urn != u::prop::kIgnition) self.set(p.urn, p.value);
      }
      ok.entities.push_back(std::move(self));
      continue;
    }
    if (t == u::entity::kCivilian || t == u::entity::kBlockade || t == u::entity::kWorld) continue;
    Entity out(id, t);
    if (t == u::entity::kRoad || t == u::entity::kHydrant) {
      copy_props(e, out, {u::prop::kX, u::prop::kY, u::prop::kEdges});
    } else if (u::is_building_type(t)) {
      copy_props(e, out,
                 {u::prop::kX, u::prop::kY, u::prop::kEdges, u::prop::kFloors, u::prop::kBuildingAttributes,
                  u::prop::kBuildingCode, u::prop::kBuildingAreaGround, u::prop::kBuildingAreaTotal,
                  u::prop::kImportance, u::prop::kCapacity, u::prop::kBedCapacity, u::prop::kOccupiedBeds,
                  u::prop::kRefillCapacity, u::prop::kWaitingListSize});
    } else if (u::is_human_type(t)) {
      copy_props(e, out, {u::prop::kX, u::prop::kY, u::prop::kPosition});
      if (t == u::entity::kFireBrigade) copy_props(e, out, {u::prop::kWaterQuantity});
    } else {
      continue;
    }
    ok.entities.push_back(std::move(out));
  }
  ok.config = agent_config();
  return ok;
}

std::vector<CommsParticipant> KernelEngine::participants() const {
  std::vector<CommsParticipant> out;
  for (EntityId id : humans_) {
    const Entity& e = *world_.find(id);
    out.push_back({id, true, false, double(e.x().value_or(0)), double(e.y().value_or(0))});
  }
  for (const auto& a : agents_) {
    const Entity& e = *world_.find(a.id);
    if (u::is_human_type(e.urn())) continue;
    out.push_back({a.id, false, true, double(e.x().value_or(0)), double(e.y().value_or(0))});
  }
  return out;
}

void KernelEngine::begin_step() {
  ++time_;
  hearing_ = comms_.process(pending_subscribes_, pending_speaks_, participants(), counters_);
  pending_subscribes_.clear();
  pending_speaks_.clear();
}

EntityChange KernelEngine::building_change(const Entity& b, EntityId my_area) const {
  EntityChange c{b.id(), b.urn(), {}};
  auto add = [&](std::int32_t p) {
    const Property* pr = b.find(p);
    c.properties.push_back(pr ? *pr : Property{p, {}});
  };
  if (time_ <= 1) {
    c.properties.push_back(Property{u::prop::kTemperature, {}});
  } else {
    add(u::prop::kTemperature);
  }
  add(u::prop::kFieryness);
  add(u::prop::kBrokenness);
  add(u::prop::kCapacity);
  if (b.urn() == u::entity::kRefuge && my_area == b.id()) {
    add(u::prop::kBedCapacity);
    add(u::prop::kOccupiedBeds);
    add(u::prop::kWaitingListSize);
  }
  return c;
}

void KernelEngine::sense_areas(EntityId agent, double x, double y, EntityId my_area, KASense& s) const {
  // Areas: what the real kernel's LineOfSightPerception's rays reach.
  for (EntityId aid : geometry_.visible_areas(x, y, options_.los_range, options_.los_rays)) {
    const Entity* a = world_.find(aid);
    if (!a) continue;
    if (aid == agent) continue;  // a centre's own building: sent as self below
    if (u::is_building_type(a->urn())) {
      s.updates.changes.push_back(building_change(*a, my_area));
    } else {
      EntityChange c{aid, a->urn(), {}};
      if (time_ <= 1) {
        c.properties.push_back(Property{u::prop::kBlockades, {}});
      } else {
        c.properties.push_back(Property{u::prop::kBlockades, std::vector<std::int32_t>{}});
      }
      s.updates.changes.push_back(std::move(c));
    }
  }
}

void KernelEngine::sense_humans(EntityId agent, double x, double y, EntityId my_area, KASense& s) const {
  // Other humans: centre within range, the segment not crossing a building wall.
  for (EntityId hid : humans_) {
    if (hid == agent) continue;
    const Entity& h = *world_.find(hid);
    const double hx = h.x().value_or(0), hy = h.y().value_or(0);
    // The kernel's nearby set is a square of ±range; the ray to the human must not cross a wall.
    if (std::abs(hx - x) > options_.los_range || std::abs(hy - y) > options_.los_range) continue;
    if (geometry_.sight_blocked(x, y, hx, hy)) continue;
    EntityChange c{hid, h.urn(), {}};
    Entity tmp(hid, h.urn());
    copy_props(h, tmp,
               {u::prop::kPosition, u::prop::kX, u::prop::kY, u::prop::kDirection, u::prop::kStamina,
                u::prop::kBuriedness});
    if (auto hp = h.get_int(u::prop::kHp)) tmp.set(u::prop::kHp, round_to(*hp, options_.precision_hp));
    if (auto dm = h.get_int(u::prop::kDamage))
      tmp.set(u::prop::kDamage, round_to(*dm, options_.precision_damage));
    c.properties = tmp.properties();
    s.updates.changes.push_back(std::move(c));
  }
}

EntityChange KernelEngine::self_change(const Entity& me) const {
  EntityChange c{me.id(), me.urn(), {}};
  Entity tmp(me.id(), me.urn());
  copy_props(me, tmp,
             {u::prop::kPosition, u::prop::kX, u::prop::kY, u::prop::kDirection, u::prop::kStamina,
              u::prop::kBuriedness, u::prop::kHp, u::prop::kDamage});
  c.properties = tmp.properties();
  auto mh = moved_history_.find(me.id());
  if (mh != moved_history_.end() && !mh->second.empty()) {
    c.properties.push_back(Property{u::prop::kPositionHistory, mh->second});
  } else {
    c.properties.push_back(Property{u::prop::kPositionHistory, {}});
  }
  if (me.urn() == u::entity::kFireBrigade) {
    if (const Property* w = me.find(u::prop::kWaterQuantity)) c.properties.push_back(*w);
  }
  return c;
}

KASense KernelEngine::sense(EntityId agent) const {
  KASense s;
  s.agent_id = agent;
  s.time = time_;
  const Entity* me = world_.find(agent);
  if (!me) return s;
  const bool human = u::is_human_type(me->urn());
  const double x = me->x().value_or(0), y = me->y().value_or(0);
  const EntityId my_area = human ? me->position().value_or(0) : agent;
  sense_areas(agent, x, y, my_area, s);
  sense_humans(agent, x, y, my_area, s);
  // Self, always.
  s.updates.changes.push_back(human ? self_change(*me) : building_change(*me, my_area));
  if (auto it = hearing_.find(agent); it != hearing_.end()) s.hearing = it->second;
  return s;
}

void KernelEngine::set_water(EntityId brigade, int water) {
  if (Entity* e = world_.find_mutable(brigade)) e->set(u::prop::kWaterQuantity, std::int32_t{water});
}

void KernelEngine::place(EntityId human, EntityId area) {
  Entity* h = world_.find_mutable(human);
  const Entity* a = world_.find(area);
  if (!h || !a) return;
  h->set(u::prop::kPosition, std::int32_t{area});
  h->set(u::prop::kX, a->x().value_or(0));
  h->set(u::prop::kY, a->y().value_or(0));
}

void KernelEngine::refill() {
  std::set<EntityId> hydrant_served;
  std::vector<EntityId> brigades;
  for (EntityId id : humans_) {
    if (world_.find(id)->urn() == u::entity::kFireBrigade) brigades.push_back(id);
  }
  for (EntityId id : brigades) {  // ascending id: the lowest id on a hydrant is served
    Entity& fb = *world_.find_mutable(id);
    const Entity* pos = world_.find(fb.position().value_or(0));
    if (!pos) continue;
    const int water = fb.water().value_or(0);
    int add = 0;
    if (pos->urn() == u::entity::kRefuge) {
      const int f = pos->fieryness().value_or(0);
      if (f != 3 && f != 6 && f != 7) add = options_.refill_rate;
    } else if (pos->urn() == u::entity::kHydrant) {
      if (hydrant_served.insert(pos->id()).second) add = options_.hydrant_rate;
    }
    if (add > 0 && water < options_.tank_maximum) {
      fb.set(u::prop::kWaterQuantity, std::int32_t{std::min(options_.tank_maximum, water + add)});
    }
  }
}

bool KernelEngine::apply_extinguish(const AKExtinguish& e) {
  Entity* fb = world_.find_mutable(e.agent_id);
  const Entity* target = world_.find(e.target);
  if (!target || !u::is_building_type(target->urn())) {
    counters_.add(reason::kExtinguishNotBuilding, e.agent_id);
    log_->warn("t={} agent {}: AKExtinguish target {} is not a building ({}), rejected", time_, e.agent_id,
               e.target, target ? std::string(u::entity_name(target->urn())) : std::string("unknown id"));
    return false;
  }
  if (!fb || fb->urn() != u::entity::kFireBrigade) {
    counters_.add(reason::kExtinguishNotBrigade, e.agent_id);
    return false;
  }
  int& used = water_used_[e.agent_id];
  const int tank = fb->water().value_or(0);
  const double dist = std::hypot(double(fb->x().value_or(0)) - target->x().value_or(0),
                                 double(fb->y().value_or(0)) - target->y().value_or(0));
  std::string_view why;
  if (static_cast<std::int64_t>(used) + e.water > options_.max_sum) {
    why = reason::kExtinguishOverMaxSum;
  } else if (tank < e.water) {
    why = reason::kExtinguishOverTank;
  } else if (dist > options_.max_distance) {
    why = reason::kExtinguishOutOfRange;
  } else if (e.water < 0) {
    why = reason::kExtinguishNegative;
  }
  if (!why.empty()) {
    counters_.add(why, e.agent_id);
    log_->info("t={} agent {}: AKExtinguish({}, {}) rejected: {} (tank {}, distance {:.0f} mm)", time_,
               e.agent_id, e.target, e.water, why, tank, dist);
    return false;
  }
  used += e.water;
  fb->set(u::prop::kWaterQuantity, std::int32_t{tank - e.water});
  fire_->add_water(e.target, e.water);
  return true;
}

void KernelEngine::apply_move(const AKMove& m) {
  Entity* h = world_.find_mutable(m.agent_id);
  if (!h || !u::is_human_type(h->urn())) {
    counters_.add(reason::kMoveNotHuman, m.agent_id);
    return;
  }
  MoveOutcome o = geometry_.walk(h->position().value_or(0), h->x().value_or(0), h->y().value_or(0), m.path,
                                 m.destination_x, m.destination_y, options_.move_per_step);
  if (!o.valid) {
    counters_.add(reason::kMoveInvalidPath, m.agent_id);
    log_->info("t={} agent {}: AKMove path of {} areas rejected (not along passable edges)", time_,
               m.agent_id, m.path.size());
    return;
  }
  const double ox = h->x().value_or(0), oy = h->y().value_or(0);
  h->set(u::prop::kPosition, std::int32_t{o.area});
  h->set(u::prop::kX, static_cast<std::int32_t>(o.x));
  h->set(u::prop::kY, static_cast<std::int32_t>(o.y));
  h->set(u::prop::kTravelDistance, static_cast<std::int32_t>(o.travelled));
  if (o.travelled > 0) {
    const double deg = std::atan2(o.y - oy, o.x - ox) * 180.0 / 3.14159265358979323846;
    h->set(u::prop::kDirection, static_cast<std::int32_t>(std::lround(deg < 0 ? deg + 360 : deg)) % 360);
  }
  moved_history_[m.agent_id] = std::move(o.history);
}

void KernelEngine::apply_rescue(const AKRescue& r) {
  const Entity* fb = world_.find(r.agent_id);
  Entity* target = world_.find_mutable(r.target);
  if (!fb || fb->urn() != u::entity::kFireBrigade || !target || !u::is_human_type(target->urn()) ||
      r.target == r.agent_id || target->get_int(u::prop::kBuriedness).value_or(0) <= 0 ||
      target->position() != fb->position()) {
    counters_.add(reason::kRescueInvalid, r.agent_id);
    return;
  }
  target->set(u::prop::kBuriedness, std::int32_t{target->get_int(u::prop::kBuriedness).value_or(0) - 1});
}

void KernelEngine::sync_buildings() {
  for (const BuildingFire& b : fire_->buildings()) {
    Entity* e = world_.find_mutable(b.id);
    e->set(u::prop::kFieryness, b.fieryness);
    e->set(u::prop::kTemperature, static_cast<std::int32_t>(b.temperature()));
  }
}

std::vector<const Message*> KernelEngine::accept_commands(const std::vector<KernelCommand>& commands) {
  std::set<EntityId> acted;
  std::vector<const Message*> actions;
  for (const KernelCommand& kc : commands) {
    const CmdInfo ci = info_of(kc.command);
    if (!ci.command) continue;
    if (kc.from != 0 && ci.agent != kc.from) {
      counters_.add(reason::kWrongAgent, kc.from);
      continue;
    }
    if (ci.time != time_) {
      counters_.add(reason::kWrongTime, ci.agent);
      continue;
    }
    if (time_ < options_.ignore_until) {
      counters_.add(reason::kFrozen, ci.agent);
      continue;
    }
    const Entity* sender = world_.find(ci.agent);
    if (sender && u::is_human_type(sender->urn())) {
      if (sender->get_int(u::prop::kHp).value_or(1) <= 0) {
        counters_.add(reason::kDead, ci.agent);
        continue;
      }
      const bool comm = ci.urn == u::cmd::kSubscribe || ci.urn == u::cmd::kSpeak || ci.urn == u::cmd::kSay;
      if (!comm && sender->get_int(u::prop::kBuriedness).value_or(0) > 0) {
        counters_.add(reason::kBuried, ci.agent);
        continue;
      }
    } else if (sender && sender->fieryness().value_or(0) == 8) {
      counters_.add(reason::kDead, ci.agent);  // a centre whose building burnt out
      continue;
    }
    if (is_action_urn(ci.urn)) {
      if (!acted.insert(ci.agent).second) {
        counters_.add(reason::kExtraAction, ci.agent);
        log_->info("t={} agent {}: second action {} ignored", time_, ci.agent, u::message_name(ci.urn));
        continue;
      }
      actions.push_back(&kc.command);
      continue;
    }
    if (const auto* s = std::get_if<AKSubscribe>(&kc.command)) {
      pending_subscribes_.push_back(*s);
    } else if (const auto* sp = std::get_if<AKSpeak>(&kc.command)) {
      pending_speaks_.push_back(*sp);
    } else {
      counters_.add(reason::kSayTellIgnored, ci.agent);
    }
  }
  return actions;
}

void KernelEngine::apply_actions(const std::vector<const Message*>& actions, StepReport& rep) {
  // Fire simulator: refill, then extinguish (positions of the start of the step), reset water used.
  refill();
  water_used_.clear();
  for (const Message* m : actions) {
    if (const auto* e = std::get_if<AKExtinguish>(m))
      rep.extinguishes_accepted += apply_extinguish(*e) ? 1 : 0;
  }
  // Misc (rescue) and traffic (move).
  moved_history_.clear();
  for (const Message* m : actions) {
    if (const auto* r = std::get_if<AKRescue>(m)) {
      apply_rescue(*r);
    } else if (const auto* mv = std::get_if<AKMove>(m)) {
      const std::int64_t before = counters_.count(reason::kMoveInvalidPath);
      apply_move(*mv);
      rep.moves += counters_.count(reason::kMoveInvalidPath) == before ? 1 : 0;
    } else if (std::holds_alternative<AKLoad>(*m) || std::holds_alternative<AKUnload>(*m) ||
               std::holds_alternative<AKClear>(*m) || std::holds_alternative<AKClearArea>(*m)) {
      counters_.add(reason::kUnsupported, info_of(*m).agent);
    }
  }
}

StepReport KernelEngine::end_step(const std::vector<KernelCommand>& commands) {
  StepReport rep;
  rep.time = time_;
  rep.commands = static_cast<int>(commands.size());
  const std::vector<const Message*> actions = accept_commands(commands);
  rep.accepted_actions = static_cast<int>(actions.size());
  apply_actions(actions, rep);
  for (EntityId id : humans_) {
    if (!moved_history_.count(id)) {
      if (Entity* h = world_.find_mutable(id); h && h->urn() != u::entity::kCivilian) {
        h->set(u::prop::kTravelDistance, std::int32_t{0});
      }
    }
  }
  if (time_ == 1) {
    for (EntityId f : fires_) fire_->ignite(f);
    // The earthquake of the collapse and misc simulators: brokenness, and the humans it buries.
    const EarthquakeResult quake = apply_earthquake(world_, config_);
    if (!quake.buried.empty()) {
      log_->info("t=1 earthquake: {} buildings broken, {} humans buried", quake.broken_buildings,
                 quake.buried.size());
    }
  }
  fire_->step();
  sync_buildings();
  rep.burning = fire_->burning_count();
  rep.score = score();
  scores_.push_back(rep.score);
  return rep;
}

double KernelEngine::score() const {
  return building_damage_score(world_);
}

double building_damage_score(const EntityTable& world) {
  double num = 0, den = 0;
  for (const auto& [id, e] : world.entities()) {
    if (!u::is_building_type(e.urn())) continue;
    auto area = e.total_area();
    if (!area) continue;
    const double w = double(*area) * e.get_int(u::prop::kImportance).value_or(1);
    num += w * fieryness_factor(e.fieryness().value_or(0));
    den += w;
  }
  return den > 0 ? num / den : 1.0;
}

}  // namespace rcrs::kernel
