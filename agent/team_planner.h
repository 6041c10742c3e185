#pragma once
/// @file The bridge from one agent's world model to the planner: builds the Rescue-SPATAP state (burning
/// buildings with confidence and water need, brigade positions and water), calls `plan(state, deadline)` of
/// the configured planner and maps the dense indices back to kernel ids. With no refuge or hydrant on the
/// map the team's water is finite: fires are then ranked by building area saved per unit of water needed and
/// only those the team's remaining water can cover are planned for, with a reserve for fires that start
/// later; a fire whose need the team cannot deliver within `water_max_rounds` cycles is left alone (its
/// energy grows faster than the water removes it: the calibration's 843 m² building took 144,000 units from
/// one brigade and still burnt down). Water the team's plan has sent onto a fire since the fire was last
/// seen counts against its need: a fire whose need that water covers is presumed out and is not planned for
/// again until someone sees it burning after the water landed (a brigade sprays from up to 50 m and sees only
/// 30 m, so without this the team pours the next round onto a fire that is already out). A fire's need comes
/// from resq-fire's physics by default where the water is finite (WaterModel::kAuto, fire_growth.h): its
/// temperature when seen, grown by a share of itself per cycle by material and fieryness, the water sent
/// since applied cycle by cycle, and the water that takes it below the ignition point in the coming step.

#include <spdlog/logger.h>

#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

#include "agent/decision_log.h"
#include "agent/fire_executor.h"
#include "agent/fire_growth.h"
#include "agent/world_model.h"
#include "planner/planner.h"
#include "rcrs_map/planning_graph.h"

