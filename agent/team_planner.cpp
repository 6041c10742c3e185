#include "agent/team_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "agent/fire_growth.h"
#include "planner/registry.h"
#include "rcrs_protocol/logging.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

EntityId TeamPlan::target_of(EntityId brigade) const {
  const auto it = targets.find(brigade);
  return it == targets.end() || it->second.empty() ? 0 : it->second.front();
}

TeamPlanner::TeamPlanner(std::shared_ptr<const map::PlanningGraph> graph, TeamPlannerSettings settings,
                         FireRules rules, std::shared_ptr<spdlog::logger> logger)
    : graph_(std::move(graph)),
      settings_(std::move(settings)),
      rules_(rules),
      log_(or_null_logger(std::move(logger))) {
  planner_ = planner::make_planner(settings_.planner, graph_->world(), settings_.params);
  // The planner's water per agent-step is the kernel's max-sum unless the user set it.
  if (planner_->params().has("water_per_agent_step") && settings_.params.count("water_per_agent_step") == 0) {
    planner_->params().set_double("water_per_agent_step", rules_.max_sum);
  }
  // The team's horizon cap unless the user set the planner's own.
  if (settings_.horizon_cap > 0 && planner_->params().has("horizon_cap") &&
      settings_.params.count("horizon_cap") == 0) {
    planner_->params().set_int("horizon_cap", settings_.horizon_cap);
  }
  planner_->set_log_sink([log = log_](planner::LogLevel level, const std::string& line) {
    log->log(level == planner::LogLevel::kDebug  ? spdlog::level::debug
             : level == planner::LogLevel::kInfo ? spdlog::level::info
             : level == planner::LogLevel::kWarn ? spdlog::level::warn
                                                 : spdlog::level::err,
             "planner: {}", line);
  });
}

namespace {

/// A building's total area (its ground area, 100 m² when neither is known), at least 10 m².
double entity_fire_area(const WorldModel& world, EntityId building) {
  const Entity* e = world.entity(building);
  const double area = e != nullptr ? e->total_area().value_or(e->ground_area().value_or(100)) : 100;
  return std::max(area, 10.0);
}

/// A brigade's area and water as `world` knows them (the agent's own from its entity).
struct BrigadeNow {
  EntityId position = 0;
  int water = 0;
};
BrigadeNow brigade_now(const WorldModel& world, EntityId fb) {
  const BrigadeKnowledge* k = world.brigade(fb);
  BrigadeNow b{k != nullptr ? k->position : 0, k != nullptr ? k->water : 0};
  if (fb == world.self()) {
    if (const Entity* me = world.entity(fb)) {
      b.position = me->position().value_or(b.position);
      b.water = me->water().value_or(b.water);
    }
  }
  return b;
}

/// Where a brigade is as `world` knows it (its own position for the agent itself).
std::optional<std::pair<std::int64_t, std::int64_t>> brigade_xy(const WorldModel& world, EntityId fb) {
  if (fb == world.self()) return world.xy(fb);
  const BrigadeKnowledge* k = world.brigade(fb);
  return k != nullptr && k->position != 0 ? world.xy(k->position) : std::nullopt;
}

}  // namespace

int TeamPlanner::water_in_range(const WorldModel& world, EntityId fb, EntityId target) const {
  const int water = brigade_now(world, fb).water;
  const auto xy = brigade_xy(world, fb);
  if (!xy || water <= 0 || !in_extinguish_range(world, *xy, target, rules_.max_distance)) return 0;
  return std::min(water, rules_.max_sum);
}

double TeamPlanner::fire_area(const WorldModel& world, EntityId building) const {
  // The planning graph holds the map's total area (else ground area) of every building: the same number
  // without a property look-up, whenever it is known and positive.
  const int v = graph_->index_of(building);
  const double mapped = v >= 0 ? graph_->world()->vertex(v).area_m2 : 0.0;
  return mapped > 0 ? std::max(mapped, 10.0) : entity_fire_area(world, building);
}

