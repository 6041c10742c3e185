#pragma once
/// @file The socket-free core of the mini kernel: ground truth, agents, the step of rcrs-protocol.md §6.2
/// (hearing, perception, command filters, commands), the fire model, tanks and refill (§10), communication
/// (§11) and the building-damage score (§12). The TCP side (kernel_server.h) only moves messages.

#include <spdlog/logger.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mini_kernel/java_random.h"
#include "mini_kernel/kernel_comms.h"
#include "mini_kernel/kernel_config.h"
#include "mini_kernel/kernel_counters.h"
#include "mini_kernel/kernel_fire_model.h"
#include "mini_kernel/kernel_geometry.h"
#include "mini_kernel/kernel_resq_fire.h"
#include "rcrs_protocol/entity.h"
#include "rcrs_protocol/messages.h"

namespace rcrs::kernel {

/// A command as received on the connection of agent `from`, in arrival order.
struct KernelCommand {
  EntityId from = 0;  ///< The agent controlled by the connection it came in on.
  Message command;    ///< The decoded command.
};

/// One controllable entity.
struct AgentSlot {
  EntityId id = 0;       ///< Entity id.
  std::int32_t urn = 0;  ///< FireBrigade 4364 or FireStation 4360 (or another agent type).
  bool claimed = false;  ///< Handed out to a connection.
};

/// The world a run starts from.
struct KernelScenario {
  EntityTable world;              ///< Ground truth (areas, humans; hidden building properties set).
  std::vector<AgentSlot> agents;  ///< Controllable entities in scenario order (brigades, then stations).
  std::vector<EntityId> fires;    ///< Buildings ignited at step 1.
  /// The real kernel's random generator after the GIS's draws (the radio's noise draws from it); empty for a
  /// scenario not loaded from a map folder, whose noise then draws from the engine's own seeded generator.
  std::optional<JavaMersenneTwister> kernel_random;
};

/// Loads `dir/map.gml` + `dir/scenario.xml` (via the agent map importer) into a KernelScenario: brigades get
/// new ids, stations keep their building's id; tanks are filled to fire.tank.maximum. Throws on bad files.
KernelScenario load_kernel_scenario(const std::filesystem::path& dir, const KernelConfig& config);

/// Sets the floors (and, with a third column, the BUILDING_CODE: 0 wood, 1 steel, 2 concrete) of the buildings
/// a CSV lists (`building,floors[,code]` per line; `#` comments and a header line allowed) and their
/// TOTAL_AREA to ground area x floors. The stock GIS draws every building's floors and code at random
/// (gis.map.floor-placement.random, gis.map.building-code-placement.random, seeded by random.seed), so a
/// map's buildings in the real kernel differ from its GML's; the real fire simulator logs the ones it got
/// (scripts/real-buildings reads them). Returns the number of buildings set. Throws std::runtime_error naming
/// the file and line for an unreadable file, a malformed line, an id that is not a building of `world`,
/// floors outside 1..100 or a code outside 0..2; then nothing of the world is changed.
int apply_buildings(EntityTable& world, const std::filesystem::path& csv);

/// Parameters the engine reads from the config.
struct EngineOptions {
  int ignore_until = 3;          ///< kernel.agents.ignoreuntil.
  int max_sum = 3000;            ///< fire.extinguish.max-sum.
  int max_distance = 50000;      ///< fire.extinguish.max-distance, mm.
  int tank_maximum = 15000;      ///< fire.tank.maximum.
  int refill_rate = 1500;        ///< fire.tank.refill_rate.
  int hydrant_rate = 400;        ///< fire.tank.refill_hydrant_rate.
  double los_range = 30000;      ///< perception.los.max-distance, mm.
  int los_rays = 72;             ///< perception.los.ray-count.
  int precision_hp = 1000;       ///< perception.los.precision.hp.
  int precision_damage = 50;     ///< perception.los.precision.damage.
  double move_per_step = 40000;  ///< kernel-move.distance-per-step, mm (calibration: ~40 m/step).
  std::uint64_t seed = 1;        ///< random.seed (fire jitter and comms noise).
  /// Reads the keys named above from `config`.
  static EngineOptions from_config(const KernelConfig& config);
};

/// What one step did (also accumulated in counters()).
struct StepReport {
  int time = 0;                   ///< The step.
  int commands = 0;               ///< Commands received for it.
  int accepted_actions = 0;       ///< Actions that passed the filters.
  int extinguishes_accepted = 0;  ///< AKExtinguish accepted by §10.1.
  int moves = 0;                  ///< Valid moves.
  int burning = 0;                ///< Buildings with fieryness 1..3 after the step.
  double score = 0;               ///< Building-damage score after the step.
};

/// The mini kernel's simulation.
class KernelEngine {
 public:
  /// A run over `scenario` with `config` (also the fire model's `fire-model.*` keys); logger may be null.
  KernelEngine(KernelScenario scenario, const KernelConfig& config,
               std::shared_ptr<spdlog::logger> logger = {});

