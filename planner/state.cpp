#include "planner/state.h"

#include <cmath>
#include <stdexcept>

namespace rcrs::planner {

State State::make(const World& world, std::vector<int> agents, std::span<const int> burning_vertices) {
  State s;
  s.agent_vertex = std::move(agents);
  s.burning.assign(static_cast<std::size_t>(world.size()), 0);
  for (int v : burning_vertices) {
    if (!world.valid(v) || !world.is_building(v)) {
      throw std::invalid_argument("State::make: burning vertex " + std::to_string(v) + " is not a building");
    }
    s.burning[static_cast<std::size_t>(v)] = 1;
  }
  return s;
}

std::vector<int> State::burning_vertices() const {
  std::vector<int> out;
  for (std::size_t v = 0; v < burning.size(); ++v) {
    if (burning[v]) {
      out.push_back(static_cast<int>(v));
    }
  }
  return out;
}

std::string State::validate(const World& world) const {
  const auto n = static_cast<std::size_t>(world.size());
  if (burning.size() != n) {
    return "burning has " + std::to_string(burning.size()) + " entries, world has " + std::to_string(n) +
           " vertices";
  }
  for (std::size_t i = 0; i < agent_vertex.size(); ++i) {
    if (!world.valid(agent_vertex[i])) {
      return "agent " + std::to_string(i) + " stands on invalid vertex " + std::to_string(agent_vertex[i]);
    }
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (burning[v] && !world.is_building(static_cast<int>(v))) {
      return "road vertex " + std::to_string(v) + " burns";
    }
  }
  if (!agent_water.empty() && agent_water.size() != agent_vertex.size()) {
    return "agent_water has " + std::to_string(agent_water.size()) + " entries for " +
           std::to_string(agent_vertex.size()) + " agents";
  }
  if (!water_need.empty()) {
    if (water_need.size() != n) {
      return "water_need has " + std::to_string(water_need.size()) + " entries";
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (!(water_need[v] >= 0) || !std::isfinite(water_need[v])) {
        return "water_need of vertex " + std::to_string(v) + " is negative or not finite";
      }
    }
  }
  if (!fire_weight.empty()) {
    if (fire_weight.size() != n) {
      return "fire_weight has " + std::to_string(fire_weight.size()) + " entries";
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (!(fire_weight[v] >= 0 && fire_weight[v] <= 1)) {
        return "fire_weight of vertex " + std::to_string(v) + " is outside [0,1]";
      }
    }
  }
  if (!fire_value.empty()) {
    if (fire_value.size() != n) {
      return "fire_value has " + std::to_string(fire_value.size()) + " entries";
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (!(fire_value[v] >= 0) || !std::isfinite(fire_value[v])) {
        return "fire_value of vertex " + std::to_string(v) + " is negative or not finite";
      }
    }
  }
  if (steps_left < 0) {
    return "steps_left is negative";
  }
  return {};
}

}  // namespace rcrs::planner
