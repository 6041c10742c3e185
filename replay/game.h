#pragma once
/// @file What a replay shows, whatever it was read from: the map's areas, the truth step by step as deltas
/// (buildings' fieryness and temperature, agents' position and water, blockades, the actions the kernel
/// received), the score per step, and the team's decisions per cycle.
///
/// Frame semantics: frame 0 is the world before step 1; frame t (1..T) is the truth after the kernel applied
/// step t's simulator updates; the actions of frame t are the commands agents sent at step t, and the
/// decisions of frame t are those of cycle t (taken on the sense of step t, i.e. on frame t−1's world).

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::replay {

/// Bad input: the message names the file and the record (or line). Tools exit 2 on it.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One area of the map: its polygon and its static facts.
struct Area {
  EntityId id = 0;                   ///< Entity id (= GML face id).
  std::int32_t urn = 0;              ///< Entity type (Building, Refuge, Road, Hydrant, ...).
  std::vector<std::int32_t> apexes{};  ///< Polygon x0, y0, x1, y1, ... in mm.
  std::int32_t x = 0;                ///< Centroid X, mm.
  std::int32_t y = 0;                ///< Centroid Y, mm.
  std::int32_t ground_area = 0;      ///< BUILDING_AREA_GROUND, m² (buildings).
  std::int32_t total_area = 0;       ///< BUILDING_AREA_TOTAL, m² (buildings).
  std::int32_t floors = 0;           ///< FLOORS (buildings).
  std::int32_t importance = 1;       ///< IMPORTANCE (buildings).
  std::int32_t code = 0;             ///< BUILDING_CODE (buildings).
};

/// A building's changing state.
struct BuildingState {
  EntityId id = 0;          ///< Building id.
  int fieryness = 0;        ///< 0..8.
  int temperature = 0;      ///< °C, truncated.
  bool operator==(const BuildingState&) const = default;
};

/// A human's (agent's or civilian's) changing state.
struct HumanState {
  EntityId id = 0;         ///< Entity id.
  std::int32_t urn = 0;    ///< FireBrigade, FireStation is not a human; PoliceForce, AmbulanceTeam, Civilian.
  EntityId position = 0;   ///< POSITION (an area id).
  std::int32_t x = 0;      ///< X, mm.
  std::int32_t y = 0;      ///< Y, mm.
  int water = -1;          ///< WATER_QUANTITY, −1 when it has none.
  int hp = -1;             ///< HP, −1 when unknown.
  bool operator==(const HumanState&) const = default;
};

/// A blockade on a road.
struct Blockade {
  EntityId id = 0;                   ///< Entity id.
  EntityId position = 0;             ///< The road.
  std::vector<std::int32_t> apexes{};  ///< Polygon, mm.
  int repair_cost = 0;               ///< REPAIR_COST.
  bool operator==(const Blockade&) const = default;
};

/// A command an agent sent (only those the page draws).
struct Action {
  EntityId agent = 0;    ///< Sender.
  std::string kind{};      ///< "extinguish", "move", "clear", "rescue", "rest", ...
  EntityId target = 0;   ///< Building (extinguish) or last area of the path (move), 0 otherwise.
  int water = 0;         ///< Extinguish water.
};

/// One step's changes against the frame before.
struct Frame {
  int time = 0;                            ///< The step, 1..T.
  std::vector<BuildingState> buildings{};    ///< Buildings whose state changed.
  std::vector<HumanState> humans{};          ///< Humans whose state changed (or that appeared).
  std::vector<Blockade> blockades{};         ///< Blockades created or changed.
  std::vector<EntityId> blockades_gone{};    ///< Blockades removed.
  std::vector<Action> actions{};             ///< Commands of this step.
  std::optional<double> score{};             ///< Score after this step, when known.
};

/// One agent's decision in one cycle (agent/decision_log.h's JSON line, the fields the page uses).
struct Decision {
  int cycle = 0;                                      ///< Cycle.
  EntityId agent = 0;                                 ///< Agent.
  std::string role{};                                   ///< "brigade" or "station".
  std::string mode{};                                   ///< "assigned", "decentralised", "centre", ...
  std::string action{};                                 ///< "rest", "move", "extinguish".
  EntityId target = 0;                                ///< The action's target (extinguish) or 0.
  std::string why{};                                    ///< The executor's reason.
  std::map<EntityId, std::vector<EntityId>> targets{};  ///< Brigade → targets (own plan or the station's).
  std::optional<std::vector<EntityId>> believed_fires{};  ///< Buildings believed burning, when logged.
  std::optional<int> water{};                           ///< Own tank, when logged.
  std::optional<EntityId> position{};                   ///< Own area, when logged.
};

/// A whole game.
struct Game {
  std::string source{};                    ///< What it was read from (file names).
  std::string kind{};                      ///< "rcrs-server kernel log" or "mini kernel record".
  std::string score_source{};              ///< Where the score curve comes from ("" = none).
  std::vector<Area> areas{};               ///< Every road and building, ascending id.
  std::vector<BuildingState> initial_buildings{};  ///< Frame 0 of every building.
  std::vector<HumanState> initial_humans{};        ///< Frame 0 of every human.
  std::vector<Blockade> initial_blockades{};       ///< Frame 0's blockades.
  std::vector<Frame> frames{};             ///< Frames 1..T (frames[t − 1] is step t).
  std::vector<Decision> decisions{};       ///< Every decision line, in file order.
  std::string decisions_source{};          ///< The decision log(s) read ("" = none).
};

}  // namespace rcrs::replay