  // ---- connecting (§5.1, §6.1) ----
  /// The first unclaimed entity of the first requested type that has one (scenario order), now claimed;
  /// nullopt means "No more agents".
  std::optional<EntityId> claim(const std::vector<std::int32_t>& requested_types);
  /// Returns a claimed entity to the pool (its connection failed before acknowledging).
  void release(EntityId id);
  /// The KAConnectOK content for `agent` (§7.2: hidden properties hidden, civilians left out, own entity
  /// complete) and the filtered config (§9).
  KAConnectOK connect_ok(EntityId agent, std::int32_t request_id) const;
  /// Every controllable entity.
  const std::vector<AgentSlot>& agents() const { return agents_; }
  /// The filtered agent config (§9) with the actual counts.
  Config agent_config() const;

  // ---- stepping (§6.2) ----
  /// Starts step t (= time() + 1): the comms model processes the previous step's filtered Subscribe/Speak.
  void begin_step();
  /// The KASense of step time() for `agent` (§7.3 line-of-sight-style snapshot, hearing of the last step).
  KASense sense(EntityId agent) const;
  /// Ends step time(): filters (§6.2.4) and applies the commands, refills, runs the fire model, scores.
  StepReport end_step(const std::vector<KernelCommand>& commands);
  /// The current step (0 before the first begin_step()).
  int time() const { return time_; }

  // ---- results ----
  /// The building-damage score (§12) of the current ground truth.
  double score() const;
  /// The score after every finished step (index 0 = step 1).
  const std::vector<double>& scores() const { return scores_; }
  /// Rejected commands by reason.
  RejectCounters& counters() { return counters_; }
  /// Rejected commands by reason.
  const RejectCounters& counters() const { return counters_; }
  /// The ground truth.
  const EntityTable& world() const { return world_; }
  /// The fire model.
  const FireSimulation& fire() const { return *fire_; }
  /// The area geometry.
  const KernelGeometry& geometry() const { return geometry_; }
  /// The options in use.
  const EngineOptions& options() const { return options_; }
  /// An agent's radio subscriptions.
  std::vector<std::int32_t> subscriptions(EntityId id) const { return comms_.subscriptions(id); }
  /// Sets a brigade's water (tests).
  void set_water(EntityId brigade, int water);
  /// Places a human at an area's centroid (tests).
  void place(EntityId human, EntityId area);

 private:
  // The steps of sense(): a building's change as an agent sees it, the visible areas, the visible humans,
  // the agent itself.
  EntityChange building_change(const Entity& b, EntityId my_area) const;
  void sense_areas(EntityId agent, double x, double y, EntityId my_area, KASense& s) const;
  void sense_humans(EntityId agent, double x, double y, EntityId my_area, KASense& s) const;
  EntityChange self_change(const Entity& me) const;
  // The steps of end_step(): the actions accepted (the rest counted as rejected, comms queued), applied.
  std::vector<const Message*> accept_commands(const std::vector<KernelCommand>& commands);
  void apply_actions(const std::vector<const Message*>& actions, StepReport& rep);
  bool apply_extinguish(const AKExtinguish& e);
  void apply_move(const AKMove& m);
  void apply_rescue(const AKRescue& r);
  void refill();
  void sync_buildings();
  std::vector<CommsParticipant> participants() const;

  EntityTable world_;
  std::vector<AgentSlot> agents_;
  std::vector<EntityId> fires_;
  KernelConfig config_;
  EngineOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  KernelGeometry geometry_;
  std::unique_ptr<FireSimulation> fire_;
  CommsModel comms_;
  RejectCounters counters_;
  AgentCounts counts_;
  std::vector<EntityId> humans_;  // every human, ascending
  int time_ = 0;
  std::vector<AKSubscribe> pending_subscribes_;
  std::vector<AKSpeak> pending_speaks_;
  std::map<EntityId, std::vector<AKSpeak>> hearing_;
  std::map<EntityId, int> water_used_;
  std::map<EntityId, std::vector<std::int32_t>> moved_history_;  // this step's POSITION_HISTORY
  std::vector<double> scores_;
};

/// The building-damage score of §12 over a world: Σ(total area × importance × factor(fieryness)) /
/// Σ(total area × importance) over buildings with a defined total area (1 when there are none).
double building_damage_score(const EntityTable& world);

}  // namespace rcrs::kernel