namespace rcrs::agent {

/// Settings of the team planner.
struct TeamPlannerSettings {
  std::string planner = "spatap_ext";         ///< Registered planner name.
  std::map<std::string, std::string> params;  ///< Planner parameter overrides.
  int horizon_cap = 0;                        ///< The planner's horizon_cap unless `params` sets it (0: its own).
  double water_per_m2_degree = 0.18;          ///< Need per m² of total area and degree of temperature.
  double water_heat_rate = 25;                ///< Degrees gained per cycle (temperature estimates).
  WaterModel water_model = WaterModel::kAuto;  ///< How a fire's need is estimated.
  double out_temperature = kIgnitionDegrees;   ///< kResq: the need takes a fire down to this temperature.
  double water_reserve = 0.1;                 ///< Finite water: share kept for fires that start later.
  double water_max_rounds = 2;                ///< A fire is fought only if deliverable within this many cycles.
  /// Finite water: a fire within this many metres of one the team cannot put out in time (0: off) ...
  double doomed_within_m = 0;
  double doomed_share = 0.25;  ///< ... keeps this share of its value (it would light again from that one).
  int young_cycles = 3;                       ///< Fires burning this long or less may use the reserve.
  bool keep_targets = true;                   ///< A brigade keeps its last target while it is still planned.
  double confidence_min = 0.15;               ///< Fires below this confidence are left out.
  int timesteps = 300;                        ///< Run length (for steps_left).
  double spread_risk_m = 20.0;                ///< Near buildings within this count as area a fire threatens.
  FireReward fire_reward = FireReward::kArea;  ///< What the planner is told putting a fire out is worth.
  int sent_memory = 10;                       ///< Cycles the plan's sprays are remembered for.
  bool concentrate = false;                   ///< Finite water: fund only fires free brigades can put out in time.
  bool presume_out = true;                    ///< Water sent since a fire was seen counts against its need.
  bool drop_empty = false;                    ///< Finite water: brigades with an empty tank are not planned.
  /// Shot sizing (water.shot need): a spray carries the crew member's share of what the fire needs, not a
  /// full max-sum shot; the need cools the fire to `shot_target` degrees, times `shot_margin`.
  bool size_shots = true;
  double shot_target = 0;     ///< Degrees the sized shots cool a fire to (0: all its energy).
  double shot_margin = 0.8;   ///< Factor on the sized need (0.8: four fifths of the fire's energy).
  double shot_min = 500;      ///< A sized shot carries at least this much water.
  /// A fire with another known fire within this many metres gets a full shot (its neighbour's radiation
  /// relights a building cooled to the need; the water left over in its store keeps it cool); 0: off.
  double shot_isolation_m = 0;
  /// The plan books each crew member's sized share as the water it sends (false: a full shot each).
  bool book_shots = true;
  int scouts = 0;                             ///< Early game: brigades sent to look where nobody has been.
  bool hold_thin = false;                     ///< Hold a fire while its crew in range is too thin to matter.
  double hold_margin = 1.5;                   ///< ... i.e. delivers less than this times the fire's growth.
  int scout_until = 15;                       ///< ... up to this cycle,
  double scout_unseen_share = 0.2;            ///< ... while at least this share of buildings is unseen.
  /// Plan from what the whole team knows alike: every brigade (this one too) where its newest report heard on
  /// the radio puts it, fire confidences and water needs in coarse steps, so brigades whose knowledge differs
  /// only in their own fresher sights plan the same team plan.
  bool common_knowledge = false;
  /// A brigade's commitment to its last target is what the team heard it spray last cycle (as with
  /// common_knowledge), the rest of the state from this agent's own knowledge.
  bool heard_commitment = false;
};

/// The planner's own word on one brigade, beyond its targets (planner::AgentPlan as kernel ids).
struct PlanStep {
  EntityId next_area = 0;  ///< The area the planner would move it to this step (its own area: stay), 0 none.
  int cluster = -1;        ///< SPATAP-Ext: the task cluster it was assigned, −1 none.
  bool fallback = false;   ///< Its entry came from the greedy fallback (the planner ran out of time for it).
};

/// The team's plan as kernel ids.
struct TeamPlan {
  planner::PlannerStatus status = planner::PlannerStatus::kApproximate;  ///< The planner's status.
  std::string message;                                                   ///< The planner's message.
  double plan_ms = 0;                                                    ///< Wall time of plan() and its state, ms.
  std::unordered_map<EntityId, std::vector<EntityId>> targets;           ///< Brigade → ordered buildings.
  std::unordered_map<EntityId, PlanStep> steps;                          ///< Brigade → next area, cluster.
  int fires = 0;                 ///< Burning buildings given to the planner.
  int fires_left_for_water = 0;  ///< Known fires left out because the finite water cannot cover them.
  int fires_hopeless = 0;        ///< Known fires left out because the team cannot deliver their need in time.
  int fires_presumed_out = 0;    ///< Known fires left out because the water sent since they were seen covers them.
  int scouts = 0;                ///< Brigades sent to search unseen parts of the map instead of a fire.
  /// Fires held this cycle, ascending: the water their crew in range can deliver now is below both their need
  /// and `hold_margin` times what they gain in a cycle, so it would only slow them; the crew waits for the rest.
  std::vector<EntityId> held;
  /// The brigade's first target, or 0.
  EntityId target_of(EntityId brigade) const;
};

/// The planner's input built from one agent's world model, with what build_state counts on the way.
struct TeamState {
  planner::State state;          ///< The Rescue-SPATAP state.
  std::vector<EntityId> order;   ///< Brigade ids in the state's agent order.
  int fires_left_for_water = 0;  ///< TeamPlan::fires_left_for_water.
  int fires_hopeless = 0;        ///< TeamPlan::fires_hopeless.
  int fires_presumed_out = 0;    ///< TeamPlan::fires_presumed_out.
  double build_ms = 0;           ///< Wall time of building it, ms (part of TeamPlan::plan_ms).
};

/// A known fire's water need this cycle, after the water sent since it was seen.
struct FireNeed {
  double need = 0;            ///< RCRS water units (at least one brigade's max-sum).
  bool presumed_out = false;  ///< The water sent since the sighting has put it out, as far as the team knows.
};

/// Plans for a set of brigades on one agent's world model.
class TeamPlanner {
 public:
  /// A planner over a shared planning graph; throws std::invalid_argument (naming planner or parameter) when
  /// the planner or a parameter is unknown.
  TeamPlanner(std::shared_ptr<const map::PlanningGraph> graph, TeamPlannerSettings settings, FireRules rules,
              std::shared_ptr<spdlog::logger> logger = nullptr);
  /// Shares the planner's memo of single-agent models with the other agents of the process.
  void share_models(std::shared_ptr<planner::ModelCache> cache) { planner_->set_model_cache(std::move(cache)); }
  /// The planner's parameters as the team set them.
  const planner::ParameterSet& planner_params() const { return planner_->params(); }
  /// Shares a memo of whole plans with the other agents of the process (planner::PlanMemo).
  void share_plans(std::shared_ptr<planner::PlanMemo> memo) { planner_->set_plan_memo(std::move(memo)); }
  /// True when the planner carries an allocation over from step to step (`dsa_distributed`): its state holds
  /// the fire every brigade last said it works on (WorldModel::said_target, at most kSaidTargetMaxAge cycles
  /// old), so each brigade says its own in its reports and plans every cycle.
  bool reads_commitments() const { return planner_->reads_commitments(); }
  /// How old a said target may be and still count as the brigade's commitment.
  static constexpr int kSaidTargetMaxAge = 3;

