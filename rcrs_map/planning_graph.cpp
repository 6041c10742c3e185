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

PlanningGraph PlanningGraph::build(const EntityTable& entities, const PlanningGraphOptions& options) {
  if (!(options.near_radius_m >= 0)) throw std::invalid_argument("PlanningGraph: near_radius_m must be >= 0");
  PlanningGraph g;
  g.areas_ = IdIndex::areas(entities);
  auto world = std::make_shared<planner::World>();
  for (const EntityId id : g.areas_->ids()) {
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
    world->add_vertex(std::move(v));  // vertex i is area i of the index
  }
  for (int a = 0; a < world->size(); ++a) {
    const Entity& e = *entities.find(g.id_of(a));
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
  g.stats_.vertices = g.areas_->size();
  g.world_ = std::move(world);
  return g;
}

}  // namespace rcrs::map