double TeamPlanner::water_need(const WorldModel& world, const KnownFire& fire) const {
  const double area = fire_area(world, fire.building);
  // resq-fire: water removes 20 energy per unit and the energy is temperature x capacity (∝ volume), so the
  // need grows with total area and temperature (calibration: 500 m² at 100° -> 9000 in one step, 200 m² at
  // 286° -> 12000). An unseen temperature is estimated from how long the fire has burnt.
  double temp = fire.temperature >= 0
                    ? fire.temperature + settings_.water_heat_rate * std::max(0, fire.temperature_age)
                    : 100.0 + settings_.water_heat_rate * std::max(0, fire.burning_for);
  temp = std::clamp(temp, 60.0, 900.0);
  return std::max<double>(rules_.max_sum, settings_.water_per_m2_degree * area * temp);
}

FireNeed TeamPlanner::need_now(const WorldModel& world, const KnownFire& f, bool heard_only) const {
  const bool resq = settings_.water_model == WaterModel::kResq ||
                    (settings_.water_model == WaterModel::kAuto && world.water_sources().empty());
  if (resq) return resq_need(world, f, heard_only);
  FireNeed out{water_need(world, f), false};
  const double sent = settings_.presume_out
                          ? water_since(world, f.building, world.now() - f.age, world.now(), heard_only)
                          : 0.0;
  if (sent > 0) {
    if (sent >= out.need) return FireNeed{out.need, true};
    out.need = std::max<double>(rules_.max_sum, out.need - sent);
  }
  return out;
}

TeamPlanner::ResqEstimate TeamPlanner::resq_estimate(const WorldModel& world, const KnownFire& f,
                                                     bool heard_only) const {
  ResqEstimate out;
  out.area = fire_area(world, f.building);
  const Entity* e = world.entity(f.building);
  out.material = material_of(e != nullptr ? e->get_int(urn::prop::kBuildingCode).value_or(0) : 0);
  const Material m = out.material;
  const double area = out.area;
  const int now = world.now();
  // From the sighting of its temperature; one not known is taken as a fresh fire's 100 degrees when it was
  // first known burning, grown unwatered up to the sighting that still showed it burning.
  double temperature = f.temperature;
  int from = now - std::max(0, f.temperature_age);
  if (f.temperature < 0) {
    from = now - std::max(0, f.age);
    const int before = std::max(0, f.burning_for - std::max(0, f.age));
    temperature =
        carry_forward(m, f.fieryness, 100.0, area, std::vector<double>(static_cast<std::size_t>(before), 0.0))
            .temperature;
  }
  std::vector<double> water(static_cast<std::size_t>(std::max(0, now - from)), 0.0);
  if (settings_.presume_out) {
    for_each_water(world, f.building, from, now, heard_only, [&](int c, double w) {
      water[static_cast<std::size_t>(c - from)] += w;
      out.watered = out.watered || w > 0;
    });
  }
  out.now = carry_forward(m, f.fieryness, temperature, area, water);
  return out;
}

FireNeed TeamPlanner::resq_need(const WorldModel& world, const KnownFire& f, bool heard_only) const {
  const ResqEstimate r = resq_estimate(world, f, heard_only);
  if (r.now.out && r.watered) return FireNeed{0.0, true};
  const double t = std::max(r.now.temperature, kIgnitionDegrees);
  return FireNeed{std::max<double>(rules_.max_sum, water_to_put_out(r.material, f.fieryness, t, r.area,
                                                                    settings_.out_temperature)),
                  false};
}

double TeamPlanner::sized_share(const WorldModel& world, EntityId fire, int crew) const {
  if (!settings_.size_shots) return -1;
  const std::optional<KnownFire> known = world.fire(fire, 0.0);
  if (!known) return -1;
  if (const auto at = world.xy(fire); settings_.shot_isolation_m > 0 && at) {
    const double reach = settings_.shot_isolation_m * 1000.0;
    for (const KnownFire& f : world.fires(0.0)) {
      if (f.building == fire) continue;
      const auto xy = world.xy(f.building);
      if (xy && std::hypot(static_cast<double>(xy->first - at->first),
                           static_cast<double>(xy->second - at->second)) <= reach) {
        return -1;
      }
    }
  }
  const ResqEstimate r = resq_estimate(world, *known, false);
  const double t = std::max(r.now.temperature, kIgnitionDegrees);
  const double need = settings_.shot_margin *
                      water_to_put_out(r.material, known->fieryness, t, r.area, settings_.shot_target);
  return std::max(settings_.shot_min, std::ceil(need / std::max(1, crew)));
}

