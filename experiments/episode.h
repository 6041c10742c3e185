#pragma once
/// @file The Rescue-SPATAP simulator: one episode of a planner over a graph world (paper.md, "The model").
///
/// Each step t = 0..horizon-1: the planner sees the state (with `steps_left = horizon - t`) and returns one
/// move per agent; an invalid move (planner bug or kInvalidInput) is replaced by "stay" and counted; the
/// dynamics (planner/dynamics.h: move, extinguish where an agent stands, spread with p per burning building
/// within d) give the next state; the step's reward is the no-fire share of the building area of the next
/// state. The episode's score is the paper's "average reward per step": the mean of the horizon step rewards.
/// Fire draws come from an engine seeded by `fire_seed` alone, so every planner of a scenario meets the same
/// random numbers as long as its moves lead to the same fire candidates (common random numbers).

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "planner/dynamics.h"
#include "planner/planner.h"
#include "planner/state.h"
#include "planner/world.h"

namespace rcrs::experiments {

/// How one episode runs.
struct EpisodeConfig {
  int horizon = 20;             ///< Steps per episode (paper Table 1: 20).
  std::uint64_t fire_seed = 1;  ///< Seed of the fire-spread draws.
  /// Planning budget per step; zero = no deadline (results then do not depend on the machine's speed).
  std::chrono::microseconds plan_budget{0};
  bool record_steps = false;  ///< Keep one StepRecord per step in the result.
};

/// What happened in one step.
struct StepRecord {
  int step = 0;                     ///< 0-based step.
  double reward = 0;                ///< Reward of the state after the step.
  double plan_ms = 0;               ///< Wall-clock time of the plan() call, ms.
  planner::ModelSize model_size;    ///< Model the planner solved in that call.
  planner::PlannerStatus status{};  ///< The planner's status.
  int burning = 0;                  ///< Burning buildings after the step.
};

/// The outcome of one episode.
struct EpisodeResult {
  double average_reward = 0;            ///< Mean step reward over the horizon (the paper's measure).
  double total_reward = 0;              ///< Sum of the step rewards.
  int steps = 0;                        ///< Steps run (= horizon).
  double plan_ms_total = 0;             ///< Sum of plan() wall-clock times, ms.
  double plan_ms_max = 0;               ///< Slowest plan() call, ms.
  std::int64_t model_states_total = 0;  ///< Sum over steps of ModelSize::states.
  int invalid_moves = 0;                ///< Agent moves the simulator had to replace by "stay".
  int timeouts = 0;                     ///< Steps whose plan() returned kTimeout.
  int invalid_input = 0;                ///< Steps whose plan() returned kInvalidInput.
  int final_burning = 0;                ///< Burning buildings at the end.
  /// Plan::expected_value of the first step (Optimal: expected total reward of the episode), NaN otherwise.
  double first_expected_value = 0;
  std::vector<StepRecord> records;  ///< Per step, when EpisodeConfig::record_steps.
  planner::State final_state;       ///< The last state.
};

/// Runs episodes of planners over one world under one fire model.
class Simulator {
 public:
  /// Throws std::invalid_argument when the world is null or the fire model does not fit it.
  Simulator(std::shared_ptr<const planner::World> world, planner::FireModel fire = {});

  /// The world.
  const planner::World& world() const { return dynamics_.world(); }
  /// The shared world.
  const std::shared_ptr<const planner::World>& world_ptr() const { return world_; }
  /// The dynamics (transition and reward).
  const planner::Dynamics& dynamics() const { return dynamics_; }

  /// Runs one episode from `initial` (throws std::invalid_argument when `initial` does not fit the world or
  /// the planner is for another world; what goes wrong inside the run is counted in the result, never
  /// thrown).
  EpisodeResult run(planner::Planner& planner, const planner::State& initial,
                    const EpisodeConfig& config) const;

 private:
  std::shared_ptr<const planner::World> world_;
  planner::Dynamics dynamics_;
};

}  // namespace rcrs::experiments
