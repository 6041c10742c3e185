#pragma once
/// @file What the agents of one process share: the settings, the decision log, one planning graph, router and
/// radio codec per map (built once, not once per agent), the cycle's planning budget and the think-time
/// statistics of the team. All of it is safe to use from the agents of several threads.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

#include "agent/agent_config.h"
#include "agent/area_router.h"
#include "agent/decision_log.h"
#include "agent/radio_codec.h"
#include "agent/world_model.h"
#include "planner/model_cache.h"
#include "planner/plan_memo.h"
#include "planner/planner.h"
#include "rcrs_map/planning_graph.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// The static structures of one map, shared read-only by every agent on it.
struct MapData {
  std::shared_ptr<const map::PlanningGraph> graph;  ///< Planner world and id ↔ index maps.
  AreaRouter router;                           ///< Paths for AKMove.
  RadioCodec codec;                            ///< The team's radio codec.
  /// The planners' memo of single-agent models, one for every agent of the process on this map (a pure
  /// function of the graph and the planner's inputs: sharing it shares no agent's perception).
  std::shared_ptr<planner::ModelCache> models;
  /// The planners' memo of whole plans (plan_memo.h), one for every agent of the process on this map: a plan
  /// comes back only for a state exactly equal to the caller's own, so it shares no agent's perception.
  std::shared_ptr<planner::PlanMemo> plans;
  /// The buildings in view of each area, found once for every agent of the process on this map (a pure
  /// function of the map and the view range).
  std::shared_ptr<AreaViews> views;
};

/// Builds MapData once per map (keyed by the sorted area and brigade ids) for all agents of a process.
class MapCache {
 public:
  /// The data for this world (built on first use).
  std::shared_ptr<const MapData> get(const EntityTable& world, double building_penalty, double near_radius_m);
  /// Maps built so far.
  std::size_t builds() const;
  /// The planners' model memos of every map, summed.
  planner::ModelCacheStats model_stats() const;
  /// The planners' plan memos of every map, summed.
  planner::PlanMemoStats plan_stats() const;

 private:
  mutable std::mutex mutex_;  // guards everything below (agents connect on several threads)
  std::map<std::uint64_t, std::shared_ptr<const MapData>> cache_;
  std::size_t builds_ = 0;
};

/// The static world once per process (issue 11): the entities of the first KAConnectOK by id; a later
/// agent's entity equal to the kept one is replaced by a copy of it, which shares its properties (Entity is
/// copy-on-write), so the map's geometry (edges, apexes, neighbours) is held once however many agents the
/// process connects. Sharing is by equal content only: an entity an agent saw differently (its own brigade,
/// say) stays as its own KAConnectOK gave it, and any later change an agent makes copies the entity for that
/// agent alone, so no agent reads another's perception.
class SharedEntities {
 public:
  /// Replaces every entity of `entities` that equals the kept one of its id by a copy of that one; keeps
  /// those of ids not seen before. Returns how many were replaced.
  std::size_t share(std::vector<Entity>& entities);
  /// Entities kept.
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;  // guards kept_ (agents connect on several threads)
  std::unordered_map<EntityId, Entity> kept_;
};

/// The time one cycle took this process (CycleBudget::times).
struct CycleTimes {
  double handling_ms = 0;  ///< Summed over the agents' handlings (each agent's sense to its commands).
  /// Wall time during which at least one agent was handling: the team's think time as the kernel waits for
  /// it. Equal to handling_ms on one thread; less when the agents handle on several (`team.threads`).
  double busy_ms = 0;
  /// The CPU time of the agents' handlings summed (each handling's own thread's CPU time): handling_ms but
  /// the time a handling's thread waited for a core (on a machine the kernel and its simulators share, most
  /// of the difference is the kernel's threads running while ours waits).
  double cpu_ms = 0;
};

/// Splits one cycle's planning budget over the agents of a process that plan in that cycle. The budget is
/// charged with this process's own handling time only: the time the kernel takes between the senses of one
/// cycle is not ours to spend, and charging it made a plan's outcome depend on the kernel's timing (the same
/// game scored 0.845 and 0.619). An agent's handling runs from begin() to end() on one thread; the agents of
/// a process may handle on several threads at once (`team.threads`), and then their handlings are charged
/// summed, so the budget binds as it does on one thread. An agent's planner's deadline is a share of what the
/// cycle has left. Thread-safe.
class CycleBudget {
 public:
  /// Total planning share per cycle (ms) and the number of agents that will plan per cycle.
  void configure(double budget_ms, int planners);
  /// The calling thread's agent starts handling its sense of cycle `t` (the first one of a cycle starts a new
  /// budget).
  void begin(int t);
  /// The calling thread's handling (begun by begin()) has finished: its time is charged to the cycle and
  /// returned (ms; 0 when no handling was running on this thread).
  double end();
  /// The deadline for the next planner in cycle `t` (call just before planning).
  planner::Deadline next(int t);
  /// True when cycle `t`'s budget is spent: planning now would only delay the cycle's commands.
  bool exhausted(int t) const;
  /// The cycle's budget in ms.
  double budget_ms() const;
  /// Handling time charged to cycle `t` so far, ms (the handlings running now included).
  double spent_ms(int t) const;
  /// What every cycle took, by cycle.
  std::map<int, CycleTimes> times() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Running {
    std::thread::id thread;
    Clock::time_point since;
    double cpu_since_ms = 0;  // the thread's CPU time then (thread_cpu_ms())
  };
  void begin_locked(int t, Clock::time_point now, double cpu_ms);
  double spent_locked(int t, Clock::time_point now) const;

  mutable std::mutex mutex_;  // guards everything below
  double budget_ms_ = 500;
  int planners_ = 1;
  int cycle_ = -1;
  int used_ = 0;
  double charged_ms_ = 0;          // finished handlings of cycle_
  std::vector<Running> running_;   // the handlings in progress, one per thread at most
  Clock::time_point busy_since_;   // when running_ last became non-empty
  Clock::time_point busy_until_;   // when running_ last became empty
  int busy_cycle_ = -1;            // the cycle of the handling that opened the busy spell
  std::map<int, CycleTimes> times_;
};

/// Everything the agents of one process share.
struct TeamContext {
  AgentSettings settings;                    ///< From config file and flags.
  std::shared_ptr<DecisionLog> decisions;    ///< May be null (no decision log).
  MapCache maps;                             ///< Per-map structures.
  SharedEntities initial_world;              ///< The KAConnectOK entities, shared when equal.
  CycleBudget budget;                        ///< The planning budget of each cycle.
  int planning_agents = 1;                   ///< Agents of this process that run the planner each cycle.
  /// Set by the first agent that reads the kernel's radio, which logs it once for the process.
  std::atomic<bool> radio_logged{false};
};

}  // namespace rcrs::agent