int TeamPlanner::shot_for(const WorldModel& world, EntityId brigade, EntityId fire,
                          const TeamTargets* targets, int max_shot) const {
  if (!settings_.size_shots || max_shot <= 0) return max_shot;
  // The crew that sprays it this cycle: the brigades whose first target it is, in range where this brigade
  // knows them to be (itself always).
  int crew = 1;
  if (targets != nullptr) {
    for (const auto& [fb, ids] : *targets) {
      if (fb != brigade && !ids.empty() && ids.front() == fire && water_in_range(world, fb, fire) > 0) ++crew;
    }
  }
  const double share = sized_share(world, fire, crew);
  return share < 0 ? max_shot : static_cast<int>(std::min<double>(max_shot, share));
}

TeamPlanner::TeamWater TeamPlanner::place_brigades(const WorldModel& world,
                                                   const std::vector<EntityId>& brigades, planner::State& s,
                                                   std::vector<EntityId>& order) const {
  TeamWater team;
  // With finite water (no refuge, no hydrant) an empty tank stays empty: such a brigade can put nothing out,
  // and a plan that counted it as a crew member would send too few of the others.
  const bool finite = world.water_sources().empty();
  for (const EntityId fb : brigades) {
    auto [pos, water] = brigade_now(world, fb);
    if (finite && water <= 0 && settings_.drop_empty) continue;
    if (settings_.common_knowledge) {
      if (const BrigadeKnowledge* k = world.brigade(fb); k != nullptr && k->heard_at >= 0) pos = k->heard_position;
    }
    const int v = graph_->index_of(pos);
    if (v < 0) continue;
    order.push_back(fb);
    s.agent_vertex.push_back(v);
    s.agent_water.push_back(std::max(0, water));
    team.total += std::max(0, water);
    team.rate += std::min(std::max(0, water), rules_.max_sum);
    if (water > 0) ++team.brigades;
  }
  return team;
}

double TeamPlanner::water_sent(EntityId building, int from, int to) const {
  const auto it = sent_.find(building);
  if (it == sent_.end()) return 0;
  double sum = 0;
  for (auto c = it->second.lower_bound(from); c != it->second.end() && c->first < to; ++c) sum += c->second;
  return sum;
}

template <class Fn>
void TeamPlanner::for_each_water(const WorldModel& world, EntityId building, int from, int to,
                                 bool heard_only, Fn&& fn) const {
  // Both sources hold only cycles with water, ascending: merge them by cycle, visiting each cycle with water
  // once, in ascending order.
  const std::map<int, double>* own = nullptr;
  if (!heard_only) {
    if (const auto it = sent_.find(building); it != sent_.end()) own = &it->second;
  }
  std::map<int, double>::const_iterator o;
  if (own != nullptr) o = own->lower_bound(from);
  const auto own_before = [&](int c) { return own != nullptr && o != own->end() && o->first < c; };
  world.sprays().for_each_cycle(building, from, to, [&](int c, double heard) {
    for (; own_before(c); ++o) fn(o->first, std::max(0.0, o->second));  // cycles only the own plans sent in
    if (own != nullptr && o != own->end() && o->first == c) {
      fn(c, std::max(heard, o->second));
      ++o;
    } else {
      fn(c, heard);
    }
  });
  for (; own_before(to); ++o) fn(o->first, std::max(0.0, o->second));
}

double TeamPlanner::water_since(const WorldModel& world, EntityId building, int from, int to,
                                bool heard_only) const {
  // A cycle without water adds 0, so summing only the cycles with water, in ascending order, gives the
  // per-cycle sum to the last bit.
  double sum = 0;
  for_each_water(world, building, from, to, heard_only, [&sum](int, double w) { sum += w; });
  return sum;
}

