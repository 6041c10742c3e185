#include "rcrs_map/planning_graph.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rcrs_protocol/urn.h"

namespace rcrs::map {

namespace {

bool is_centre(std::int32_t t) {
  namespace ent = urn::entity;
  return t == ent::kRefuge || t == ent::kFireStation || t == ent::kPoliceOffice || t == ent::kAmbulanceCentre;
}

}  // namespace

int PlanningGraph::index_of(EntityId id) const {
  const auto it = index_.find(id);
  return it == index_.end() ? -1 : it->second;
}

PlanningGraph PlanningGraph::build(const EntityTable& entities, const PlanningGraphOptions& options) {
  if (!(options.near_radius_m >= 0)) throw std::invalid_argument("PlanningGraph: near_radius_m must be >= 0");
  PlanningGraph g;
  for (const auto& [id, e] : entities.entities()) {
    if (urn::is_area_type(e.urn())) g.ids_.push_back(id);
  }
  std::sort(g.ids_.begin(), g.ids_.end());
  g.index_.reserve(g.ids_.size());
  auto world = std::make_shared<planner::World>();
  for (EntityId id : g.ids_) {
    const Entity& e = *entities.find(id);
    const auto x = e.x();
    const auto y = e.y();
    if (!x || !y) throw std::invalid_argument("PlanningGraph: area " + std::to_string(id) + " has no X/Y");
    planner::Vertex v;
    v.centroid = {static_cast<double>(*x), static_cast<double>(*y)};
    if (urn::is_building_type(e.urn())) {
      v.kind = planner::VertexKind::kBuilding;
      v.area_m2 = e.total_area().value_or(e.ground_area().value_or(0));
      if (v.area_m2 < 0) v.area_m2 = 0;
      v.flammable = options.centres_flammable || !is_centre(e.urn());
      for (const Edge& edge : e.edges()) {
        v.footprint.push_back({static_cast<double>(edge.start_x), static_cast<double>(edge.start_y)});
      }
      ++g.stats_.buildings;
    }
    g.index_.emplace(id, world->add_vertex(std::move(v)));
  }
  for (int a = 0; a < world->size(); ++a) {
    const Entity& e = *entities.find(g.ids_[static_cast<std::size_t>(a)]);
    for (const Edge& edge : e.edges()) {
      if (!edge.passable()) continue;
      const int b = g.index_of(edge.neighbour);
      if (b < 0 || b == a) {
        ++g.stats_.dangling_neighbours;
        continue;
      }
      if (world->adjacent(a, b)) continue;
      world->add_edge(a, b, std::max(1.0, world->centroid_distance_mm(a, b)));
      ++g.stats_.edges;
    }
  }
  world->compute_near_buildings(options.near_radius_m);
  g.stats_.vertices = g.ids_.size();
  g.world_ = std::move(world);
  return g;
}

}  // namespace rcrs::map
