#pragma once
/// @file One agent's world model: the entity table of KAConnectOK merged with every KASense (§7.4), plus what
/// the agent knows beyond its own eyes: per building the last observed fieryness and when it was observed (by
/// itself or a reporting team mate), the brigades' last known positions and water, and a confidence in each
/// fire that decays with the age of the information.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "agent/spray_log.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// What the agent knows about one building.
struct BuildingKnowledge {
  int fieryness = 0;       ///< Last known fieryness (0 when never observed).
  int observed_at = -1;    ///< Cycle of the observation this knowledge comes from; −1 never.
  int self_seen_at = -1;   ///< Last cycle this agent saw it itself; −1 never.
  int burning_since = -1;  ///< First cycle of the current burning spell, −1 when not burning.
  int changed_at = -1;     ///< Cycle of the last own observation that changed the fieryness.
  int temperature = -1;    ///< Last known TEMPERATURE (−1 never known).
  int temperature_at = -1; ///< Cycle of that temperature.
  /// The newest observation of it heard on the radio, this agent's own reports included (what the team as a
  /// whole knows; heard_at −1: none heard): fieryness, cycle, temperature (−1 unknown) and the first
  /// observation cycle of its current burning spell as heard (−1 when not burning).
  int heard_fieryness = 0;
  int heard_at = -1;
  int heard_temperature = -1;
  int heard_since = -1;
  /// True when the last known fieryness is 1..3.
  bool burning() const { return fieryness >= 1 && fieryness <= 3; }
  /// True when the newest heard fieryness is 1..3.
  bool heard_burning() const { return heard_fieryness >= 1 && heard_fieryness <= 3; }
};

/// What the agent knows about one fire brigade.
struct BrigadeKnowledge {
  EntityId position = 0;  ///< Area.
  int water = 0;          ///< Tank.
  int observed_at = -1;   ///< Cycle of the information.
  int buriedness = 0;     ///< BURIEDNESS last seen or reported (> 0: the kernel drops all its commands).
  int hp = 10000;         ///< HP last seen (0: dead).
  /// The area of the brigade's newest report heard on the radio, its own included (what the team as a whole
  /// knows of where it is; 0: none heard yet), and the report's cycle.
  EntityId heard_position = 0;
  int heard_at = -1;
  /// True when it is trapped inside a blockade with no fire in its range (its own finding, or its report's):
  /// it can do nothing for the team, so the team plans without it.
  bool out_of_play = false;
  /// The fire it last said it works on (its report's `target`; for the agent itself, what it noted with
  /// note_own_target) and the cycle it said so (−1: never).
  EntityId said_target = 0;
  int said_at = -1;
  /// True when the brigade can act (not buried, not dead).
  bool can_act() const { return buriedness <= 0 && hp > 0; }
  /// True when the team plans for it: it can act and is not out of play.
  bool in_play() const { return can_act() && !out_of_play; }
};

/// A burning building as the planner should see it.
struct KnownFire {
  EntityId building = 0;  ///< Building id.
  int fieryness = 1;      ///< 1..3.
  int age = 0;            ///< Cycles since the observation.
  int burning_for = 0;    ///< Cycles it is known to have burnt.
  double confidence = 1;  ///< 0..1, decaying with age.
  int temperature = -1;   ///< Last known temperature (−1 unknown).
  int temperature_age = 0;  ///< Cycles since that temperature was known.
};

/// A team mate's observation of one building (how it reached this agent is not the model's business).
struct BuildingSighting {
  EntityId building = 0;  ///< Building id.
  int fieryness = 0;      ///< 0..8 as seen.
  int seen_at = 0;        ///< Cycle of the observation.
  int temperature = -1;   ///< TEMPERATURE seen (−1: not known).
};

