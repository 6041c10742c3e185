#include "agent/fire_executor.h"

#include <algorithm>
#include <limits>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

bool in_extinguish_range(const WorldModel& world, std::pair<std::int64_t, std::int64_t> from,
                         EntityId building, int max_distance) {
  const Entity* b = world.entity(building);
  if (b == nullptr || !urn::is_building_type(b->urn())) return false;
  const auto to = world.xy(building);
  if (!to) return false;
  const std::int64_t dx = from.first - to->first;
  const std::int64_t dy = from.second - to->second;
  const std::int64_t md = max_distance;
  return dx * dx + dy * dy <= md * md;
}

namespace {

FireAction spray(EntityId target, int water, const char* why) {
  FireAction a;
  a.kind = FireAction::Kind::kExtinguish;
  a.target = target;
  a.water = water;
  a.why = why;
  return a;
}

}  // namespace

FireExecutor::FireExecutor(const AreaRouter* router, FireRules rules, ExecutorSettings settings)
    : router_(router), rules_(rules), settings_(settings) {}

FireAction FireExecutor::move_along(const AreaPath& path, const char* why) {
  last_path_ = path.areas;
  FireAction a;
  a.kind = FireAction::Kind::kMove;
  a.path = path.areas;
  a.why = why;
  return a;
}

std::size_t FireExecutor::blocked_areas(int now) const {
  return static_cast<std::size_t>(std::count_if(blocked_until_.begin(), blocked_until_.end(),
                                                [now](const auto& kv) { return kv.second >= now; }));
}

void FireExecutor::note_progress(EntityId pos, std::pair<std::int64_t, std::int64_t> xy, int now) {
  const bool moved_last_cycle = last_move_at_ == now - 1 && last_path_.size() > 1;
  if (moved_last_cycle) {
    const double dx = static_cast<double>(xy.first - last_xy_.first);
    const double dy = static_cast<double>(xy.second - last_xy_.second);
    const bool still = dx * dx + dy * dy < 2000.0 * 2000.0;  // < 2 m: the move did nothing
    const bool same_area = pos == last_path_.front();
    if (same_area && (still || stuck_ > 0)) {
      ++stuck_;
      // traffic3 neither reroutes nor reports: keep the next area out of the routes for a while.
      blocked_until_[last_path_[1]] = now + settings_.block_memory;
      if (stuck_ >= settings_.trapped_after) trapped_until_ = now + settings_.trapped_cycles;
    } else {
      stuck_ = 0;
    }
  } else if (last_move_at_ != now - 1) {
    stuck_ = 0;
  }
  last_xy_ = xy;
  last_path_.clear();
}

double FireExecutor::penalty(const WorldModel& world, EntityId area) const {
  const auto it = blocked_until_.find(area);
  if (it != blocked_until_.end() && it->second >= world.now()) return std::numeric_limits<double>::infinity();
  const double c = world.blockade_cover(area);
  if (c <= 0) return 1.0;
  return c >= settings_.blocked_cover ? 50.0 : 1.0 + 10.0 * c;
}

EntityId FireExecutor::fire_in_range(const WorldModel& world, std::pair<std::int64_t, std::int64_t> xy,
                                     const std::vector<EntityId>* only, const std::vector<EntityId>* held) const {
  // The cheapest fire to put out first: lowest fieryness, then smallest total area; fresh knowledge only.
  if (only != nullptr && only->empty()) return 0;
  EntityId best = 0;
  std::pair<int, int> best_key{1 << 30, 1 << 30};
  for (const KnownFire& f : world.fires(0.0)) {
    if (f.age > 1 || !in_extinguish_range(world, xy, f.building, rules_.max_distance)) continue;
    // Seen a cycle ago and sprayed since: it may well be out already; only a fresh sighting earns water.
    if (f.age > 0 && world.sprays().water(f.building, world.now() - f.age, world.now()) > 0) continue;
    if (held != nullptr && std::binary_search(held->begin(), held->end(), f.building)) continue;
    if (only != nullptr && std::find(only->begin(), only->end(), f.building) == only->end()) continue;
    const Entity* e = world.entity(f.building);
    const std::pair<int, int> key{f.fieryness, e != nullptr ? e->total_area().value_or(0) : 0};
    if (key < best_key) {
      best_key = key;
      best = f.building;
    }
  }
  return best;
}

FireAction FireExecutor::moving(const AreaPath& path, const char* why, int now) {
  last_move_at_ = now;
  return move_along(path, why);
}

void FireExecutor::update_refill(const WorldModel& world, int water) {
  const double tank = std::max(1, rules_.tank_max);
  if (world.water_sources().empty()) {
    refilling_ = false;
  } else {
    if (water < settings_.refill_low * tank) refilling_ = true;
    if (refilling_ && water >= settings_.refill_full * tank) refilling_ = false;
  }
}

