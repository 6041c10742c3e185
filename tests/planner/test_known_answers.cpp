// Whole planners on hand-drawn graphs whose right answer is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>

#include "planner/greedy_planner.h"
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
  return testing::row_world(10, {{20, 10, 10, 2}, {60, 10, 100, 6}}, 30);  // 10 = S, 11 = B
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
TEST(Corridor, TheGreedyAssignerKeepsFewSearchesForABigTeam) {
  auto w = corridor();
  const std::vector<int> fires{10, 11};
  const State s = State::make(*w, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, fires);
  GreedyAssigner greedy(*w);
  std::vector<int> all(10);
  for (int i = 0; i < 10; ++i) all[static_cast<std::size_t>(i)] = i;
  std::vector<int> load(static_cast<std::size_t>(w->size()), 0);
  std::vector<AgentPlan> plans(10);
  greedy.assign(s, all, load, false, 1000, plans);
  EXPECT_LE(greedy.kept_searches(), GreedyAssigner::kKeptSearches);
  EXPECT_EQ(plans[2].targets, (std::vector<int>{10})) << "the plan itself is unchanged";
  EXPECT_EQ(plans[6].targets, (std::vector<int>{11}));
  // Again, with the scratch it kept: the same plan.
  std::vector<int> load2(static_cast<std::size_t>(w->size()), 0);
  std::vector<AgentPlan> again(10);
  greedy.assign(s, all, load2, false, 1000, again);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(again[static_cast<std::size_t>(i)].targets, plans[static_cast<std::size_t>(i)].targets);
}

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

// A fire's value (the area putting it out saves: what it threatens too) is its reward, in place of its own
// area: the small fire S beside 1,000 m² it would light is worth more than B, though B is ten times its size.
TEST(Corridor, AFiresValueOutweighsItsOwnArea) {
  auto w = corridor();
  const std::vector<int> fires{10, 11};
  State s = State::make(*w, {3}, fires);
  for (const char* name : {"spatap_ext", "spatap", "dcop_greedy", "dsa", "max_sum", "binary_max_sum"}) {
    SCOPED_TRACE(name);
    Plan by_area = make_planner(name, w)->plan(s);
    ASSERT_FALSE(by_area.agents[0].targets.empty());
    EXPECT_EQ(by_area.agents[0].targets.front(), 11);
    State valued = s;
    valued.fire_value.assign(static_cast<std::size_t>(w->size()), 0.0);  // 0: the fire's own area
    Plan same = make_planner(name, w)->plan(valued);
    EXPECT_EQ(same.agents[0].targets, by_area.agents[0].targets);
    valued.fire_value[10] = 1010.0;
    Plan by_value = make_planner(name, w)->plan(valued);
    ASSERT_FALSE(by_value.agents[0].targets.empty());
    EXPECT_EQ(by_value.agents[0].targets.front(), 10);
    EXPECT_EQ(by_value.agents[0].next_vertex, 2);
  }
  State bad = s;
  bad.fire_value.assign(static_cast<std::size_t>(w->size()), 0.0);
  bad.fire_value[11] = -1.0;
  EXPECT_NE(bad.validate(*w).find("fire_value of vertex 11"), std::string::npos) << bad.validate(*w);
  EXPECT_EQ(make_planner("spatap_ext", w)->plan(bad).status, PlannerStatus::kInvalidInput);
  bad.fire_value.pop_back();
  EXPECT_NE(bad.validate(*w).find("fire_value has"), std::string::npos);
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
  // With the spares left open, the agent left over stays -1 and the load counts only the placed one.
  load = {1, 1};
  EXPECT_EQ(assign_targets(lists, capacity, load, /*spares_open=*/true), (std::vector<int>{-1, -1}));
  EXPECT_EQ(load, (std::vector<int>{1, 1}));
  load = {0, 1};
  EXPECT_EQ(assign_targets(lists, capacity, load, /*spares_open=*/true), (std::vector<int>{0, -1}));
  EXPECT_EQ(load, (std::vector<int>{1, 1}));
}