/// What a team mate tells at its cycle `time`: where it is, its water, whether it can act, what it saw.
struct TeammateReport {
  int time = 0;                             ///< The team mate's cycle.
  EntityId position = 0;                    ///< Its area.
  int water = 0;                            ///< Its tank.
  bool immobile = false;                    ///< Buried or dead: plan without it.
  std::vector<BuildingSighting> sightings;  ///< Buildings it saw.
  Spray sprayed;                            ///< What it sprayed at `time` (building 0: nothing).
  bool out_of_play = false;                 ///< Trapped with no fire in range: plan without it.
  bool says_target = false;                 ///< It says which fire it works on:
  EntityId target = 0;                      ///< ... this one (0: none).
};

/// Settings of the knowledge bookkeeping.
/// The buildings in view of each area's centre, as indices into the world model's building order: a pure
/// function of the map and the view range, so the agents of one process on one map share it (every agent
/// would otherwise find the same lists for every area its team mates report from). Thread-safe.
class AreaViews {
 public:
  /// The list of `area` at `range_mm`, made by `compute` on the first call for them (under the lock, so it
  /// is made once); the reference stays valid while this object lives.
  template <typename F>
  const std::vector<std::size_t>& get(double range_mm, EntityId area, F&& compute) {
    const std::lock_guard lock(mutex_);
    auto& of_range = views_[range_mm];
    auto it = of_range.find(area);
    if (it == of_range.end()) {
      it = of_range.emplace(area, compute()).first;
      ++computed_;
    }
    return it->second;
  }
  /// Lists made so far.
  std::size_t computed() const {
    const std::lock_guard lock(mutex_);
    return computed_;
  }

 private:
  mutable std::mutex mutex_;
  std::map<double, std::unordered_map<EntityId, std::vector<std::size_t>>> views_;
  std::size_t computed_ = 0;
};

struct WorldModelSettings {
  int report_max_age = 40;             ///< Fire knowledge older than this is dropped.
  double confidence_half_life = 12.0;  ///< Cycles for the confidence to halve.
  double view_range_mm = 30000;        ///< Range used to mark buildings around a reporter as covered.
};

/// The world as one agent knows it.
class WorldModel {
 public:
  /// An empty model.
  WorldModel() = default;
  /// Builds the model from KAConnectOK's entities for agent `self`.
  WorldModel(EntityId self, const std::vector<Entity>& entities, WorldModelSettings settings = {});

  /// Merges a KASense change set of cycle `time`: the entity table (§7.4), then the observations.
  void apply_sense(int time, const ChangeSet& changes);
  /// Merges what fire brigade `sender` told at cycle `now`; a report from the future, from a non-brigade or
  /// from this agent itself is ignored, and so is information older than the model's.
  void apply_teammate(EntityId sender, const TeammateReport& report, int now);
  /// Merges the sightings a fire station relayed at cycle `now` (what the team told it; its position and
  /// water mean nothing); from the future or older than the model's: ignored.
  void apply_relay(const TeammateReport& report, int now);
  /// This agent's own report came back on the radio (the kernel delivers a subscriber its own message): what
  /// the others heard of its position and of the buildings it reported, for the common view
  /// (common_fires()); its own knowledge stays as it is.
  void apply_own_report(const TeammateReport& report, int now);

  /// The agent's own id.
  EntityId self() const { return self_; }
  /// The current cycle (of the last sense).
  int now() const { return now_; }
  /// The entity table.
  const EntityTable& table() const { return table_; }
  /// The entity, or nullptr.
  const Entity* entity(EntityId id) const { return table_.find(id); }
  /// An entity's (x, y) in mm, when defined.
  std::optional<std::pair<std::int64_t, std::int64_t>> xy(EntityId id) const;