void TeamPlanner::choose_scouts(const WorldModel& world, const std::vector<EntityId>& order,
                                TeamPlan& plan) const {
  if (settings_.scouts <= 0 || world.now() > settings_.scout_until || order.size() < 2) return;
  std::vector<std::pair<std::int64_t, std::int64_t>> unseen;
  const std::vector<BuildingKnowledge>& known = world.known_buildings();
  for (std::size_t i = 0; i < known.size(); ++i) {
    if (world.coverage()[i] >= 0 || known[i].observed_at >= 0) continue;
    if (const auto p = world.xy(world.buildings()[i])) unseen.push_back(*p);
  }
  if (world.buildings().empty() ||
      static_cast<double>(unseen.size()) < settings_.scout_unseen_share * static_cast<double>(world.buildings().size())) {
    return;
  }
  std::vector<std::pair<double, EntityId>> near;  // (distance² to the nearest unseen building, brigade)
  for (const EntityId fb : order) {
    const auto xy = brigade_xy(world, fb);
    if (!xy) continue;
    const EntityId target = plan.target_of(fb);
    if (target != 0 && in_extinguish_range(world, *xy, target, rules_.max_distance)) continue;  // sprays now
    double best = std::numeric_limits<double>::infinity();
    for (const auto& u : unseen) {
      const double dx = static_cast<double>(u.first - xy->first), dy = static_cast<double>(u.second - xy->second);
      best = std::min(best, dx * dx + dy * dy);
    }
    near.emplace_back(best, fb);
  }
  std::sort(near.begin(), near.end());
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(settings_.scouts), near.size());
  for (std::size_t i = 0; i < n; ++i) {
    plan.targets[near[i].second].clear();
    ++plan.scouts;
  }
}

TeamPlanner::Crews TeamPlanner::crews_in_range(const WorldModel& world, const std::vector<EntityId>& order,
                                               const TeamPlan& plan) const {
  Crews crews;
  for (const EntityId fb : order) {
    const EntityId target = plan.target_of(fb);
    if (target == 0) continue;
    if (const int water = water_in_range(world, fb, target); water > 0) crews[target].shots.push_back(water);
  }
  return crews;
}

void TeamPlanner::hold_thin_attacks(const WorldModel& world, const Crews& crews, const planner::State& state,
                                    TeamPlan& plan) const {
  plan.held.clear();
  if (!settings_.hold_thin) return;
  for (const auto& [fire, crew] : crews) {
    const double water = crew.water();
    const int v = graph_->index_of(fire);
    if (v < 0 || !state.is_burning(v)) continue;
    // What the fire gains per cycle (the need's growth at water.heat-rate degrees a cycle), with a margin:
    // water below it only slows the fire; water that covers the whole need puts it out now.
    const double growth = settings_.water_per_m2_degree * fire_area(world, fire) * settings_.water_heat_rate;
    if (water < std::min(state.need(v), settings_.hold_margin * growth)) plan.held.push_back(fire);
  }
  std::sort(plan.held.begin(), plan.held.end());
}

void TeamPlanner::book_sprays(const WorldModel& world, const Crews& crews, const TeamPlan& plan) {
  const int now = world.now();
  for (auto it = sent_.begin(); it != sent_.end();) {
    auto& cycles = it->second;
    cycles.erase(cycles.begin(), cycles.lower_bound(now - settings_.sent_memory));  // long seen since
    cycles.erase(now);                                                              // a replan books afresh
    it = cycles.empty() ? sent_.erase(it) : std::next(it);
  }
  for (const auto& [fire, crew] : crews) {
    if (std::binary_search(plan.held.begin(), plan.held.end(), fire)) continue;
    double water = crew.water();
    if (settings_.book_shots) {
      // What the shots carry: each member sprays min(its full shot, its share), as shot_for sizes it.
      if (const double share = sized_share(world, fire, static_cast<int>(crew.shots.size())); share >= 0) {
        water = 0;
        for (const int shot : crew.shots) water += std::min<double>(shot, share);
      }
    }
    sent_[fire][now] += water;
  }
}

