#pragma once
// Hand-made worlds and a scripted planner for the simulator tests (simulator_tests only).

#include <memory>
#include <string_view>
#include <vector>

#include "planner/planner.h"
#include "planner/world.h"

namespace rcrs::experiments::testing {

/// A square footprint of side `side_m` metres centred at (x_m, y_m).
inline std::vector<planner::PointMm> square(double x_m, double y_m, double side_m) {
  const double h = side_m * 500.0;
  const double x = x_m * 1000.0;
  const double y = y_m * 1000.0;
  return {{x - h, y - h}, {x + h, y - h}, {x + h, y + h}, {x - h, y + h}};
}

/// A building vertex at (x_m, y_m) with a 10 m square footprint.
inline planner::Vertex building(double x_m, double y_m, double area_m2, bool flammable = true) {
  planner::Vertex v;
  v.kind = planner::VertexKind::kBuilding;
  v.centroid = {x_m * 1000.0, y_m * 1000.0};
  v.area_m2 = area_m2;
  v.footprint = square(x_m, y_m, 10.0);
  v.flammable = flammable;
  return v;
}

/// A road vertex at (x_m, y_m).
inline planner::Vertex road(double x_m, double y_m) {
  planner::Vertex v;
  v.kind = planner::VertexKind::kRoad;
  v.centroid = {x_m * 1000.0, y_m * 1000.0};
  return v;
}

/// The "fork" world, drawn:
///
///        [1] A (100 m², x=0)   -- 20 m gap --   [2] B (300 m², x=30)
///          \                                   /
///           +-------------- (0) road ---------+
///
/// Vertex 0 is a road adjacent to both buildings; A and B are 20 m apart (footprint distance), so they are
/// fire neighbours for d = 50 m. Total building area 400 m².
inline std::shared_ptr<planner::World> fork_world() {
  auto w = std::make_shared<planner::World>();
  w->add_vertex(road(15, -20));
  w->add_vertex(building(0, 0, 100));
  w->add_vertex(building(30, 0, 300));
  w->add_edge(0, 1);
  w->add_edge(0, 2);
  w->compute_near_buildings(50.0);
  return w;
}

/// A planner that plays a fixed list of joint moves (one per step; "stay" once the list is exhausted) and
/// records the steps_left it was shown.
class ScriptedPlanner final : public planner::Planner {
 public:
  ScriptedPlanner(std::shared_ptr<const planner::World> world, std::vector<std::vector<int>> moves)
      : Planner("scripted", std::move(world)), moves_(std::move(moves)) {}
  std::vector<int> seen_steps_left;                ///< steps_left of every call.
  std::vector<std::vector<int>> seen_commitments;  ///< agent_commitment of every call.
  bool reading_commitments = false;                ///< What reads_commitments() says.
  /// Targets every plan gives (empty: none).
  std::vector<int> targets;
  bool reads_commitments() const override { return reading_commitments; }

 protected:
  planner::Plan solve(const planner::State& state, const planner::Deadline&) override {
    seen_steps_left.push_back(state.steps_left);
    seen_commitments.push_back(state.agent_commitment);
    planner::Plan plan;
    plan.agents.resize(static_cast<std::size_t>(state.agent_count()));
    const std::size_t t = call_++;
    for (std::size_t i = 0; i < plan.agents.size(); ++i) {
      plan.agents[i].next_vertex = t < moves_.size() ? moves_[t][i] : state.agent_vertex[i];
      if (i < targets.size() && targets[i] >= 0) plan.agents[i].targets = {targets[i]};
    }
    plan.model_size.states = 7;
    return plan;
  }

 private:
  std::vector<std::vector<int>> moves_;
  std::size_t call_ = 0;
};

}  // namespace rcrs::experiments::testing
