#include "replay/truth_tracker.h"

#include <algorithm>

#include "rcrs_protocol/urn.h"

namespace rcrs::replay {
namespace {
namespace u = rcrs::urn;

std::vector<std::int32_t> polygon_of(const Entity& e) {
  std::vector<std::int32_t> out;
  const auto edges = e.edges();
  if (!edges.empty()) {
    out.reserve(edges.size() * 2);
    for (const Edge& ed : edges) {
      out.push_back(ed.start_x);
      out.push_back(ed.start_y);
    }
  } else if (const auto* apexes = e.get_int_list(u::prop::kApexes)) {
    out = *apexes;
  }
  return out;
}

BuildingState building_state(const Entity& e) {
  return {e.id(), e.fieryness().value_or(0), e.get_int(u::prop::kTemperature).value_or(0)};
}

HumanState human_state(const Entity& e) {
  return {e.id(), e.urn(), e.position().value_or(0), e.x().value_or(0), e.y().value_or(0),
          e.water().value_or(-1), e.get_int(u::prop::kHp).value_or(-1)};
}

Blockade blockade_of(const Entity& e) {
  Blockade b{e.id(), e.position().value_or(0), {}, e.get_int(u::prop::kRepairCost).value_or(0)};
  if (const auto* apexes = e.get_int_list(u::prop::kApexes)) b.apexes = *apexes;
  return b;
}

}  // namespace

std::vector<Area> areas_of(const EntityTable& world) {
  std::vector<Area> out;
  for (const auto& [id, e] : world.entities()) {
    if (!u::is_area_type(e.urn())) continue;
    Area a;
    a.id = id;
    a.urn = e.urn();
    a.apexes = polygon_of(e);
    a.x = e.x().value_or(0);
    a.y = e.y().value_or(0);
    a.ground_area = e.ground_area().value_or(0);
    a.total_area = e.total_area().value_or(0);
    a.floors = e.get_int(u::prop::kFloors).value_or(0);
    a.importance = e.get_int(u::prop::kImportance).value_or(1);
    a.code = e.get_int(u::prop::kBuildingCode).value_or(0);
    out.push_back(std::move(a));
  }
  std::sort(out.begin(), out.end(), [](const Area& a, const Area& b) { return a.id < b.id; });
  return out;
}

void TruthTracker::start(const EntityTable& world, Game& game) {
  game.areas = areas_of(world);
  std::vector<EntityId> ids;
  ids.reserve(world.size());
  for (const auto& [id, e] : world.entities()) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  for (EntityId id : ids) {
    const Entity& e = *world.find(id);
    if (u::is_building_type(e.urn())) {
      game.initial_buildings.push_back(buildings_[id] = building_state(e));
    } else if (u::is_human_type(e.urn())) {
      game.initial_humans.push_back(humans_[id] = human_state(e));
    } else if (e.urn() == u::entity::kBlockade) {
      game.initial_blockades.push_back(blockades_[id] = blockade_of(e));
    }
  }
}

void TruthTracker::observe(const Entity& e, Frame* f) {
  const EntityId id = e.id();
  if (u::is_building_type(e.urn())) {
    BuildingState s = building_state(e);
    auto [it, fresh] = buildings_.try_emplace(id, s);
    if (fresh || !(it->second == s)) {
      it->second = s;
      f->buildings.push_back(s);
    }
  } else if (u::is_human_type(e.urn())) {
    HumanState s = human_state(e);
    auto [it, fresh] = humans_.try_emplace(id, s);
    if (fresh || !(it->second == s)) {
      it->second = s;
      f->humans.push_back(s);
    }
  } else if (e.urn() == u::entity::kBlockade) {
    Blockade b = blockade_of(e);
    auto [it, fresh] = blockades_.try_emplace(id, b);
    if (fresh || !(it->second == b)) {
      it->second = b;
      f->blockades.push_back(std::move(b));
    }
  }
}

Frame TruthTracker::step(int time, const EntityTable& world, const ChangeSet& changes) {
  Frame f;
  f.time = time;
  std::vector<EntityId> touched;
  touched.reserve(changes.changes.size());
  for (const auto& c : changes.changes) touched.push_back(c.id);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (EntityId id : touched)
    if (const Entity* e = world.find(id)) observe(*e, &f);
  for (EntityId id : changes.deletes) {
    if (blockades_.erase(id) > 0) f.blockades_gone.push_back(id);
    humans_.erase(id);
  }
  return f;
}

}  // namespace rcrs::replay