const BuildingKnowledge* TeamPlanner::known_of(const WorldModel& world, int v) const {
  if (indexed_for_ != &world || indexed_buildings_ != world.buildings().size()) {
    // The world's building order, per planning-graph vertex (once per world).
    indexed_for_ = &world;
    indexed_buildings_ = world.buildings().size();
    world_index_.assign(static_cast<std::size_t>(graph_->world()->size()), -1);
    for (std::size_t u = 0; u < world_index_.size(); ++u) {
      if (const auto i = world.index_of(graph_->id_of(static_cast<int>(u))))
        world_index_[u] = static_cast<int>(*i);
    }
  }
  const int i = v >= 0 && static_cast<std::size_t>(v) < world_index_.size() ? world_index_[v] : -1;
  return i < 0 ? nullptr : world.building_at(static_cast<std::size_t>(i));
}

std::vector<TeamPlanner::Candidate> TeamPlanner::candidates(const WorldModel& world, bool finite,
                                                            const TeamWater& water, int* hopeless,
                                                            int* presumed_out) const {
  const planner::World& pw = *graph_->world();
  std::vector<Candidate> fires;
  std::vector<int> infernos;  // fires the team cannot put out in time, or at all
  const bool common = settings_.common_knowledge;
  for (const KnownFire& f : common ? world.common_fires(settings_.confidence_min) : world.fires(settings_.confidence_min)) {
    const int v = graph_->index_of(f.building);
    if (v < 0 || !pw.is_building(v) || !pw.vertex(v).flammable) continue;
    double value = pw.vertex(v).area_m2;
    if (settings_.fire_reward == FireReward::kSaved) value *= saved_share(f.fieryness);
    for (const auto& nb : pw.near_buildings(v)) {
      if (nb.distance_m > settings_.spread_risk_m) break;
      const BuildingKnowledge* k = known_of(world, nb.vertex);
      if (k == nullptr) continue;
      // Unburnt as the team knows it (common knowledge: the newest heard, else its own), or as this agent does.
      const int fieryness = common && k->heard_at >= 0 ? k->heard_fieryness : k->fieryness;
      if (common ? fieryness == 0 : !k->burning() && k->fieryness < 4)
        value += 0.5 * pw.vertex(nb.vertex).area_m2;
    }
    // Water sent since the sighting that still shows it burning (the sprays this agent knows of, or where it
    // knows less, those its own plans sent; from common knowledge only the sprays heard of): covered fires
    // are presumed out.
    const FireNeed fn = need_now(world, f, common);
    if (fn.presumed_out) {
      if (presumed_out != nullptr) ++*presumed_out;
      continue;
    }
    double need = fn.need;
    if (finite && need > settings_.water_max_rounds * water.rate) {
      if (hopeless != nullptr) ++*hopeless;  // cannot be put out in time: the water would be wasted
      infernos.push_back(v);
      continue;
    }
    // More than all the team's water: never funded (fundable), and a fire beside it lights again from it.
    if (finite && need > water.total) infernos.push_back(v);
    double weight = f.confidence;
    if (common) {
      // Steps of 1/8 in confidence (rounded up: a fire seen now and one heard of a cycle later weigh alike)
      // and of 2^(1/8) (9 %) in water need.
      weight = std::ceil(weight * 8.0) / 8.0;
      need = std::max<double>(rules_.max_sum, std::exp2(std::round(std::log2(need) * 8.0) / 8.0));
    }
    fires.push_back({v, need, weight, value, f.burning_for <= settings_.young_cycles});
  }
  if (settings_.doomed_within_m > 0 && !infernos.empty()) {
    // A fire next to one the team cannot put out lights again from it: water that puts it out saves little.
    std::sort(infernos.begin(), infernos.end());
    for (Candidate& c : fires) {
      for (const auto& nb : pw.near_buildings(c.v)) {
        if (nb.distance_m > settings_.doomed_within_m) break;
        if (std::binary_search(infernos.begin(), infernos.end(), nb.vertex)) {
          c.value *= settings_.doomed_share;
          break;
        }
      }
    }
  }
  return fires;
}

