#pragma once
/// @file Turning a ground-truth entity table, step by step, into a Game's areas, frame 0 and per-step deltas.

#include <unordered_map>

#include "replay/game.h"

namespace rcrs::replay {

/// The areas (roads, buildings, with their polygon from EDGES or APEXES) of an entity table, ascending id.
std::vector<Area> areas_of(const EntityTable& world);

/// Follows the truth and writes only what changed.
class TruthTracker {
 public:
  /// Fills `game.areas`, `initial_buildings`, `initial_humans`, `initial_blockades` from the world before
  /// step 1.
  void start(const EntityTable& world, Game& game);
  /// The frame of step `time`: the state of every entity `changes` touched (or deleted) that differs from
  /// the frame before. `world` already has `changes` applied.
  Frame step(int time, const EntityTable& world, const ChangeSet& changes);

 private:
  void observe(const Entity& e, Frame* frame);
  std::unordered_map<EntityId, BuildingState> buildings_;
  std::unordered_map<EntityId, HumanState> humans_;
  std::unordered_map<EntityId, Blockade> blockades_;
};

}  // namespace rcrs::replay
