// The experiment runner: deterministic for a seed, independent of the thread count, CSV shapes, summaries.
#include "experiments/experiments.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "planner/grid_world.h"
#include "experiments/experiment_commands.h"

namespace rcrs::experiments {
namespace {

std::vector<MapWorld> small_maps() {
  std::vector<MapWorld> maps;
  for (std::uint64_t seed : {1u, 2u}) {
    planner::GridWorldSpec spec;
    spec.buildings = 40;
    spec.seed = seed;
    maps.push_back(
        {"grid" + std::to_string(seed), std::make_shared<planner::World>(planner::make_grid_world(spec))});
  }
  return maps;
}

std::vector<PlannerSpec> cheap_planners() {
  return {{"random", "random", {}}, {"greedy", "greedy", {{"multi_agent_targets", "false"}}}};
}

BatchConfig small_config(unsigned threads, std::uint64_t seed = 5) {
  BatchConfig c;
  c.horizon = 8;
  c.samples = 4;
  c.seed = seed;
  c.threads = threads;
  return c;
}

std::vector<double> rewards(const BatchResult& b) {
  std::vector<double> out;
  for (const auto& r : b.rows) out.push_back(r.average_reward);
  return out;
}

TEST(Experiments, ScenariosAreDeterministicAndFollowTheSpec) {
  const auto maps = small_maps();
  const ScenarioSpec spec{6, 2, 3, 3};
  const auto a = sample_scenarios(maps, spec, 9);
  const auto b = sample_scenarios(maps, spec, 9);
  ASSERT_EQ(a.size(), 6u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("scenario " + std::to_string(i));
    EXPECT_EQ(a[i].index, static_cast<int>(i));
    EXPECT_EQ(a[i].map, maps[i / 3].name);
    EXPECT_EQ(a[i].world->buildings().size(), 6u);
    EXPECT_EQ(a[i].initial.burning_vertices().size(), 2u);
    EXPECT_EQ(a[i].initial.agent_count(), 3);
    EXPECT_EQ(a[i].initial.burning, b[i].initial.burning);
    EXPECT_EQ(a[i].initial.agent_vertex, b[i].initial.agent_vertex);
    EXPECT_EQ(a[i].world->size(), b[i].world->size());
  }
  const auto c = sample_scenarios(maps, spec, 10);
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i].initial.burning == c[i].initial.burning ? 1 : 0;
  EXPECT_LT(same, 6) << "another seed should give other scenarios";
  EXPECT_THROW(sample_scenarios(maps, {500, 3, 2, 1}, 1), std::invalid_argument);
}

TEST(Experiments, BatchIsDeterministicAndIndependentOfThreads) {
  const auto scenarios = sample_scenarios(small_maps(), {8, 3, 2, 2}, 3);
  const auto one = run_batch(scenarios, cheap_planners(), small_config(1));
  const auto two = run_batch(scenarios, cheap_planners(), small_config(2));
  const auto three = run_batch(scenarios, cheap_planners(), small_config(3));
  ASSERT_EQ(one.rows.size(), 4u * 2u * 4u);
  EXPECT_EQ(rewards(one), rewards(two));
  EXPECT_EQ(rewards(one), rewards(three));
  for (const auto& r : one.rows) {
    EXPECT_GE(r.average_reward, 0.0);
    EXPECT_LE(r.average_reward, 1.0);
    EXPECT_EQ(r.invalid_moves, 0);
  }
  const auto other_seed = run_batch(scenarios, cheap_planners(), small_config(2, 6));
  EXPECT_NE(rewards(one), rewards(other_seed));
  // Index layout.
  EXPECT_EQ(one.at(1, 1, 2).scenario, 1);
  EXPECT_EQ(one.at(1, 1, 2).planner, 1);
  EXPECT_EQ(one.at(1, 1, 2).sample, 2);
}

TEST(Experiments, GreedyBeatsRandomOnAverage) {
  // Not a tuning target: a sanity check that the runner compares planners on the same scenarios.
  const auto scenarios = sample_scenarios(small_maps(), {8, 3, 2, 3}, 4);
  const auto batch = run_batch(scenarios, cheap_planners(), small_config(2));
  const auto summary = summarize(batch, "greedy");
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].label, "random");
  EXPECT_LT(summary[0].reward.mean, summary[1].reward.mean);
  EXPECT_DOUBLE_EQ(summary[1].pct_of_reference, 100.0);
  EXPECT_EQ(summary[0].reward.n, 6 * 4);
}

TEST(Experiments, BadPlannerSpecThrowsBeforeRunning) {
  const auto scenarios = sample_scenarios(small_maps(), {8, 3, 2, 1}, 1);
  EXPECT_THROW(run_batch(scenarios, {{"x", "no_such_planner", {}}}, small_config(1)), std::invalid_argument);
  EXPECT_THROW(run_batch(scenarios, {{"x", "greedy", {{"no_such_parameter", "1"}}}}, small_config(1)),
               std::invalid_argument);
}

