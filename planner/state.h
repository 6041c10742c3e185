#pragma once
/// @file The Rescue-SPATAP planning state: a value type the agent (or the simulator) builds every cycle.
///
/// Contract: all per-vertex vectors are indexed by the World's dense vertex index and have `world.size()`
/// entries (the optional ones may instead be empty, meaning "not known"). `burning[v]` is 1 for a building in
/// the paper's `burning` state (RCRS fieryness 1-3), 0 otherwise (roads are always 0). `water_need[v]` is the
/// water (RCRS units) building v still needs to be put out (0 or empty: unknown; the paper's variant ignores
/// it). `fire_weight[v]` in [0,1] is the planner's confidence that v really burns (stale reports; empty: all
/// 1): it scales v's reward in the planners, never the dynamics. `fire_value[v]` > 0 is the area (m²) putting v
/// out now saves (what the fire itself has left to lose and what it threatens; empty, or 0 at v: v's own area):
/// the planners' reward for v is weight × value, and the dynamics never see it. `agent_water[i]` is agent i's tank (empty:
/// unknown; carried for execution, planners do not use it). `agent_commitment[i]` is the fire vertex agent i
/// last said it works on (−1: it said none, or nothing was heard; empty: not known for anyone): only planners
/// that carry an allocation over from step to step read it (`dsa_distributed`). `steps_left` > 0 tells
/// finite-horizon planners (Optimal) how many steps the episode still has. `cycle` only labels log lines.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "planner/world.h"

namespace rcrs::planner {

/// One decision point: fires, agents, water.
struct State {
  std::vector<int> agent_vertex;      ///< Vertex each agent stands on (agent i = entry i).
  std::vector<std::uint8_t> burning;  ///< Per vertex: 1 = burning building, 0 = no fire.
  std::vector<double> agent_water;    ///< Optional per agent: water in the tank.
  std::vector<double> water_need;     ///< Optional per vertex: water still needed to put it out.
  std::vector<double> fire_weight;    ///< Optional per vertex: confidence in [0,1] that it burns.
  std::vector<double> fire_value;     ///< Optional per vertex: area (m²) saved by putting it out now.
  std::vector<int> agent_commitment;  ///< Optional per agent: the fire vertex it last said it works on, −1.
  int steps_left = 0;                 ///< Steps left in the episode, 0 = unknown.
  int cycle = 0;                      ///< Cycle / step number, for log lines only.

  /// A state with the given agents and burning buildings (other fields empty).
  static State make(const World& world, std::vector<int> agents, std::span<const int> burning_vertices);
  /// Number of agents.
  int agent_count() const { return static_cast<int>(agent_vertex.size()); }
  /// True when v burns.
  bool is_burning(int v) const { return burning[static_cast<std::size_t>(v)] != 0; }
  /// All burning vertices, ascending.
  std::vector<int> burning_vertices() const;
  /// Water need of v (0 when unknown).
  double need(int v) const { return water_need.empty() ? 0.0 : water_need[static_cast<std::size_t>(v)]; }
  /// Fire confidence of v (1 when unknown).
  double weight(int v) const { return fire_weight.empty() ? 1.0 : fire_weight[static_cast<std::size_t>(v)]; }
  /// The area (m²) putting v out saves: fire_value[v] when given and positive, else v's own area.
  double value(const World& world, int v) const {
    const double given = fire_value.empty() ? 0.0 : fire_value[static_cast<std::size_t>(v)];
    return given > 0 ? given : world.vertex(v).area_m2;
  }
  /// Empty when the state is consistent with `world`, else a message naming the first problem.
  std::string validate(const World& world) const;
};

}  // namespace rcrs::planner
