#pragma once
/// @file The paper's experiments over the Rescue-SPATAP simulator (paper.md, "The paper's experiments"):
/// Table 1 (optimality), scalability, state space, and the SPATAP-Ext ablation.
///
/// Every experiment is a batch: scenarios (district, ignitions, agent positions) x planners x samples, one
/// episode each. Scenarios are drawn sequentially from the root seed; the episodes then run on a thread pool,
/// one job per (scenario, planner) with its own planner instance that plays the samples in order. Every
/// random stream is derived from (root seed, indices) (seed_sequence.h), and each job writes its own result
/// slots, so the results do not depend on the thread count or on scheduling. Planning has no deadline by
/// default, so the rewards do not depend on the machine's speed either (the timing columns do).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/dynamics.h"
#include "planner/state.h"
#include "planner/world.h"
#include "experiments/csv_table.h"
#include "experiments/parallel_runner.h"

namespace rcrs::experiments {

/// A named map world to sample districts from.
struct MapWorld {
  std::string name;                             ///< Short name ("test", "sakae", "gen-a", ...).
  std::shared_ptr<const planner::World> world;  ///< The whole map's graph world.
};

/// A planner of a batch: a column label, the registry name and parameter overrides.
struct PlannerSpec {
  std::string label;                             ///< Column label in the CSVs ("spatap_ext", "no_pruning").
  std::string name;                              ///< Registry name.
  std::map<std::string, std::string> overrides;  ///< Parameter overrides (name -> value string).
};

/// One sampled scenario: a district and its initial state.
struct ExperimentScenario {
  int index = 0;                                ///< Position in the batch.
  std::string map;                              ///< Map it was cut from.
  int district = 0;                             ///< District number within that map.
  std::shared_ptr<const planner::World> world;  ///< The district's world.
  planner::State initial;                       ///< Ignitions burning, agents placed.
};

/// How scenarios are drawn.
struct ScenarioSpec {
  int buildings = 8;  ///< Buildings per district (paper Table 1: 8).
  int ignitions = 3;  ///< Burning buildings at the start (paper: 3).
  int agents = 2;     ///< Agents (paper Table 1: 2).
  int per_map = 10;   ///< Districts per map (paper: 10 from each of 5 maps).
};

/// Draws `spec.per_map` scenarios from each map that has at least `spec.buildings` buildings, in map order
/// (throws std::invalid_argument when no map is large enough). District k of map m uses the streams
/// derive_seed(seed, {District|Scenario, m, k, spec.buildings}).
std::vector<ExperimentScenario> sample_scenarios(const std::vector<MapWorld>& maps, const ScenarioSpec& spec,
                                                 std::uint64_t seed);

/// How a batch runs.
struct BatchConfig {
  int horizon = 20;                          ///< Steps per episode.
  int samples = 100;                         ///< Episodes per (scenario, planner).
  planner::FireModel fire;                   ///< d and p.
  std::uint64_t seed = 1;                    ///< Root seed (fire draws and planner seeds).
  unsigned threads = 0;                      ///< Worker threads (0 = all cores).
  std::chrono::microseconds plan_budget{0};  ///< Per-step planning budget, 0 = none.
  bool record_steps = false;                 ///< Keep per-step records (state-space experiment).
  ProgressFn progress;                       ///< Called after each finished job.
};

/// One episode's numbers.
struct EpisodeRow {
  int scenario = 0;              ///< Scenario index.
  int planner = 0;               ///< Index into the batch's planners.
  int sample = 0;                ///< Sample number.
  double average_reward = 0;     ///< Average reward per step.
  double plan_ms_mean = 0;       ///< Mean plan() time per step, ms.
  double plan_ms_max = 0;        ///< Slowest plan() call, ms.
  double model_states_mean = 0;  ///< Mean ModelSize::states per step.
  int invalid_moves = 0;         ///< Moves replaced by "stay".
  int timeouts = 0;              ///< Steps that timed out.
  int invalid_input = 0;         ///< Steps with kInvalidInput.
  int final_burning = 0;         ///< Burning buildings at the end.
  double expected_value = 0;     ///< Optimal's expected total reward from the initial state (NaN otherwise).
  std::vector<std::int64_t> step_model_states;  ///< Per step, when record_steps.
  std::vector<double> step_rewards;             ///< Per step, when record_steps.
};

/// The episodes of a batch, indexed [(scenario * planners + planner) * samples + sample].
struct BatchResult {
  std::vector<PlannerSpec> planners;  ///< The batch's planners.
  int scenarios = 0;                  ///< Scenario count.
  int samples = 0;                    ///< Samples per (scenario, planner).
  std::vector<EpisodeRow> rows;       ///< All episodes.
  double seconds = 0;                 ///< Whole-batch wall-clock time.
  /// The row of (scenario, planner, sample).
  const EpisodeRow& at(int scenario, int planner, int sample) const;
};

/// Seed of the fire draws of (scenario, sample): shared by every planner (common random numbers).
std::uint64_t fire_seed(std::uint64_t root, int scenario, int sample);
/// Seed parameter of the planner instance of (scenario, planner), in [0, 2^31).
std::int64_t planner_seed(std::uint64_t root, int scenario, int planner);

/// Runs every (scenario, planner, sample) episode. Throws std::invalid_argument naming a bad planner spec
/// before any episode runs.
BatchResult run_batch(const std::vector<ExperimentScenario>& scenarios,
                      const std::vector<PlannerSpec>& planners, const BatchConfig& config);

/// Mean and sample standard deviation of a list (sd 0 for fewer than 2 values).
struct MeanSd {
  double mean = 0;  ///< Mean.
  double sd = 0;    ///< Sample standard deviation.
  int n = 0;        ///< Count.
};
/// Mean and sd of values.
MeanSd mean_sd(const std::vector<double>& values);

/// One planner's line of a summary.
struct PlannerSummary {
  std::string label;             ///< Planner label.
  MeanSd reward;                 ///< Average reward per step over all episodes.
  double sd_scenario_means = 0;  ///< sd of the per-scenario mean rewards.
  double pct_of_reference = 0;   ///< 100 * mean / reference planner's mean (NaN without reference).
  double plan_ms_mean = 0;       ///< Mean plan() time per step, ms.
  double model_states_mean = 0;  ///< Mean model size per step.
  int invalid_moves = 0;         ///< Total moves replaced by "stay".
  int timeouts = 0;              ///< Total timed-out steps.
  int invalid_input = 0;         ///< Total kInvalidInput steps.
};

/// Per-planner summary; `reference` (a label, e.g. "optimal") gives the percentage column.
std::vector<PlannerSummary> summarize(const BatchResult& batch, const std::string& reference);

/// The paper's Table 1 planners (labels = registry names: random, sa, greedy, spatap, spatap_ext, optimal),
/// with the paper's settings (k, horizon, d, p; one agent per target for Greedy and SPATAP-Ext), and the DCOP
/// allocators of RMASBench (dcop_greedy, dsa, max_sum, binary_max_sum; one agent per target too), and DSA
/// as brigades run it over the radio (dsa_distributed: one round a step from the last step's targets).
std::vector<PlannerSpec> table1_planners(const planner::FireModel& fire, int horizon, int k = 3);
/// The SPATAP-Ext ablation: full, then each approximation switched off in turn, then all off.
std::vector<PlannerSpec> ablation_planners(int k = 3, int fixed_horizon = 20);

/// Episode CSV: scenario, map, district, planner, sample, average_reward, plan_ms_mean, plan_ms_max,
/// model_states_mean, invalid_moves, timeouts, invalid_input, final_burning, expected_value, vertices,
/// buildings.
CsvTable episodes_csv(const BatchResult& batch, const std::vector<ExperimentScenario>& scenarios);
/// Summary CSV: planner, episodes, mean, sd, sd_scenario_means, <pct_column>, plan_ms_mean,
/// model_states_mean, invalid_moves, timeouts, invalid_input.
CsvTable summary_csv(const std::vector<PlannerSummary>& summary, const std::string& pct_column);
/// Table 1 printed like the paper's: one column per planner, mean ± sd, then % of optimal.
std::string format_table1(const std::vector<PlannerSummary>& summary);

}  // namespace rcrs::experiments
