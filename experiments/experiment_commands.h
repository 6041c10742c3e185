#pragma once
/// @file The four subcommands of `spatap-experiments` as library functions (the executable is a thin main):
/// each samples its scenarios, runs the batch on all cores, writes its CSVs into the output folder and prints
/// a short report. Sizes default to the paper's (paper.md, "The paper's experiments") and can be made small
/// for quick runs.

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "planner/dynamics.h"
#include "experiments/experiments.h"

namespace rcrs::experiments {

/// Options every subcommand has.
struct CommonOptions {
  std::uint64_t seed = 1;                 ///< Root seed.
  std::filesystem::path out = "results";  ///< Output folder for the CSVs.
  unsigned threads = 0;                   ///< Worker threads (0 = all cores).
  double budget_ms = 0;                   ///< Per-step planning budget, ms (0 = no deadline).
  bool progress = true;                   ///< Progress lines on the error stream.
  std::string tag;  ///< Suffix of the output file names ("table1_<tag>.csv"), may be empty.
};

/// `out/<stem>[_<tag>]<ext>`.
std::filesystem::path output_path(const CommonOptions& common, const std::string& stem,
                                  const std::string& ext);

/// `table1`: the paper's Table 1 (all six planners vs Optimal).
struct Table1Options {
  ScenarioSpec scenarios{8, 3, 2, 10};  ///< 8 buildings, 3 ignitions, 2 agents, 10 districts per map.
  int samples = 100;                    ///< Samples per scenario.
  int horizon = 20;                     ///< Steps per episode.
  planner::FireModel fire;              ///< d = 50 m, p = 0.05.
  int k = 3;                            ///< SPATAP-Ext's k.
  std::vector<std::string> planners;    ///< Subset of planner labels (empty = all six).
};

/// `scalability`: reward vs district size, planning time vs size and vs agents.
struct ScalabilityOptions {
  std::vector<int> buildings{10, 20, 50, 100, 200, 400};  ///< District sizes.
  int agents = 5;                                         ///< Agents in the size sweep (paper: 5).
  int ignitions = 3;                                      ///< Ignitions (paper: 3).
  int runs = 50;                                          ///< Runs per size (paper: 50).
  int horizon = 50;                                       ///< Steps per run (paper: 50).
  std::vector<int> agent_counts{1, 2, 5, 10, 20};         ///< Agent counts of the agents sweep.
  int agents_sweep_buildings = 100;                       ///< District size of the agents sweep.
  int agents_sweep_runs = 10;                             ///< Runs per agent count.
  std::vector<std::string> planners{"random", "greedy", "sa", "spatap", "spatap_ext"};  ///< Planners.
  planner::FireModel fire;                                                              ///< d, p.
  int k = 3;                                                                            ///< SPATAP-Ext's k.
};

/// `statespace`: model size per step, SPATAP vs SPATAP-Ext.
struct StateSpaceOptions {
  ScenarioSpec scenarios{10, 3, 2, 1};  ///< 10 buildings, 3 ignitions, 2 agents, one scenario.
  int runs = 10;                        ///< Runs of the scenario (paper: 10).
  int horizon = 20;                     ///< Steps per run.
  std::string map;                      ///< Map to cut the district from (empty: the first large enough).
  planner::FireModel fire;              ///< d, p.
  int k = 3;                            ///< SPATAP-Ext's k.
};

/// `ablation`: SPATAP-Ext with each approximation switched off in turn.
struct AblationOptions {
  ScenarioSpec scenarios{50, 3, 5, 4};  ///< 50 buildings, 3 ignitions, 5 agents, 4 districts per map.
  int samples = 10;                     ///< Samples per scenario.
  int horizon = 50;                     ///< Steps per episode.
  planner::FireModel fire;              ///< d, p.
  int k = 3;                            ///< k.
  int fixed_horizon = 20;               ///< Horizon used when the dynamic horizon is off.
};

/// Draws `runs` scenarios round-robin over the maps with at least `spec.buildings` buildings (run r from
/// eligible map r mod n, district r div n); spec.per_map is ignored.
std::vector<ExperimentScenario> sample_scenario_runs(const std::vector<MapWorld>& maps,
                                                     const ScenarioSpec& spec, int runs, std::uint64_t seed);

/// A progress callback printing "[tag] done/total jobs, elapsed, eta" lines to `err` about every 2 s.
ProgressFn progress_printer(const std::string& tag, std::ostream& err);

/// Runs Table 1; writes table1.csv, table1_scenarios.csv, table1_episodes.csv, table1.txt. Returns the
/// summary.
std::vector<PlannerSummary> run_table1(const CommonOptions& common, const Table1Options& options,
                                       const std::vector<MapWorld>& maps, std::ostream& out,
                                       std::ostream& err);
/// Runs the scalability sweeps; writes scalability.csv.
void run_scalability(const CommonOptions& common, const ScalabilityOptions& options,
                     const std::vector<MapWorld>& maps, std::ostream& out, std::ostream& err);
/// Runs the state-space experiment; writes statespace.csv.
void run_statespace(const CommonOptions& common, const StateSpaceOptions& options,
                    const std::vector<MapWorld>& maps, std::ostream& out, std::ostream& err);
/// Runs the ablation; writes ablation_summary.csv and ablation_episodes.csv.
std::vector<PlannerSummary> run_ablation(const CommonOptions& common, const AblationOptions& options,
                                         const std::vector<MapWorld>& maps, std::ostream& out,
                                         std::ostream& err);

}  // namespace rcrs::experiments