// The instance that hung the team on Sakae (48 brigades, no station, cycle 11): two clusters of capacity 30
// and 23, scores from 1e-18 to 1e-5. With floating-point costs the flow's residual graph got a negative cycle
// from rounding and the shortest-path search grew its queue to gigabytes; with integer costs it ends at once
// and places every agent.
TEST(Coordination, OptimalAssignmentEndsOnTheSakaeInstance) {
  const std::vector<std::vector<std::pair<int, double>>> lists{
      {{0, 6.9801372875412044e-14}, {1, 7.4490747823408077e-13}},
      {{1, 1.2497473662348472e-05}, {0, 2.8590642329768773e-10}},
      {{0, 7.1476605824421933e-11}, {1, 1.8622686955852019e-13}},
      {{0, 7.1476605824421933e-11}, {1, 7.274487092129695e-16}},
      {{0, 1.3960274575082409e-13}, {1, 2.8415965203631621e-18}},
      {{0, 9.1490055455260074e-09}, {1, 9.3113434779260096e-14}},
      {{0, 7.3192044364208059e-08}, {1, 7.4490747823408077e-13}},
      {{0, 2.2872513863815018e-09}, {1, 5.9592598258726462e-12}},
      {{1, 4.8818256493548717e-08}, {0, 8.9345757280527416e-12}},
      {{0, 3.5738302912210966e-11}, {1, 7.274487092129695e-16}},
      {{1, 3.0511410308467948e-09}, {0, 5.5841098300329635e-13}},
      {{0, 1.4295321164884387e-10}, {1, 3.7245373911704038e-13}},
      {{1, 1.5255705154233974e-09}, {0, 5.7181284659537546e-10}},
      {{0, 9.1490055455260074e-09}, {1, 2.3837039303490585e-11}},
      {{0, 4.5745027727630037e-09}, {1, 4.6556717389630048e-14}},
      {{1, 7.6278525771169871e-10}, {0, 8.9345757280527416e-12}},
      {{0, 7.3192044364208059e-08}, {1, 7.4490747823408077e-13}},
      {{0, 1.7869151456105483e-11}, {1, 3.6372435460648475e-16}},
      {{1, 9.7636512987097435e-08}, {0, 7.1476605824421933e-11}},
      {{0, 9.1490055455260074e-09}, {1, 9.3113434779260096e-14}},
      {{1, 1.1918519651745292e-11}, {0, 1.1168219660065927e-12}},
      {{0, 3.7474326714474526e-05}, {1, 9.5348157213962339e-11}},
      {{1, 1.2204564123387179e-08}, {0, 1.4295321164884387e-10}},
      {{1, 3.1243684155871179e-06}, {0, 1.1436256931907509e-09}},
      {{0, 2.9276817745683224e-07}, {1, 1.9069631442792468e-10}},
      {{1, 9.5348157213962339e-11}, {0, 8.9345757280527416e-12}},
      {{0, 1.4295321164884387e-10}, {1, 2.909794836851878e-15}},
      {{0, 5.7181284659537546e-10}, {1, 5.819589673703756e-15}},
      {{1, 2.9796299129363231e-12}, {0, 2.7920549150164817e-13}},
      {{0, 5.7181284659537546e-10}, {1, 1.1639179347407512e-14}},
      {{0, 5.7181284659537546e-10}, {1, 1.4898149564681615e-12}},
      {{0, 4.4672878640263708e-12}, {1, 9.5348157213962339e-11}},
      {{0, 9.1490055455260074e-09}, {1, 4.7674078606981169e-11}},
      {{0, 1.3960274575082409e-13}, {1, 1.4898149564681615e-12}},
      {{0, 3.659602218210403e-08}, {1, 2.3837039303490585e-11}},
      {{0, 2.9276817745683224e-07}, {1, 1.2204564123387179e-08}},
      {{0, 3.5738302912210966e-11}, {1, 3.6372435460648475e-16}},
      {{0, 8.7251716094265055e-15}, {1, 1.8622686955852019e-13}},
      {{0, 1.1436256931907509e-09}, {1, 3.7245373911704038e-13}},
      {{0, 2.7920549150164817e-13}, {1, 5.6831930407263242e-18}},
      {{0, 6.9801372875412044e-14}, {1, 5.819589673703756e-15}},
      {{0, 1.7869151456105483e-11}, {1, 4.6556717389630048e-14}},
      {{0, 4.5745027727630037e-09}, {1, 6.1022820616935897e-09}},
      {{0, 2.2872513863815018e-09}, {1, 9.3113434779260096e-14}},
      {{0, 5.7181284659537546e-10}, {1, 5.819589673703756e-15}},
      {{0, 5.5841098300329635e-13}, {1, 1.1366386081452648e-17}},
      {{0, 8.9345757280527416e-12}, {1, 2.3278358694815024e-14}},
      {{0, 1.4638408872841612e-07}, {1, 1.1918519651745292e-11}}};
  const std::vector<int> capacity{30, 23};
  std::vector<int> load{0, 0};
  const std::vector<int> got = assign_targets(lists, capacity, load);
  ASSERT_EQ(got.size(), 48u);
  for (const int t : got) EXPECT_TRUE(t == 0 || t == 1);
  EXPECT_EQ(load[0] + load[1], 48);  // nobody left over: 53 slots for 48 agents
  EXPECT_LE(load[0], 30);
  EXPECT_LE(load[1], 23);
}