  /// Plans for `brigades` (those with a known position) by `deadline`; never throws.
  TeamPlan plan(const WorldModel& world, const std::vector<EntityId>& brigades,
                const planner::Deadline& deadline);
  /// The same on a state team_state() built from `world` this cycle (so a caller that looked at the state
  /// first does not build it twice).
  TeamPlan plan(const WorldModel& world, const TeamState& input, const planner::Deadline& deadline);
  /// The planner's input for `brigades` on `world` (build_state with its counts).
  TeamState team_state(const WorldModel& world, const std::vector<EntityId>& brigades) const;
  /// A plan kept from an earlier cycle brought up to this one without the planner: which fires are held and
  /// which sprays are booked follow from where the brigades are now. `state`: the one team_state() built
  /// from `world` this cycle for those brigades (the caller keyed the plan on it, so it is not built twice).
  void refresh(const WorldModel& world, const std::vector<EntityId>& brigades, const planner::State& state,
               TeamPlan& plan);

  /// The state the planner would get, and the brigade ids in its agent order (exposed for tests).
  planner::State build_state(const WorldModel& world, const std::vector<EntityId>& brigades,
                             std::vector<EntityId>& order, int& left_for_water, int* hopeless = nullptr,
                             int* presumed_out = nullptr) const;
  /// The water a known fire still needs (RCRS units), before the water sent since it was seen (the linear
  /// model).
  double water_need(const WorldModel& world, const KnownFire& fire) const;
  /// A known fire's need this cycle by the configured water model, the water sent since its sighting
  /// counted when `presume_out` is set (from the sprays heard of only, with `heard_only`).
  FireNeed need_now(const WorldModel& world, const KnownFire& fire, bool heard_only) const;
  /// Shot sizing: the water `brigade`'s spray onto `fire` should carry this cycle, its even share (with
  /// settings' margin and floor) of the water that cools the fire to settings' shot_target in the coming
  /// step, among the brigades `targets` sends onto it that stand in range now (the brigade itself counted);
  /// `max_shot` when the fire is not a known one or sizing is off.
  int shot_for(const WorldModel& world, EntityId brigade, EntityId fire, const TeamTargets* targets,
               int max_shot) const;
  /// A building's total area (its ground area, 100 m² when neither is known), at least 10 m².
  double fire_area(const WorldModel& world, EntityId building) const;
  /// The water the team's plans sent onto `building` in cycles `from` to `to` − 1: with `from` the cycle of its
  /// last sighting and `to` now, the water that sighting cannot show yet (a spray of cycle c shows in what is
  /// seen from cycle c + 1 on).
  double water_sent(EntityId building, int from, int to) const;
  /// The water sent onto `building` in cycles `from` to `to` − 1 as a fire's need counts it: per cycle, the
  /// sprays `world` heard of or, unless `heard_only`, what the team's own plans sent, whichever is more (the
  /// sum of max(world.sprays().water(b, c, c + 1), water_sent(b, c, c + 1)) over the cycles, in one walk).
  double water_since(const WorldModel& world, EntityId building, int from, int to, bool heard_only) const;