  /// Every building id (the building family), ascending.
  const std::vector<EntityId>& buildings() const { return buildings_; }
  /// Refuges and hydrants (where a tank refills), ascending.
  const std::vector<EntityId>& water_sources() const { return water_sources_; }
  /// Fire brigade ids, ascending.
  const std::vector<EntityId>& brigades() const { return brigades_; }
  /// Fire station ids, ascending.
  const std::vector<EntityId>& stations() const { return stations_; }
  /// Knowledge of one building, or nullptr for non-buildings.
  const BuildingKnowledge* building(EntityId id) const;
  /// A building's index in buildings() (and known_buildings(), coverage()), or none for non-buildings.
  std::optional<std::size_t> index_of(EntityId building) const;
  /// The knowledge of the building at `index` of buildings() (no look-up by id); null when out of range.
  const BuildingKnowledge* building_at(std::size_t index) const {
    return index < known_.size() ? &known_[index] : nullptr;
  }
  /// Knowledge of every building, in the order of buildings(): `known_buildings()[i]` is
  /// `*building(buildings()[i])`, for a walk over all buildings without a look-up per building.
  const std::vector<BuildingKnowledge>& known_buildings() const { return known_; }
  /// Per building, in the order of buildings(): the last cycle this agent or a team mate was close enough to
  /// see it (search coverage), −1 never. Kept apart from the knowledge, as every team mate's report of every
  /// cycle updates it (so the reports' marks wait until coverage is asked for: most cycles nobody asks).
  const std::vector<int>& coverage() const;
  /// Takes the areas' view lists from `views`, shared with the process's other agents on this map (they must
  /// have been built from the same entities: the lists are indices into the building order); a model built
  /// from entities starts with lists of its own.
  void share_area_views(std::shared_ptr<AreaViews> views) { area_views_ = std::move(views); }
  /// Knowledge of one brigade, or nullptr.
  const BrigadeKnowledge* brigade(EntityId id) const;

  /// The brigades the team plans for, as far as this agent knows (not buried, not dead, not out of play),
  /// ascending.
  std::vector<EntityId> active_brigades() const;
  /// True when this agent itself is buried or dead (its commands would all be dropped).
  bool self_immobile() const;
  /// True when this brigade stands inside one of the blockades of its own road (its position within a
  /// blockade's apexes, as traffic3 tests it at the start of every step): the traffic simulator does not move
  /// it until the blockade is cleared, but it can still spray what burns in range. It stays in the team's
  /// plan while a fire is within its range (the plan's fires there are its to spray), else the agent notes it
  /// out of play (set_self_out_of_play).
  bool self_trapped() const { return self_trapped_; }
  /// Notes whether this brigade is out of play (trapped with no fire in its range, as the agent finds it
  /// with the kernel's extinguish range): the team's plans leave it out while it is, its own included.
  void set_self_out_of_play(bool out);
  /// True when this brigade noted itself out of play.
  bool self_out_of_play() const;
  /// Share (0..1) of a road's area covered by the blockades this agent knows of; 0 for other areas.
  double blockade_cover(EntityId area) const;
  /// Roads with at least one known blockade.
  std::size_t blocked_road_count() const { return cover_.size(); }

  /// Confidence (0..1) in the building's last known state, by its age.
  double confidence(EntityId building) const;
  /// The burning buildings with confidence ≥ `min_confidence`, by id.
  std::vector<KnownFire> fires(double min_confidence) const;
  /// Building `b` as fires() would list it, without walking every building; none when it is not there.
  std::optional<KnownFire> fire(EntityId b, double min_confidence) const;
  /// The fires as the team knows them alike: a building some report heard on the radio (this agent's own
  /// included) told of as that newest heard observation says; one never heard of as this agent knows it (a
  /// fresh sight not reported yet). Brigades that heard the same reports get the same list.
  std::vector<KnownFire> common_fires(double min_confidence) const;
  /// The newest heard fieryness of a building, or the own when none was heard (0: nothing known).
  int common_fieryness(EntityId building) const;
  /// The team's recent sprays as this agent knows them (its own, noted by the agent, and reported ones).
  const SprayLog& sprays() const { return sprays_; }
  /// Notes this agent's own spray of the current cycle.
  void note_own_spray(Spray spray) { sprays_.note(self_, now_, spray); }
  /// Notes the fire this agent works on this cycle (0: none), as its report will say it.
  void note_own_target(EntityId building);
  /// The fire `brigade` last said it works on, if it said so at most `max_age` cycles ago and the fire is a
  /// building of the map (0 otherwise).
  EntityId said_target(EntityId brigade, int max_age) const;