// On small random instances the flow's total score equals the best over every assignment that places the
// most agents (brute force), whatever the scores' magnitudes.
TEST(Coordination, OptimalAssignmentMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int round = 0; round < 300; ++round) {
    const int n = 1 + static_cast<int>(rng() % 4);
    const int tasks = 1 + static_cast<int>(rng() % 3);
    std::vector<int> capacity(static_cast<std::size_t>(tasks));
    for (int& c : capacity) c = static_cast<int>(rng() % 3);
    std::vector<std::vector<std::pair<int, double>>> lists(static_cast<std::size_t>(n));
    const double scale = std::pow(10.0, -15.0 + 20.0 * u(rng));
    for (auto& l : lists) {
      for (int t = 0; t < tasks; ++t) {
        if (u(rng) < 0.8) l.emplace_back(t, scale * (rng() % 4 == 0 ? 0.5 : u(rng)));
      }
    }
    // Brute force over every choice (task or none) per agent within capacity.
    int best_placed = -1;
    double best_score = 0.0;
    std::vector<int> pick(static_cast<std::size_t>(n), -1);
    const auto total = static_cast<int>(std::pow(tasks + 1, n));
    for (int code = 0; code < total; ++code) {
      int c = code, placed = 0;
      double score = 0.0;
      std::vector<int> used(static_cast<std::size_t>(tasks), 0);
      bool ok = true;
      for (int i = 0; i < n && ok; ++i, c /= tasks + 1) {
        const int choice = c % (tasks + 1) - 1;
        if (choice < 0) continue;
        const auto& l = lists[static_cast<std::size_t>(i)];
        const auto it = std::find_if(l.begin(), l.end(), [&](const auto& e) { return e.first == choice; });
        ok = it != l.end() && ++used[static_cast<std::size_t>(choice)] <= capacity[static_cast<std::size_t>(choice)];
        score += ok ? it->second : 0.0;
        ++placed;
      }
      if (ok && (placed > best_placed || (placed == best_placed && score > best_score))) {
        best_placed = placed;
        best_score = score;
      }
    }
    std::vector<int> load(static_cast<std::size_t>(tasks), 0);
    const std::vector<int> got = assign_targets(lists, capacity, load);
    // Agents left over join their first choice beyond its capacity; in an optimal matching the agents a task
    // keeps are its best-scoring ones, so each task counts its `capacity` best scores.
    int placed = 0;
    double score = 0.0;
    for (int t = 0; t < tasks; ++t) {
      std::vector<double> on;
      for (int i = 0; i < n; ++i) {
        if (got[static_cast<std::size_t>(i)] != t) continue;
        const auto& l = lists[static_cast<std::size_t>(i)];
        on.push_back(std::find_if(l.begin(), l.end(), [&](const auto& e) { return e.first == t; })->second);
      }
      std::sort(on.begin(), on.end(), std::greater<>());
      for (std::size_t k = 0; k < on.size() && k < static_cast<std::size_t>(capacity[static_cast<std::size_t>(t)]); ++k) {
        score += on[k];
        ++placed;
      }
    }
    SCOPED_TRACE("round " + std::to_string(round));
    EXPECT_EQ(placed, best_placed);
    EXPECT_NEAR(score, best_score, 1e-9 * scale);
  }
}