std::vector<TeamPlanner::Candidate> TeamPlanner::fundable(std::vector<Candidate> fires,
                                                          const TeamWater& water, int& left_for_water) const {
  // Finite water: keep the fires that save the most area per unit of water, as far as the water goes; fires
  // that have burnt a while may not touch the reserve kept for fires that start later.
  std::sort(fires.begin(), fires.end(), [](const Candidate& a, const Candidate& b) {
    const double va = a.value * a.weight / a.need, vb = b.value * b.weight / b.need;
    return va != vb ? va > vb : a.v < b.v;
  });
  // With `concentrate`, a fire is funded only if brigades not yet spoken for can deliver its need within
  // `water_max_rounds` cycles.
  const double reserve = settings_.water_reserve * water.total;
  const double per_brigade = std::max(1.0, settings_.water_max_rounds * rules_.max_sum);
  double left = water.total;
  int brigades = water.brigades;
  std::vector<Candidate> kept;
  for (const auto& c : fires) {
    const int crew = static_cast<int>(std::ceil(c.need / per_brigade));
    if (c.need <= left - (c.young ? 0.0 : reserve) && (!settings_.concentrate || crew <= brigades)) {
      kept.push_back(c);
      left -= c.need;
      brigades -= crew;
    } else {
      ++left_for_water;
    }
  }
  if (water.total <= 0) {
    left_for_water = static_cast<int>(fires.size());
    kept.clear();
  }
  return kept;
}

planner::State TeamPlanner::build_state(const WorldModel& world, const std::vector<EntityId>& brigades,
                                        std::vector<EntityId>& order, int& left_for_water,
                                        int* hopeless, int* presumed_out) const {
  const auto n = static_cast<std::size_t>(graph_->world()->size());
  planner::State s;
  s.burning.assign(n, 0);
  s.water_need.assign(n, 0.0);
  s.fire_weight.assign(n, 1.0);
  if (settings_.fire_reward != FireReward::kArea) s.fire_value.assign(n, 0.0);
  s.cycle = world.now();
  s.steps_left = std::max(1, settings_.timesteps - world.now());
  order.clear();
  left_for_water = 0;
  const TeamWater water = place_brigades(world, brigades, s, order);
  if (planner_->reads_commitments()) {
    s.agent_commitment.assign(order.size(), -1);
    for (std::size_t i = 0; i < order.size(); ++i) {
      const EntityId said = world.said_target(order[i], kSaidTargetMaxAge);
      if (said != 0) s.agent_commitment[i] = graph_->index_of(said);
    }
  }
  if (hopeless != nullptr) *hopeless = 0;
  if (presumed_out != nullptr) *presumed_out = 0;
  const bool finite = world.water_sources().empty();
  std::vector<Candidate> fires = candidates(world, finite, water, hopeless, presumed_out);
  if (finite && !fires.empty()) fires = fundable(std::move(fires), water, left_for_water);
  for (const auto& c : fires) {
    s.burning[static_cast<std::size_t>(c.v)] = 1;
    s.water_need[static_cast<std::size_t>(c.v)] = c.need;
    s.fire_weight[static_cast<std::size_t>(c.v)] = std::clamp(c.weight, 0.0, 1.0);
    if (!s.fire_value.empty()) s.fire_value[static_cast<std::size_t>(c.v)] = c.value;
  }
  return s;
}

