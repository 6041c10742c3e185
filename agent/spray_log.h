#pragma once
/// @file What water the team has put on which building lately, as one agent knows it: its own sprays and
/// those its team mates report by radio. A brigade sprays from up to 50 m but sees only 30 m, so the effect of
/// a spray often goes unseen for a while; the team planner counts this water against a fire's need until
/// someone sees the fire again (team_planner.h).

#include <map>
#include <optional>
#include <utility>

#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// One brigade's spray: the building and the water.
struct Spray {
  EntityId building = 0;  ///< Building sprayed.
  int water = 0;          ///< Water sent (RCRS units).
  bool operator==(const Spray&) const = default;
};

/// The recent sprays of the team, one per brigade and cycle.
class SprayLog {
 public:
  /// Notes that `brigade` sprayed `water` onto `building` at `cycle` (a later note of the same brigade and
  /// cycle replaces the earlier one); non-positive water or a zero building is ignored.
  void note(EntityId brigade, int cycle, Spray spray);
  /// The water put on `building` in cycles `from` to `to` − 1.
  double water(EntityId building, int from, int to) const;
  /// Calls `f(cycle, water)` for each cycle from `from` to `to` − 1 in which water was put on `building`,
  /// ascending: one walk instead of a water() look-up per cycle.
  template <typename F>
  void for_each_cycle(EntityId building, int from, int to, F&& f) const {
    for (auto it = water_.lower_bound({building, from});
         it != water_.end() && it->first.first == building && it->first.second < to; ++it) {
      f(it->first.second, static_cast<double>(it->second));
    }
  }
  /// What `brigade` sprayed at `cycle`, if anything is known.
  std::optional<Spray> of(EntityId brigade, int cycle) const;
  /// Forgets the sprays of cycles before `cycle`.
  void forget_before(int cycle);
  /// Sprays held.
  std::size_t size() const { return sprays_.size(); }

 private:
  void add(EntityId building, int cycle, int water);  // into water_ (removes a sum that reaches 0)

  std::map<std::pair<int, EntityId>, Spray> sprays_;  // (cycle, brigade) -> spray
  std::map<std::pair<EntityId, int>, long> water_;     // (building, cycle) -> water, the sum of sprays_
};

}  // namespace rcrs::agent
