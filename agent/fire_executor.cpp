#include "agent/fire_executor.h"

#include <algorithm>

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

FireExecutor::FireExecutor(const AreaRouter* router, FireRules rules, ExecutorSettings settings)
    : router_(router), rules_(rules), settings_(settings) {}

FireAction FireExecutor::move_along(const AreaPath& path, const char* why) const {
  FireAction a;
  a.kind = FireAction::Kind::kMove;
  a.path = path.areas;
  a.why = why;
  return a;
}

FireAction FireExecutor::act(const WorldModel& world, EntityId target, EntityId search_goal) {
  FireAction rest;
  const Entity* me = world.entity(world.self());
  const auto xy = world.xy(world.self());
  if (me == nullptr || !me->position() || !xy) {
    rest.why = "no own position";
    return rest;
  }
  const EntityId pos = *me->position();
  const int water = std::max(0, me->water().value_or(0));
  const auto& sources = world.water_sources();
  const bool at_source = std::binary_search(sources.begin(), sources.end(), pos);
  const double tank = std::max(1, rules_.tank_max);

  if (sources.empty()) {
    refilling_ = false;
  } else {
    if (water < settings_.refill_low * tank) refilling_ = true;
    if (refilling_ && water >= settings_.refill_full * tank) refilling_ = false;
  }

  const Entity* t = target != 0 ? world.entity(target) : nullptr;
  const bool target_ok = t != nullptr && urn::is_building_type(t->urn()) && world.xy(target).has_value();
  const int shot = std::min(rules_.max_sum, water);
  // A target in range gets water whenever there is some, even while refilling (refill happens whatever the
  // action, §10.3, and the last water in the tank is best spent before the trip).
  if (target_ok && shot > 0 && in_extinguish_range(world, *xy, target, rules_.max_distance)) {
    FireAction a;
    a.kind = FireAction::Kind::kExtinguish;
    a.target = target;
    a.water = shot;
    a.why = refilling_ ? "extinguish (then refill)" : "extinguish";
    return a;
  }
  if (refilling_) {
    if (at_source) {
      rest.why = "refill";
      return rest;
    }
    if (router_ != nullptr) {
      if (auto p = router_->path_to_any(pos, sources)) return move_along(*p, "to water source");
    }
    refilling_ = false;  // no reachable source: carry on with what is left
  }
  if (target_ok && water > 0 && router_ != nullptr) {
    const auto to = *world.xy(target);
    if (auto p =
            router_->path_to_range(pos, to.first, to.second, rules_.max_distance * settings_.range_margin)) {
      return move_along(*p, "approach target");
    }
  }
  if (search_goal != 0 && router_ != nullptr) {
    if (const auto g = world.xy(search_goal)) {
      if (auto p = router_->path_to_range(pos, g->first, g->second, settings_.search_range_mm)) {
        if (p->areas.size() > 1) return move_along(*p, "search");
      }
    }
  }
  rest.why = water == 0 && sources.empty() ? "tank empty" : "idle";
  return rest;
}

}  // namespace rcrs::agent