std::vector<EntityId> TeamPlanner::brigade_targets(const WorldModel& world, EntityId brigade,
                                                   const planner::AgentPlan& a, const planner::State& state,
                                                   std::unordered_map<int, int>& load) {
  std::vector<EntityId> ids;
  // Commitment: with the radio's two-cycle delay, a brigade sent back and forth between fires sprays
  // nothing; it keeps its last target while that is still planned for (burning, funded, not hopeless) and
  // the fire's need still calls for it. Its last target is the first of this planner's last plan for it, or
  // from common knowledge, what it sprayed last cycle as the team heard it (this planner's own history is its
  // own: two brigades that once planned apart would stay apart).
  EntityId last = 0;
  if (settings_.common_knowledge || settings_.heard_commitment) {
    if (const auto s = world.sprays().of(brigade, world.now() - 1)) last = s->building;
  } else if (const auto it = last_target_.find(brigade); it != last_target_.end()) {
    last = it->second;
  }
  if (settings_.keep_targets && last != 0) {
    const int v = graph_->index_of(last);
    const double per = std::max(1, rules_.max_sum);
    if (v >= 0 && state.is_burning(v) && load[v] < std::max(1.0, std::ceil(state.need(v) / per))) {
      ids.push_back(last);
      ++load[v];
    }
  }
  for (const int v : a.targets) {
    if (graph_->world()->valid(v) && state.is_burning(v) &&
        (ids.empty() || graph_->id_of(v) != ids.front())) {
      ids.push_back(graph_->id_of(v));
    }
  }
  last_target_[brigade] = ids.empty() ? 0 : ids.front();
  return ids;
}

void TeamPlanner::refresh(const WorldModel& world, const std::vector<EntityId>& brigades,
                          const planner::State& state, TeamPlan& plan) {
  // Only the brigades the plan covers have targets, so `brigades` serves as the plan's order here; the state
  // only decides which fires a crew may hold (hold_thin).
  const Crews crews = crews_in_range(world, brigades, plan);
  hold_thin_attacks(world, crews, state, plan);
  book_sprays(world, crews, plan);
}

TeamState TeamPlanner::team_state(const WorldModel& world, const std::vector<EntityId>& brigades) const {
  const auto start = std::chrono::steady_clock::now();
  TeamState in;
  in.state = build_state(world, brigades, in.order, in.fires_left_for_water, &in.fires_hopeless,
                         &in.fires_presumed_out);
  in.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return in;
}

TeamPlan TeamPlanner::plan(const WorldModel& world, const std::vector<EntityId>& brigades,
                           const planner::Deadline& deadline) {
  return plan(world, team_state(world, brigades), deadline);
}

TeamPlan TeamPlanner::plan(const WorldModel& world, const TeamState& input, const planner::Deadline& deadline) {
  TeamPlan out;
  const auto start = std::chrono::steady_clock::now();
  const planner::State& state = input.state;
  const std::vector<EntityId>& order = input.order;
  out.fires_left_for_water = input.fires_left_for_water;
  out.fires_hopeless = input.fires_hopeless;
  out.fires_presumed_out = input.fires_presumed_out;
  out.fires = static_cast<int>(state.burning_vertices().size());
  if (order.empty()) {
    out.status = planner::PlannerStatus::kInvalidInput;
    out.message = "no brigade with a known position";
    return out;
  }
  planner::Plan p;
  try {
    p = planner_->plan(state, deadline);
  } catch (const std::exception& e) {  // the contract says never; a library bug must not kill the cycle
    out.status = planner::PlannerStatus::kInvalidInput;
    out.message = std::string("planner threw: ") + e.what();
    return out;
  }
  out.plan_ms =
      input.build_ms + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out.status = p.status;
  out.message = p.message;
  std::unordered_map<int, int> load;  // fire vertex -> brigades kept on it
  for (std::size_t i = 0; i < order.size() && i < p.agents.size(); ++i) {
    const planner::AgentPlan& a = p.agents[i];
    out.targets[order[i]] = brigade_targets(world, order[i], a, state, load);
    const EntityId next = graph_->world()->valid(a.next_vertex) ? graph_->id_of(a.next_vertex) : 0;
    out.steps[order[i]] = PlanStep{next, a.cluster, a.fallback};
  }
  choose_scouts(world, order, out);
  const Crews crews = crews_in_range(world, order, out);
  hold_thin_attacks(world, crews, state, out);
  book_sprays(world, crews, out);
  return out;
}

}  // namespace rcrs::agent
