// Whole planners on hand-drawn graphs whose right answer is known.
#include <gtest/gtest.h>

#include "planner/registry.h"
#include "planner/spatap_ext_planner.h"
#include "test_worlds.h"

namespace rcrs::planner {
namespace {

using testing::building;
using testing::road;

// A corridor of roads 0..9, 10 m apart: a small fire S (10 m^2) hangs off road 2, a big one B (100 m^2) off
// road 6 (both farther than d from each other, so they do not spread). The agent stands on road 3:
//   S is 2 moves away (3-2-S), B 4 moves (3-4-5-6-B).
// Greedy takes the nearest fire: towards S (road 2). SPATAP-Ext's values (static tasks, the reward is
// collected every step after reaching a fire; dynamic horizon = depth of the last of the 2 fires = 4):
//   via S: R_S (1 + g + g^2) ~ 2.85 R_S;  via B: g^3 R_B = 8.57 R_S  ->  towards B (road 4).
std::shared_ptr<World> corridor() {
  std::vector<testing::DrawnVertex> vs;
  std::vector<std::pair<int, int>> edges;
  testing::add_road_row(10, vs, edges);
  vs.push_back(building(20, 10, 10));   // 10 = S
  vs.push_back(building(60, 10, 100));  // 11 = B
  edges.emplace_back(2, 10);
  edges.emplace_back(6, 11);
  return testing::drawn_world(vs, edges, 30);
}

TEST(Corridor, GreedyTakesTheNearestSpatapExtTheLargestFire) {
  auto w = corridor();
  const std::vector<int> fires{10, 11};
  const State s = State::make(*w, {3}, fires);
  Plan greedy = make_planner("greedy", w)->plan(s);
  EXPECT_EQ(greedy.agents[0].next_vertex, 2);
  EXPECT_EQ(greedy.agents[0].targets, (std::vector<int>{10}));
  for (const char* clustering : {"true", "false"}) {
    SCOPED_TRACE(std::string("clustering ") + clustering);
    Plan ext = make_planner("spatap_ext", w, {{"clustering", clustering}})->plan(s);
    EXPECT_EQ(ext.status, PlannerStatus::kApproximate);
    EXPECT_EQ(ext.agents[0].next_vertex, 4);
    ASSERT_FALSE(ext.agents[0].targets.empty());
    EXPECT_EQ(ext.agents[0].targets.front(), 11);
    EXPECT_GT(ext.model_size.states, 0);
    EXPECT_GT(ext.model_size.sweeps, 0);
  }
  // With k = 1 the dynamic horizon stops at the first fire found (S at depth 2): only S is seen.
  Plan k1 = make_planner("spatap_ext", w, {{"k", "1"}})->plan(s);
  EXPECT_EQ(k1.agents[0].next_vertex, 2);
}

// Two agents in the corridor on roads 3 and 4 with the two fires: each takes its own target (one agent per
// target). Greedy: agent on 3 -> S (2 moves), agent on 4 -> B (3 moves).
TEST(Corridor, TwoAgentsNeverShareATarget) {
  auto w = corridor();
  const std::vector<int> fires{10, 11};
  const State s = State::make(*w, {3, 4}, fires);
  for (const char* name : {"greedy", "spatap_ext"}) {
    SCOPED_TRACE(name);
    Plan p = make_planner(name, w)->plan(s);
    ASSERT_EQ(p.agents.size(), 2u);
    ASSERT_FALSE(p.agents[0].targets.empty());
    ASSERT_FALSE(p.agents[1].targets.empty());
    EXPECT_NE(p.agents[0].targets.front(), p.agents[1].targets.front());
  }
  Plan g = make_planner("greedy", w)->plan(s);
  EXPECT_EQ(g.agents[0].targets.front(), 10);
  EXPECT_EQ(g.agents[1].targets.front(), 11);
  EXPECT_EQ(g.next_vertices(), (std::vector<int>{2, 5}));
}

// Beyond the paper: a building whose water need is 3 x 3000 takes up to 3 agents.
TEST(Corridor, WaterNeedLetsSeveralAgentsShareOneTarget) {
  auto w = corridor();
  const std::vector<int> fires{11};
  State s = State::make(*w, {3, 3, 3, 3}, fires);
  s.water_need.assign(static_cast<std::size_t>(w->size()), 0.0);
  s.water_need[11] = 9000;
  auto ext = make_planner("spatap_ext", w);
  Plan p = ext->plan(s);
  for (const AgentPlan& a : p.agents) {
    EXPECT_EQ(a.next_vertex, 4);  // everyone heads for B; the fourth joins as a spare
    EXPECT_EQ(a.targets.front(), 11);
  }
  auto greedy = make_planner("greedy", w, {{"multi_agent_targets", "true"}});
  EXPECT_EQ(greedy->plan(s).agents[2].targets.front(), 11);
  // A small need calls for one agent: with S burning too (need unknown: capacity 1) and B's need 2000 < 3000
  // (capacity 1), both fires get an agent; the two spares join their first choice.
  s.water_need[11] = 2000;
  s.burning[10] = 1;
  for (const char* multi : {"true", "false"}) {
    SCOPED_TRACE(std::string("multi_agent_targets ") + multi);
    Plan one = make_planner("spatap_ext", w, {{"multi_agent_targets", multi}})->plan(s);
    int on_b = 0;
    int on_s = 0;
    for (const AgentPlan& a : one.agents) {
      ASSERT_FALSE(a.targets.empty());
      on_b += a.targets.front() == 11 ? 1 : 0;
      on_s += a.targets.front() == 10 ? 1 : 0;
    }
    EXPECT_GE(on_b, 1);
    EXPECT_GE(on_s, 1);
    EXPECT_EQ(on_b + on_s, 4);
  }
  // The paper's variant: B's 9000 need is ignored, one agent per target.
  s.water_need[11] = 9000;
  s.burning[10] = 0;
  Plan paper = make_planner("spatap_ext", w, {{"multi_agent_targets", "false"}})->plan(s);
  EXPECT_EQ(paper.agents[0].targets.front(), 11);  // the spares still head for the only fire
}

// Fire confidence: a stale report with weight 0 is no target.
TEST(Corridor, ZeroConfidenceFiresAreIgnored) {
  auto w = corridor();
  const std::vector<int> fires{10, 11};
  State s = State::make(*w, {3}, fires);
  s.fire_weight.assign(static_cast<std::size_t>(w->size()), 1.0);
  s.fire_weight[11] = 0.0;
  for (const char* name : {"greedy", "spatap_ext", "sa", "spatap"}) {
    SCOPED_TRACE(name);
    Plan p = make_planner(name, w)->plan(s);
    EXPECT_EQ(p.agents[0].next_vertex, 2);
    EXPECT_EQ(p.agents[0].targets.front(), 10);
  }
}

// The paper's five-vertex example as a whole plan: SPATAP-Ext, SA and SPATAP step to 2 (index 1).
TEST(PaperExample, PlannersStepOntoTheShorterPath) {
  auto w = testing::drawn_world({road(0, 0), road(10, 0), road(5, -10), road(20, 0), building(30, 0, 100)},
                                {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {3, 4}});
  const std::vector<int> fire{4};
  const State s = State::make(*w, {0}, fire);
  for (const char* name : {"greedy", "sa", "spatap", "spatap_ext", "optimal"}) {
    SCOPED_TRACE(name);
    Plan p = make_planner(name, w)->plan(s);
    EXPECT_EQ(p.agents[0].next_vertex, 1);
    EXPECT_EQ(p.agents[0].targets, (std::vector<int>{4}));
  }
  Plan ext = make_planner("spatap_ext", w)->plan(s);
  // Level 1 (the fire as a one-building cluster) and level 2 each keep 1, 2, 4, 5 after pruning: 4 + 4
  // states.
  EXPECT_EQ(ext.model_size.states, 8);
  EXPECT_EQ(ext.model_size.models, 2);
}

// Target coordination: A lists (t0 0.9, t1 0.85), B lists (t0 0.8, t1 0.1). Rounds of first choices give A
// t0 (higher score first) and leave B t1: 1.0 in total. The largest total score is A t1, B t0: 1.65.
TEST(Coordination, OptimalAssignmentMaximisesTheTotalScore) {
  const std::vector<std::vector<std::pair<int, double>>> lists{{{0, 0.9}, {1, 0.85}}, {{0, 0.8}, {1, 0.1}}};
  const std::vector<int> capacity{1, 1};
  std::vector<int> load{0, 0};
  EXPECT_EQ(coordinate_targets(lists, capacity, load), (std::vector<int>{0, 1}));
  load = {0, 0};
  EXPECT_EQ(assign_targets(lists, capacity, load), (std::vector<int>{1, 0}));
  EXPECT_EQ(load, (std::vector<int>{1, 1}));
  // Placing more agents beats a larger score: C only lists t0, so A and B share t1 (capacity 2) and C t0.
  const std::vector<std::vector<std::pair<int, double>>> three{
      {{0, 0.9}, {1, 0.1}}, {{0, 0.9}, {1, 0.1}}, {{0, 0.05}}};
  const std::vector<int> cap{1, 2};
  load = {0, 0};
  EXPECT_EQ(assign_targets(three, cap, load), (std::vector<int>{1, 1, 0}));
  // Capacity already taken counts; an agent left over joins its first choice.
  load = {1, 1};
  EXPECT_EQ(assign_targets(lists, capacity, load), (std::vector<int>{0, 0}));
  EXPECT_EQ(load, (std::vector<int>{3, 1}));
  load = {0, 0};
  EXPECT_EQ(assign_targets({{}, {{1, 0.5}}}, capacity, load), (std::vector<int>{-1, 1}));
}

// Step 2 with cluster_share: a 2-building cluster (capacity 2) is worth its reward per agent slot to one
// agent. Corridor roads 0..9: buildings 10 and 12 (50 m^2 each, 5 m apart: one cluster) off road 2, building
// 11 (60 m^2) off road 8; agents on roads 2 and 5 (B: 4 moves to the cluster and to 11). Scores x 0.5^moves:
// without the share B rates the cluster at 100 / 16 above 11 at 60 / 16 and both go to the cluster; with the
// share (50 / 16 per slot) B takes the bigger single fire 11 and steps to road 6.
TEST(Coordination, ClusterShareCountsOneSlotOfAClusterPerAgent) {
  std::vector<testing::DrawnVertex> vs;
  std::vector<std::pair<int, int>> edges;
  testing::add_road_row(10, vs, edges);
  vs.push_back(building(20, 10, 50));
  vs.push_back(building(80, 10, 60));
  vs.push_back(building(25, 10, 50));
  edges.emplace_back(2, 10);
  edges.emplace_back(8, 11);
  edges.emplace_back(2, 12);
  auto w = testing::drawn_world(vs, edges, 30);
  const State s = State::make(*w, {2, 5}, std::vector<int>{10, 11, 12});
  const Plan shared = make_planner("spatap_ext", w, {{"multi_agent_targets", "false"}})->plan(s);
  EXPECT_EQ(shared.next_vertices()[1], 6);
  EXPECT_EQ(shared.agents[1].targets.front(), 11);
  EXPECT_NE(shared.agents[0].cluster, shared.agents[1].cluster);
  const Plan whole =
      make_planner("spatap_ext", w, {{"multi_agent_targets", "false"}, {"cluster_share", "false"}})->plan(s);
  EXPECT_EQ(whole.agents[0].cluster, whole.agents[1].cluster);
  EXPECT_NE(whole.agents[1].targets.front(), 11);
  EXPECT_EQ(whole.next_vertices()[1], 4);
}

}  // namespace
}  // namespace rcrs::planner