 private:
  /// A known fire the planner may get: its vertex, water need, confidence, area at stake, youth.
  struct Candidate {
    int v;
    double need;
    double weight;
    double value;
    bool young;
  };
  /// Team water, and the water the team can put on one fire per cycle.
  struct TeamWater {
    double total = 0;
    double rate = 0;
    int brigades = 0;  // brigades with water
  };
  TeamWater place_brigades(const WorldModel& world, const std::vector<EntityId>& brigades, planner::State& s,
                           std::vector<EntityId>& order) const;
  /// The knowledge `world` holds of the building at planning-graph vertex `v` (null: not a building it knows).
  const BuildingKnowledge* known_of(const WorldModel& world, int v) const;
  std::vector<Candidate> candidates(const WorldModel& world, bool finite, const TeamWater& water,
                                    int* hopeless, int* presumed_out) const;
  /// Early game, much of the map unseen: the `scouts` brigades nearest to unseen buildings (and not about
  /// to spray) drop their targets and search, so that fires burning out of sight are found while still young.
  void choose_scouts(const WorldModel& world, const std::vector<EntityId>& order, TeamPlan& plan) const;
  /// The brigades whose first target is a fire and who stand in range of it this cycle.
  struct Crew {
    std::vector<int> shots;  ///< Each member's full shot, min(tank, max-sum).
    /// What they can deliver together.
    double water() const { return std::accumulate(shots.begin(), shots.end(), 0.0); }
  };
  /// Fire → its crew within reach this cycle.
  using Crews = std::unordered_map<EntityId, Crew>;
  Crews crews_in_range(const WorldModel& world, const std::vector<EntityId>& order, const TeamPlan& plan) const;
  /// Marks the fires whose crew in range is too thin (TeamPlan::held).
  void hold_thin_attacks(const WorldModel& world, const Crews& crews, const planner::State& state,
                         TeamPlan& plan) const;
  /// Books the crews' water of the cycle, except on held fires: what their shots carry (each member's sized
  /// share, settings' book_shots; else a full shot each).
  void book_sprays(const WorldModel& world, const Crews& crews, const TeamPlan& plan);
  /// Shot sizing: one crew member's share of what `fire` needs among a crew of `crew` in range, with the
  /// settings' margin and floor; negative when sizing is off or the fire is not known (a full shot).
  double sized_share(const WorldModel& world, EntityId fire, int crew) const;
  /// Calls fn(cycle, water) for every cycle in [from, to) with water sent onto `building`, ascending (see
  /// water_since).
  template <class Fn>
  void for_each_water(const WorldModel& world, EntityId building, int from, int to, bool heard_only,
                      Fn&& fn) const;
  /// The water `fb` can spray onto `target` this cycle where this agent knows it to be: min(tank, max-sum)
  /// when it stands in range with water, else 0.
  int water_in_range(const WorldModel& world, EntityId fb, EntityId target) const;
  /// need_now() by the resq-fire model.
  FireNeed resq_need(const WorldModel& world, const KnownFire& fire, bool heard_only) const;
  /// The resq model's estimate of a known fire now, from its newest sighting and the water sent since.
  struct ResqEstimate {
    FireEstimate now;      ///< Temperature now; out once the water sent put it out.
    bool watered = false;  ///< Some water was sent since the sighting.
    Material material = Material::kWood;
    double area = 0;  ///< Total area, m².
  };
  ResqEstimate resq_estimate(const WorldModel& world, const KnownFire& fire, bool heard_only) const;
  std::vector<Candidate> fundable(std::vector<Candidate> fires, const TeamWater& water,
                                  int& left_for_water) const;
  std::vector<EntityId> brigade_targets(const WorldModel& world, EntityId brigade, const planner::AgentPlan& a,
                                        const planner::State& state, std::unordered_map<int, int>& load);

  std::shared_ptr<const map::PlanningGraph> graph_;
  // known_of(): the world's building index per planning-graph vertex, for the world it was made for.
  mutable const WorldModel* indexed_for_ = nullptr;
  mutable std::vector<int> world_index_;
  mutable std::size_t indexed_buildings_ = 0;
  TeamPlannerSettings settings_;
  FireRules rules_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<planner::Planner> planner_;
  std::unordered_map<EntityId, EntityId> last_target_;  // brigade -> its first target in the last plan
  std::unordered_map<EntityId, std::map<int, double>> sent_;  // building -> cycle -> water the plan sent
};

}  // namespace rcrs::agent
