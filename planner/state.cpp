#include "planner/state.h"

#include <cmath>
#include <stdexcept>

namespace rcrs::planner {

namespace {

/// Empty when the optional per-vertex `values` are not given or have `n` entries that all pass `ok`, else a
/// message naming the vector and the first problem.
template <class Ok>
std::string per_vertex(const char* name, const std::vector<double>& values, std::size_t n, Ok ok,
                       const char* fault) {
  if (values.empty()) return {};
  if (values.size() != n) return std::string(name) + " has " + std::to_string(values.size()) + " entries";
  for (std::size_t v = 0; v < n; ++v) {
    if (!ok(values[v])) return std::string(name) + " of vertex " + std::to_string(v) + " " + fault;
  }
  return {};
}

}  // namespace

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
  if (!agent_commitment.empty() && agent_commitment.size() != agent_vertex.size()) {
    return "agent_commitment has " + std::to_string(agent_commitment.size()) + " entries for " +
           std::to_string(agent_vertex.size()) + " agents";
  }
  for (std::size_t i = 0; i < agent_commitment.size(); ++i) {
    if (agent_commitment[i] != -1 && !world.valid(agent_commitment[i])) {
      return "agent " + std::to_string(i) + " is committed to invalid vertex " +
             std::to_string(agent_commitment[i]);
    }
  }
  const auto non_negative = [](double x) { return x >= 0 && std::isfinite(x); };
  const auto share = [](double x) { return x >= 0 && x <= 1; };
  for (const std::string& problem :
       {per_vertex("water_need", water_need, n, non_negative, "is negative or not finite"),
        per_vertex("fire_weight", fire_weight, n, share, "is outside [0,1]"),
        per_vertex("fire_value", fire_value, n, non_negative, "is negative or not finite")}) {
    if (!problem.empty()) return problem;
  }
  if (steps_left < 0) {
    return "steps_left is negative";
  }
  return {};
}

}  // namespace rcrs::planner
