#include "agent/plan_key.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "agent/world_model.h"

namespace rcrs::agent {

namespace {

/// Straight-line distance between two vertices' centroids, mm.
double centroid_mm(const planner::World& w, int a, int b) {
  const auto& pa = w.vertex(a).centroid;
  const auto& pb = w.vertex(b).centroid;
  return std::hypot(pa.x - pb.x, pa.y - pb.y);
}

std::string id_text(EntityId id) { return std::to_string(id); }

}  // namespace

PlanKey PlanKey::of(const planner::State& state, const std::vector<EntityId>& order,
                    const map::PlanningGraph& graph, const WorldModel& world, const PlanKeySettings& settings) {
  PlanKey k;
  k.brigades = order;
  for (std::size_t i = 0; i < order.size() && i < state.agent_vertex.size(); ++i) {
    k.areas.push_back(graph.id_of(state.agent_vertex[i]));
    const double water = i < state.agent_water.size() ? state.agent_water[i] : 0.0;
    k.refilling.push_back(water < settings.refill_below);
  }
  const double per = std::max(1.0, settings.max_sum);
  for (const int v : state.burning_vertices()) {
    KeyFire f;
    f.building = graph.id_of(v);
    const BuildingKnowledge* b = world.building(f.building);
    f.fieryness = b != nullptr ? b->fieryness : 0;
    const auto brigades = static_cast<unsigned>(std::clamp(std::ceil(state.need(v) / per), 1.0, 1e6));
    f.need_band = static_cast<int>(std::bit_width(brigades));
    const double w = std::clamp(state.weight(v), 1e-6, 1.0);
    f.weight_band = static_cast<int>(std::floor(-std::log2(w)));
    k.fires.push_back(f);
  }
  std::sort(k.fires.begin(), k.fires.end(),
            [](const KeyFire& a, const KeyFire& b) { return a.building < b.building; });
  return k;
}

std::string plan_change(const PlanKey& kept, const PlanKey& now,
                        const std::unordered_map<EntityId, EntityId>& first_target,
                        const map::PlanningGraph& graph, const PlanKeySettings& settings) {
  if (kept.brigades != now.brigades) return "the brigades planned for changed";
  if (kept.fires.size() != now.fires.size()) return "a fire is new or gone";
  for (std::size_t i = 0; i < kept.fires.size(); ++i) {
    const KeyFire& a = kept.fires[i];
    const KeyFire& b = now.fires[i];
    if (a.building != b.building) return "a fire is new or gone (" + id_text(b.building) + ")";
    if (a.fieryness != b.fieryness) return "fire " + id_text(a.building) + " changed fieryness";
    if (a.need_band != b.need_band) return "fire " + id_text(a.building) + " needs other brigades";
    if (a.weight_band != b.weight_band) return "fire " + id_text(a.building) + " lost confidence";
  }
  const planner::World& w = *graph.world();
  for (std::size_t i = 0; i < now.brigades.size(); ++i) {
    if (kept.refilling[i] != now.refilling[i]) return "brigade " + id_text(now.brigades[i]) + " refilling changed";
    if (kept.areas[i] == now.areas[i] || now.refilling[i]) continue;
    const auto t = first_target.find(now.brigades[i]);
    if (t == first_target.end() || t->second == 0) continue;  // the plan had no fire for it
    const int target = graph.index_of(t->second);
    const int from = graph.index_of(kept.areas[i]);
    const int at = graph.index_of(now.areas[i]);
    if (target < 0 || from < 0 || at < 0) return "brigade " + id_text(now.brigades[i]) + " left the map";
    // Along its route: no farther from its target than where the plan left it (within the slack).
    if (centroid_mm(w, at, target) > centroid_mm(w, from, target) + settings.slack_mm) {
      return "brigade " + id_text(now.brigades[i]) + " moved off its route";
    }
  }
  return {};
}

bool concerns_self(const PlanKey& kept, const PlanKey& now, EntityId self,
                   const std::unordered_map<EntityId, EntityId>& first_target) {
  const auto slot = [&](const PlanKey& k) {
    const auto it = std::find(k.brigades.begin(), k.brigades.end(), self);
    return it == k.brigades.end() ? -1 : static_cast<int>(it - k.brigades.begin());
  };
  const int was = slot(kept);
  const int is = slot(now);
  if (was < 0 || is < 0) return true;
  if (kept.refilling[static_cast<std::size_t>(was)] != now.refilling[static_cast<std::size_t>(is)]) return true;
  const auto planned = [&](EntityId b) {
    return std::any_of(now.fires.begin(), now.fires.end(), [b](const KeyFire& f) { return f.building == b; });
  };
  const auto t = first_target.find(self);
  const EntityId target = t == first_target.end() ? 0 : t->second;
  if (target != 0) return !planned(target);
  // Without a fire: a new one concerns it.
  return std::any_of(now.fires.begin(), now.fires.end(), [&](const KeyFire& f) {
    return std::none_of(kept.fires.begin(), kept.fires.end(),
                        [&](const KeyFire& g) { return g.building == f.building; });
  });
}

int plan_interval(int configured, std::size_t brigades) {
  if (configured >= 1) return configured;
  return brigades > 16 ? 2 : 1;
}

int centre_plan_interval(int configured, int team_interval, std::size_t brigades) {
  if (configured >= 1) return configured;
  return brigades > 16 ? 4 : std::max(1, team_interval);
}

}  // namespace rcrs::agent
