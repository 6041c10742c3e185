// Each SPATAP-Ext approximation is one parameter; switching one off changes the model it solves as expected.
#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "planner/grid_world.h"
#include "planner/registry.h"

namespace rcrs::planner {
namespace {

struct Sizes {
  ModelSize size;
  Plan plan;
};

Sizes solve(const std::shared_ptr<const World>& w, const State& s,
            const std::map<std::string, std::string>& params, const std::string& name = "spatap_ext") {
  auto p = make_planner(name, w, params);
  Plan plan = p->plan(s);
  EXPECT_EQ(plan.status, PlannerStatus::kApproximate) << plan.message;
  return {plan.model_size, plan};
}

// A 37-building grid of the seed.
std::shared_ptr<const World> grid37(std::uint64_t seed) {
  GridWorldSpec spec;
  spec.buildings = 37;
  spec.seed = seed;
  return std::make_shared<const World>(make_grid_world(spec));
}

class Ablation : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(Ablation, EachSwitchChangesTheModel) {
  const std::uint64_t seed = GetParam();
  SCOPED_TRACE("seed " + std::to_string(seed));
  const auto w = grid37(seed);
  const State s = make_random_state(*w, 8, 10, seed);
  const Sizes all = solve(w, s, {});
  EXPECT_GT(all.size.states, 0);
  // Pruning off: the full BFS regions are solved, never fewer states.
  const Sizes no_pruning = solve(w, s, {{"pruning", "false"}});
  EXPECT_GE(no_pruning.size.states, all.size.states);
  // Clustering off: one level, one model per agent.
  const Sizes no_clustering = solve(w, s, {{"clustering", "false"}});
  EXPECT_EQ(no_clustering.size.models, 8);
  EXPECT_GT(all.size.models, 8);  // two levels
  for (const AgentPlan& a : no_clustering.plan.agents) {
    EXPECT_EQ(a.cluster, -1);
  }
  // Presence mass off: each model is swept once instead of twice.
  const Sizes no_pm = solve(w, s, {{"presence_mass", "false"}, {"clustering", "false"}});
  EXPECT_EQ(no_pm.size.sweeps * 2, no_clustering.size.sweeps);
  // Dynamic horizon off: every model gets the fixed horizon (pruning may only lengthen it).
  // (cluster_values on: the cluster level's models are solved too, not only ranked by score.)
  const Sizes fixed = solve(
      w, s, {{"dynamic_horizon", "false"}, {"presence_mass", "false"}, {"horizon", "12"}, {"cluster_values", "true"}});
  EXPECT_GE(fixed.size.sweeps, fixed.size.models * 12);
  // Priority order off: over one level the same models are solved; only the acting differs.
  const Sizes values = solve(w, s, {{"priority_order", "false"}, {"clustering", "false"}});
  EXPECT_EQ(values.size.states, no_clustering.size.states);
  EXPECT_EQ(values.size.sweeps, no_clustering.size.sweeps);
}

// cluster_values off: the cluster level's matching takes the agents' clusters by score, and only the agents it
// leaves spare are ranked on their values with presence mass. The matching uses nothing of the values but the
// order of equal scores, and the spares rank as before, so the plan is the same while fewer models are
// solved, discounted by presence mass and walked. 8 agents on 10 fires in a 37-building grid, and 20 agents on
// 6 fires (more agents than the fires' slots: spares at the cluster level).
TEST_P(Ablation, ClusterValuesOffPlansTheSameWithLessWork) {
  const std::uint64_t seed = GetParam();
  SCOPED_TRACE("seed " + std::to_string(seed));
  const auto w = grid37(seed);
  for (const auto& [agents, fires] : {std::pair{8, 10}, std::pair{20, 6}}) {
    SCOPED_TRACE(std::to_string(agents) + " agents, " + std::to_string(fires) + " fires");
    const State s = make_random_state(*w, agents, fires, seed);
    const Sizes with = solve(w, s, {{"cluster_values", "true"}});
    const Sizes without = solve(w, s, {{"cluster_values", "false"}});
    ASSERT_EQ(with.plan.agents.size(), without.plan.agents.size());
    for (std::size_t i = 0; i < with.plan.agents.size(); ++i) {
      SCOPED_TRACE("agent " + std::to_string(i));
      EXPECT_EQ(with.plan.agents[i].cluster, without.plan.agents[i].cluster);
      EXPECT_EQ(with.plan.agents[i].targets, without.plan.agents[i].targets);
      EXPECT_EQ(with.plan.agents[i].next_vertex, without.plan.agents[i].next_vertex);
    }
    // The same models, fewer of them swept again with presence mass (every agent but the spares).
    EXPECT_EQ(with.size.models, without.size.models);
    EXPECT_EQ(with.size.states, without.size.states);
    EXPECT_LT(without.size.sweeps, with.size.sweeps);
  }
}

// The state-space experiment's claim, on a 600-building grid with 2 agents and 3 fires: SPATAP-Ext (clusters,
// pruning, dynamic horizon) solves far smaller models than SPATAP (whole graph within its fixed horizon).
TEST_P(Ablation, SpatapExtModelsAreMuchSmallerThanSpatap) {
  const std::uint64_t seed = GetParam();
  SCOPED_TRACE("seed " + std::to_string(seed));
  static const auto w = [] {
    GridWorldSpec spec;
    spec.buildings = 600;
    return std::make_shared<const World>(make_grid_world(spec));
  }();
  const State s = make_random_state(*w, 2, 3, seed);
  const Sizes ext = solve(w, s, {});
  const Sizes spatap = solve(w, s, {}, "spatap");
  std::cout << "seed " << seed << ": model states spatap_ext " << ext.size.states << ", spatap "
            << spatap.size.states << "\n";
  // Both count vertex states only (paper.md's static-task equation), so the gap is a few times, not the
  // paper's 1000x.
  EXPECT_GT(spatap.size.states, 2 * ext.size.states);
}

INSTANTIATE_TEST_SUITE_P(Seeds, Ablation, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace rcrs::planner