std::optional<FireAction> FireExecutor::refill(const WorldModel& world, const Here& h) {
  const auto& sources = world.water_sources();
  if (std::binary_search(sources.begin(), sources.end(), h.pos)) {
    FireAction rest;
    rest.why = "refill";
    return rest;
  }
  if (router_ != nullptr && !h.trapped) {
    if (auto p = router_->path_to_any(h.pos, sources, h.avoid)) return moving(*p, "to water source", h.now);
  }
  refilling_ = false;  // no reachable source: carry on with what is left
  return std::nullopt;
}

std::optional<FireAction> FireExecutor::approach(const WorldModel& world, const Here& h, EntityId target,
                                                 const std::vector<EntityId>& planned) {
  const auto to = *world.xy(target);
  if (!h.trapped) {
    if (auto p = router_->path_to_range(h.pos, to.first, to.second,
                                        rules_.max_distance * settings_.range_margin, h.avoid)) {
      return moving(*p, stuck_ > 0 ? "approach target (re-routed)" : "approach target", h.now);
    }
  }
  // The target cannot be reached (blocked, trapped): spray what burns within range instead (with finite water,
  // what the plan covers).
  if (h.shot <= 0) return std::nullopt;  // no water: nothing to look for in range
  if (const EntityId near = fire_in_range(world, h.xy, h.finite ? &planned : nullptr); near != 0) {
    return spray(near, h.shot, "extinguish in range (target unreachable)");
  }
  return std::nullopt;
}

std::optional<FireAction> FireExecutor::search(const WorldModel& world, const Here& h, EntityId goal) {
  if (goal == 0 || router_ == nullptr || h.trapped) return std::nullopt;
  const auto g = world.xy(goal);
  if (!g) return std::nullopt;
  auto p = router_->path_to_range(h.pos, g->first, g->second, settings_.search_range_mm, h.avoid);
  if (!p || p->areas.size() <= 1) return std::nullopt;
  return moving(*p, "search", h.now);
}

FireAction FireExecutor::act(const WorldModel& world, EntityId target, EntityId search_goal,
                             const std::vector<EntityId>& planned, const std::vector<EntityId>& held) {
  FireAction rest;
  const Entity* me = world.entity(world.self());
  const auto xy = world.xy(world.self());
  if (me == nullptr || !me->position() || !xy) {
    rest.why = "no own position";
    return rest;
  }
  Here h{*me->position(), *xy, world.now(), std::max(0, me->water().value_or(0)), 0, false, false, {}};
  note_progress(h.pos, h.xy, h.now);
  if (world.self_immobile()) {
    rest.why = "buried";  // the kernel drops every command of a buried agent
    return rest;
  }
  // Inside a blockade traffic3 does not move it at all (TrafficAgent.beginTimestep): no move is tried, and an
  // unreachable target leaves its water to the plan's fires in range.
  h.trapped = world.self_trapped() || trapped_until_ >= h.now;
  h.finite = world.water_sources().empty();
  h.avoid = [this, &world](EntityId a) { return penalty(world, a); };
  h.shot = std::min(rules_.max_sum, h.water);
  update_refill(world, h.water);
  const Entity* t = target != 0 ? world.entity(target) : nullptr;
  const bool target_ok = t != nullptr && urn::is_building_type(t->urn()) && world.xy(target).has_value();
  // A target in range gets water whenever there is some, even while refilling (refill happens whatever the
  // action, §10.3, and the last water in the tank is best spent before the trip).
  const bool in_range = target_ok && h.shot > 0 && in_extinguish_range(world, h.xy, target, rules_.max_distance);
  if (in_range && !std::binary_search(held.begin(), held.end(), target)) {
    return spray(target, h.shot, refilling_ ? "extinguish (then refill)" : "extinguish");
  }
  if (in_range) {  // held: water now would only slow the fire; wait in range for the rest of the crew
    rest.why = "hold (crew assembling)";
    return rest;
  }
  if (h.shot > 0 && !refilling_) {  // (a target in range was sprayed above)
    // An empty plan with finite water left the known fires out on purpose: none is sprayed in passing.
    const std::vector<EntityId>* only = h.finite || !planned.empty() ? &planned : nullptr;
    if (const EntityId near = fire_in_range(world, h.xy, only, &held); near != 0) {
      return spray(near, h.shot, "extinguish in range");
    }
  }
  if (refilling_) {
    if (auto a = refill(world, h)) return *a;
  }
  if (target_ok && h.water > 0 && router_ != nullptr) {
    if (auto a = approach(world, h, target, planned)) return *a;
  }
  if (auto a = search(world, h, search_goal)) return *a;
  rest.why = h.water == 0 && world.water_sources().empty() ? "tank empty" : "idle";
  return rest;
}

}  // namespace rcrs::agent