// Step 2 with cluster_share: a 2-building cluster (capacity 2) is worth its reward per agent slot to one
// agent. Corridor roads 0..9: buildings 10 and 12 (50 m^2 each, 5 m apart: one cluster) off road 2, building
// 11 (60 m^2) off road 8; agents on roads 2 and 5 (B: 4 moves to the cluster and to 11). Scores x 0.5^moves:
// without the share B rates the cluster at 100 / 16 above 11 at 60 / 16 and both go to the cluster; with the
// share (50 / 16 per slot) B takes the bigger single fire 11 and steps to road 6.
TEST(Coordination, ClusterShareCountsOneSlotOfAClusterPerAgent) {
  auto w = testing::row_world(10, {{20, 10, 50, 2}, {80, 10, 60, 8}, {25, 10, 50, 2}}, 30);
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

// Five fires of one block, all one hop from road 5 (and so all at the same BFS depth from the agent on
// road 3): with the paper's k = 3 the dynamic horizon stops after three of them, which three by adjacency
// order; with cluster_k every fire of the cluster is a candidate.
TEST(ClusterK, EveryFireOfASmallClusterIsACandidate) {
  std::vector<testing::RowBuilding> block;
  std::vector<int> fires;
  for (int i = 0; i < 5; ++i) {
    block.push_back({46.0 + 2.0 * i, 8, 50, 5});
    fires.push_back(10 + i);
  }
  auto w = testing::row_world(10, block, 30);
  const State s = State::make(*w, {3}, fires);
  const Plan k3 = make_planner("spatap_ext", w, {{"cluster_k", "0"}})->plan(s);
  EXPECT_EQ(k3.agents[0].targets.size(), 3u);
  const Plan all = make_planner("spatap_ext", w, {{"cluster_k", "16"}})->plan(s);
  std::vector<int> got = all.agents[0].targets;
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, fires);
  const Plan four = make_planner("spatap_ext", w, {{"cluster_k", "4"}})->plan(s);
  EXPECT_EQ(four.agents[0].targets.size(), 4u);
}

// One agent on road 3 (x = 30 m). Fire N stands 15 m from it but its door is on road 8 (6 moves); fire F is
// 3 moves away (road 1). Same areas, one cluster. By moves F scores 0.5^3 against N's 0.5^6; with
// spray_range = 20 m, N can be sprayed from where the agent stands: 0 moves, first.
TEST(SprayRange, AFireInRangeCountsNoMoves) {
  auto w = testing::row_world(10, {{30, 15, 100, 8}, {12, 12, 100, 1}}, 30);  // 10 = N, 11 = F
  const State s = State::make(*w, {3}, std::vector<int>{10, 11});
  const Plan by_moves = make_planner("spatap_ext", w, {{"spray_range", "0"}})->plan(s);
  ASSERT_FALSE(by_moves.agents[0].targets.empty());
  EXPECT_EQ(by_moves.agents[0].targets.front(), 11);
  const Plan in_range = make_planner("spatap_ext", w, {{"spray_range", "20"}})->plan(s);
  ASSERT_FALSE(in_range.agents[0].targets.empty());
  EXPECT_EQ(in_range.agents[0].targets.front(), 10);
  // 10 m is short of N (15 m): moves decide again.
  const Plan short_range = make_planner("spatap_ext", w, {{"spray_range", "10"}})->plan(s);
  EXPECT_EQ(short_range.agents[0].targets.front(), 11);
}

// Two agents next to two fires of one cluster: a small cool one S (needs one agent) and a big hot one B
// (needs three). Agent 0 stands by both, agent 1 three moves from both. By total reward the near agent
// takes B and the far one is sent to S; with target_share, a fire's score is its reward per agent slot
// (area saved per spray): the near agent finishes S, the far one heads for B.
TEST(TargetShare, ASmallFireNeedingOneAgentKeepsTheNearAgent) {
  auto w = testing::row_world(10, {{20, 8, 60, 2}, {24, 8, 150, 2}}, 30);  // 10 = S, 11 = B
  State s = State::make(*w, {2, 5}, std::vector<int>{10, 11});
  s.water_need.assign(static_cast<std::size_t>(w->size()), 0.0);
  s.water_need[10] = 800;   // one agent's step
  s.water_need[11] = 2500;  // three
  const std::map<std::string, std::string> base{{"water_per_agent_step", "1000"}, {"spray_range", "0"}};
  auto with = base;
  with["target_share"] = "true";
  auto without = base;
  without["target_share"] = "false";
  const Plan total = make_planner("spatap_ext", w, without)->plan(s);
  ASSERT_FALSE(total.agents[0].targets.empty());
  EXPECT_EQ(total.agents[0].targets.front(), 11);
  const Plan shared = make_planner("spatap_ext", w, with)->plan(s);
  ASSERT_FALSE(shared.agents[0].targets.empty());
  ASSERT_FALSE(shared.agents[1].targets.empty());
  EXPECT_EQ(shared.agents[0].targets.front(), 10);
  EXPECT_EQ(shared.agents[1].targets.front(), 11);
}

}  // namespace
}  // namespace rcrs::planner
