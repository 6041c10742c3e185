#pragma once
/// @file Search when no fire is known: the searching brigades spread over the map and visit the buildings
/// nobody has covered yet (or covered longest ago), instead of walking at random. Every brigade runs the same
/// greedy spread over the team (ascending id: each takes the nearest uncovered building not within `spread`
/// of a goal already taken), so the team's goals agree without talking; a brigade keeps its own goal until
/// the goal is covered.

#include <unordered_map>
#include <vector>

#include "agent/world_model.h"

namespace rcrs::agent {

/// Settings of the search.
struct SearchSettings {
  double spread_mm = 60000;  ///< Goals of different brigades are kept at least this far apart.
  int stale_after = 40;      ///< A building covered longer ago than this (cycles) is worth covering again.
};

/// Chooses search goals for the team.
class SearchPlanner {
 public:
  /// A planner with settings.
  explicit SearchPlanner(SearchSettings settings = {}) : settings_(settings) {}

  /// Goals (building ids) for every searcher, by the spread rule; searchers are brigade ids.
  std::unordered_map<EntityId, EntityId> goals(const WorldModel& world,
                                               std::vector<EntityId> searchers) const;
  /// This agent's goal among `searchers` (must contain world.self()); sticky until covered. 0 = none.
  EntityId goal_for_self(const WorldModel& world, const std::vector<EntityId>& searchers);

  /// True when a building should still be visited.
  bool uncovered(const WorldModel& world, EntityId building) const;

 private:
  /// uncovered() of a building last covered at `covered_at` (WorldModel::coverage()).
  bool stale(const WorldModel& world, int covered_at) const;

  SearchSettings settings_;
  EntityId current_ = 0;
};

}  // namespace rcrs::agent