 private:
  /// Notes `buildings` as seen (covered) at `time`.
  void mark_covered(const std::vector<EntityId>& buildings, int time);
  /// mark_covered at the centre of `area` (a teammate's reported position), from the area's buildings in
  /// view, found once per area and kept (the map does not change). Noted now, marked by flush_cover().
  void mark_covered_at(EntityId area, int time);
  /// Marks the areas noted by mark_covered_at (each area once, at its newest time: marks are maxima, so
  /// their order does not matter).
  void flush_cover() const;
  /// The buildings within view range of (x, y).
  std::vector<EntityId> in_view(std::int64_t x, std::int64_t y) const;
  void observe(EntityId b, int fieryness, int time, bool own, int temperature = -1);
  /// Folds a heard observation into the building's common view (newer than the heard one only).
  void note_heard(EntityId b, int fieryness, int time, int temperature);
  /// A teammate's or a station's sightings into the model: each is heard, and observed when newer than the
  /// model's.
  void merge_sightings(const TeammateReport& report);
  /// Folds a heard report's position into a brigade's common view (newer or as new only).
  static void hear_position(BrigadeKnowledge& k, const TeammateReport& report);
  /// Building `b` as a fire from this agent's own knowledge `k`, if it is one (burning, recent, confident).
  std::optional<KnownFire> own_fire(EntityId b, const BuildingKnowledge& k, double min_confidence) const;
  double confidence_of(const BuildingKnowledge& k) const;  // confidence() of knowledge at hand
  void observe_brigade(EntityId fb, const Entity& e, int time);
  void update_cover(EntityId road);
  /// Sets self_trapped() from the agent's position and the blockades of the road it stands on.
  void update_self_trapped();

  EntityId self_ = 0;
  int now_ = 0;
  WorldModelSettings settings_;
  EntityTable table_;
  std::vector<EntityId> buildings_;
  std::vector<EntityId> water_sources_;
  std::vector<EntityId> brigades_;
  std::vector<EntityId> stations_;
  BuildingKnowledge* known(EntityId b);  // building() for changing it

  std::vector<BuildingKnowledge> known_;                // per building, in the order of buildings_
  mutable std::vector<int> covered_;                    // coverage(), in the order of buildings_
  mutable std::vector<std::pair<EntityId, int>> pending_cover_;  // (area, time) noted, not yet marked
  std::unordered_map<EntityId, std::size_t> known_at_;  // building -> index into buildings_ and known_
  std::unordered_map<EntityId, BrigadeKnowledge> brigade_known_;
  SprayLog sprays_;
  static constexpr int kSprayMemory = 20;  // cycles of sprays kept
  static constexpr std::size_t kPendingCoverMax = 4096;  // noted covers marked at the latest at this many
  std::unordered_map<EntityId, double> cover_;  // roads with known blockades -> covered share
  bool self_trapped_ = false;                   // self_trapped(), set by update_self_trapped()
  // Coarse grid of buildings for "covered" marking (cell = view range).
  std::unordered_map<std::int64_t, std::vector<EntityId>> grid_;
  std::int64_t cell_ = 30000;
  std::shared_ptr<AreaViews> area_views_;  // mark_covered_at's lists, into covered_ (share_area_views)
};

/// Straight-line distance between two points, mm.
double distance_mm(std::pair<std::int64_t, std::int64_t> a, std::pair<std::int64_t, std::int64_t> b);

}  // namespace rcrs::agent