TEST(Experiments, CsvShapes) {
  const auto scenarios = sample_scenarios(small_maps(), {8, 3, 2, 1}, 2);
  const auto batch = run_batch(scenarios, cheap_planners(), small_config(2));
  const CsvTable episodes = episodes_csv(batch, scenarios);
  EXPECT_EQ(episodes.rows().size(), batch.rows.size());
  EXPECT_EQ(episodes.header().front(), "scenario");
  for (const auto& row : episodes.rows()) EXPECT_EQ(row.size(), episodes.header().size());
  const CsvTable summary = summary_csv(summarize(batch, "greedy"), "pct_greedy");
  ASSERT_EQ(summary.rows().size(), 2u);
  EXPECT_EQ(summary.header()[5], "pct_greedy");
  std::ostringstream text;
  summary.write(text);
  const auto parsed = parse_csv(text.str());
  ASSERT_EQ(parsed.size(), 3u);
  EXPECT_EQ(parsed[1][0], "random");
  EXPECT_EQ(std::stoi(parsed[1][1]), 2 * 4);
}

TEST(Experiments, Table1CommandWritesItsFiles) {
  const std::filesystem::path out = std::filesystem::path(::testing::TempDir()) / "spatap_table1_test";
  std::filesystem::remove_all(out);
  CommonOptions common;
  common.out = out;
  common.threads = 2;
  common.progress = false;
  Table1Options options;
  options.scenarios = {6, 2, 2, 1};
  options.samples = 3;
  options.horizon = 5;
  options.planners = {"random", "greedy", "spatap_ext", "optimal"};
  std::ostringstream report, err;
  const auto summary = run_table1(common, options, small_maps(), report, err);
  ASSERT_EQ(summary.size(), 4u);
  EXPECT_DOUBLE_EQ(summary[3].pct_of_reference, 100.0);
  for (const char* f : {"table1.csv", "table1_episodes.csv", "table1_scenarios.csv", "table1.txt"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  std::ifstream in(out / "table1.csv");
  std::stringstream text;
  text << in.rdbuf();
  const auto rows = parse_csv(text.str());
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][5], "pct_optimal");
  EXPECT_NE(report.str().find("SPATAP-Ext"), std::string::npos) << report.str();
  // Optimal is optimal in expectation: no planner's mean may exceed its exact expected value by more than
  // noise.
  for (const auto& s : summary) EXPECT_LE(s.reward.mean, summary[3].reward.mean + 0.1) << s.label;
  std::filesystem::remove_all(out);
}

std::vector<std::vector<std::string>> read_csv_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return parse_csv(text.str());
}

CommonOptions quiet_options(const std::string& name) {
  CommonOptions common;
  common.out = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(common.out);
  common.threads = 2;
  common.progress = false;
  return common;
}

TEST(Experiments, StateSpaceCommandWritesOneRowPerStep) {
  CommonOptions common = quiet_options("spatap_statespace_test");
  common.tag = "small";
  StateSpaceOptions options;
  options.scenarios = {10, 3, 2, 1};
  options.runs = 3;
  options.horizon = 6;
  std::ostringstream report, err;
  run_statespace(common, options, small_maps(), report, err);
  const auto rows = read_csv_file(common.out / "statespace_small.csv");
  ASSERT_EQ(rows.size(), 1u + 3u * 6u * 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"scenario", "map", "run", "step", "planner", "model_states",
                                               "reward"}));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_GT(std::stoll(rows[i][5]), 0) << "row " << i;  // both planners solve a model while fires burn
  }
  EXPECT_NE(report.str().find("ratio spatap / spatap_ext"), std::string::npos) << report.str();
  std::filesystem::remove_all(common.out);
}

TEST(Experiments, ScalabilityCommandCoversBothSweeps) {
  const CommonOptions common = quiet_options("spatap_scalability_test");
  ScalabilityOptions options;
  options.buildings = {6, 12};
  options.runs = 2;
  options.horizon = 4;
  options.agent_counts = {1, 3};
  options.agents_sweep_buildings = 8;
  options.agents_sweep_runs = 2;
  options.planners = {"greedy", "spatap_ext"};
  std::ostringstream report, err;
  run_scalability(common, options, small_maps(), report, err);
  const auto rows = read_csv_file(common.out / "scalability.csv");
  ASSERT_EQ(rows.size(), 1u + (2u + 2u) * 2u * 2u);
  int buildings_rows = 0;
  int agents_rows = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size());
    (rows[i][0] == "buildings" ? buildings_rows : agents_rows) += 1;
  }
  EXPECT_EQ(buildings_rows, 8);
  EXPECT_EQ(agents_rows, 8);
  std::filesystem::remove_all(common.out);
}

TEST(Experiments, AblationCommandComparesAgainstFull) {
  const CommonOptions common = quiet_options("spatap_ablation_test");
  AblationOptions options;
  options.scenarios = {10, 3, 2, 1};
  options.samples = 2;
  options.horizon = 5;
  std::ostringstream report, err;
  const auto summary = run_ablation(common, options, small_maps(), report, err);
  ASSERT_EQ(summary.size(), ablation_planners().size());
  EXPECT_EQ(summary.front().label, "full");
  EXPECT_DOUBLE_EQ(summary.front().pct_of_reference, 100.0);
  const auto rows = read_csv_file(common.out / "ablation_summary.csv");
  EXPECT_EQ(rows.size(), summary.size() + 1);
  EXPECT_EQ(rows[0][5], "pct_of_full");
  std::filesystem::remove_all(common.out);
}

}  // namespace
}  // namespace rcrs::experiments
