// Known-answer tests of the SPATAP-Ext steps on hand-drawn graphs; the expected results are worked out by
// hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "planner/spatap_planner.h"
#include "planner/state.h"
#include "planner/static_task_model.h"
#include "planner/task_clustering.h"
#include "test_worlds.h"

namespace rcrs::planner {
namespace {

using testing::building;
using testing::road;

std::vector<double> rewards_for(const World& w, const State& s) {
  std::vector<double> r(static_cast<std::size_t>(w.size()), 0.0);
  for (int v : s.burning_vertices()) {
    r[static_cast<std::size_t>(v)] = task_reward(w, s, v);
  }
  return r;
}

std::vector<int> nodes_of(const LocalModel& m) {
  std::vector<int> n = m.node;
  std::sort(n.begin(), n.end());
  return n;
}

// The paper's five-vertex example, vertices 1..5 as indices 0..4:
//
//    (1)agent --- (2) --- (4) --- [5] burning
//      |         /
//    (3) -------
//
// 5 is two moves from 2 but three from 3 (3-2-4-5). Q_k(1, a) = R(a) + gamma V_{k-1}(a), V_0 = 0:
//   k = 1: Q(1,2) = Q(1,3) = 0;  k = 2: V_1(2) = V_1(3) = 0, still a tie;
//   k = 3: V_2(2) = gamma R(5) = 0.95, V_2(3) = 0  ->  Q(1,2) = 0.9025 > Q(1,3) = 0: the agent prefers 2.
std::shared_ptr<World> five_vertex_world() {
  return testing::drawn_world({road(0, 0), road(10, 0), road(5, -10), road(20, 0), building(30, 0, 100)},
                              {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {3, 4}});
}

TEST(PaperExample, AfterThreeSweepsTheAgentPrefersTheNeighbourOnTheShorterPath) {
  auto w = five_vertex_world();
  const std::vector<int> fire{4};
  const State s = State::make(*w, {0}, fire);
  const std::vector<double> reward = rewards_for(*w, s);
  ASSERT_DOUBLE_EQ(reward[4], 1.0);  // the only building: all the area
  NodeGraph graph(*w);
  LocalModelScratch scratch;
  const double gamma = 0.95;
  auto q_at_start = [&](int sweeps) {
    LocalModelOptions o;
    o.dynamic_horizon = false;
    o.pruning = false;
    o.horizon = sweeps;
    const LocalModel m = build_local_model(graph, 0, reward, o, scratch);
    EXPECT_EQ(m.size(), std::min(5, sweeps + 2));  // BFS ball of radius `sweeps` around vertex 1
    const StaticTaskValues v = solve_static_tasks(m, gamma, nullptr);
    const Eigen::VectorXd q = move_values(m, v, sweeps, gamma, nullptr);
    auto local = [&](int node) {
      return static_cast<int>(std::find(m.node.begin(), m.node.end(), node) - m.node.begin());
    };
    return std::pair<double, double>{q[local(1)], q[local(2)]};
  };
  EXPECT_EQ(q_at_start(1), (std::pair<double, double>{0.0, 0.0}));
  EXPECT_EQ(q_at_start(2), (std::pair<double, double>{0.0, 0.0}));
  const auto [q2, q3] = q_at_start(3);
  EXPECT_NEAR(q2, 0.9025, 1e-12);
  EXPECT_DOUBLE_EQ(q3, 0.0);
  const auto [q2_4, q3_4] = q_at_start(4);  // k = 4: 3 sees the fire too, but less
  EXPECT_NEAR(q2_4, gamma * (gamma * (1 + gamma)), 1e-12);
  EXPECT_NEAR(q3_4, gamma * gamma * gamma, 1e-12);
}

TEST(PaperExample, DynamicHorizonAndPruningShrinkTheModel) {
  auto w = five_vertex_world();
  const std::vector<int> fire{4};
  const State s = State::make(*w, {0}, fire);
  const std::vector<double> reward = rewards_for(*w, s);
  NodeGraph graph(*w);
  LocalModelScratch scratch;
  LocalModelOptions o;
  o.k = 1;
  o.pruning = false;
  const LocalModel bfs = build_local_model(graph, 0, reward, o, scratch);
  EXPECT_EQ(bfs.horizon, 3);  // the fire is found at BFS depth 3
  EXPECT_EQ(bfs.size(), 5);
  o.pruning = true;
  const LocalModel pruned = build_local_model(graph, 0, reward, o, scratch);
  EXPECT_EQ(nodes_of(pruned), (std::vector<int>{0, 1, 3, 4}));  // 3 (index 2) is on no shortest path
  EXPECT_EQ(pruned.horizon, 3);
  const StaticTaskValues v = solve_static_tasks(pruned, 0.95, nullptr);
  const Eigen::VectorXd q = move_values(pruned, v, pruned.horizon, 0.95, nullptr);
  const int step = first_step_towards(pruned, pruned.tasks.at(0), q);
  EXPECT_EQ(pruned.node[static_cast<std::size_t>(step)], 1);
}

// Pruning with two paths and two tasks, lengths in metres on the edges:
//
//   x(5) -- S(0) --10-- a(1) --10-- T1[2] --4-- m(6) --4-- T2[7]
//            \                      /
//             5-- b(3) --5-- c(4) --15
//
// S->T1: 20 via a, 25 via b,c: keep S, a, T1; T1->T2 via m: keep m; x, b, c are on no shortest path.
TEST(Pruning, KeepsOnlyShortestPathsFromTheAgentAndBetweenTasks) {
  auto w = testing::drawn_world({road(0, 0), road(10, 0), building(20, 0, 50), road(5, -5), road(12, -5),
                                 road(-5, 0), road(24, 0), building(28, 0, 50)},
                                {{0, 1}, {1, 2}, {0, 3}, {3, 4}, {4, 2}, {0, 5}, {2, 6}, {6, 7}}, 50,
                                {10, 10, 5, 5, 15, 5, 4, 4});
  const std::vector<int> fires{2, 7};
  const State s = State::make(*w, {0}, fires);
  NodeGraph graph(*w);
  LocalModelScratch scratch;
  LocalModelOptions o;
  o.k = 2;
  o.pruning = true;
  const LocalModel m = build_local_model(graph, 0, rewards_for(*w, s), o, scratch);
  EXPECT_EQ(nodes_of(m), (std::vector<int>{0, 1, 2, 6, 7}));
  EXPECT_EQ(m.tasks.size(), 2u);
  EXPECT_EQ(m.horizon, 4);  // T2 is 4 hops away
  o.pruning = false;
  EXPECT_EQ(build_local_model(graph, 0, rewards_for(*w, s), o, scratch).size(), 8);
}

// The pruning against a brute-force reference on random lattices with lengths of 1-3 m, so equally short
// paths abound: every state on some shortest path from the agent to a task or between two tasks (all-pairs
// distances over the breadth-first ball, exact in integers) and nothing else is kept, and the model's kept
// hop distances are its breadth-first hops.
TEST(Pruning, KeepsExactlyTheStatesOnShortestPathsOnRandomLatticesWithTies) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    constexpr int kSide = 9;
    std::vector<testing::DrawnVertex> vs;
    for (int y = 0; y < kSide; ++y) {
      for (int x = 0; x < kSide; ++x) {
        vs.push_back(rng() % 4 == 0 ? building(x * 10.0, y * 10.0, 100) : road(x * 10.0, y * 10.0));
      }
    }
    std::vector<std::pair<int, int>> edges;
    std::vector<double> lengths;
    for (int y = 0; y < kSide; ++y) {
      for (int x = 0; x < kSide; ++x) {
        const int v = y * kSide + x;
        if (x + 1 < kSide && rng() % 5 != 0) edges.emplace_back(v, v + 1);
        if (y + 1 < kSide && rng() % 5 != 0) edges.emplace_back(v, v + kSide);
      }
    }
    for (std::size_t e = 0; e < edges.size(); ++e) lengths.push_back(1.0 + static_cast<double>(rng() % 3));
    auto w = testing::drawn_world(vs, edges, 50, lengths);
    std::vector<int> fires;
    for (int v = 0; v < w->size(); ++v) {
      if (w->is_building(v) && rng() % 3 == 0) fires.push_back(v);
    }
    if (fires.empty()) continue;
    const int start = static_cast<int>(rng() % static_cast<unsigned>(w->size()));
    const State s = State::make(*w, {start}, fires);
    NodeGraph graph(*w);
    LocalModelScratch scratch;
    LocalModelOptions o;
    o.k = 1 + trial % 4;
    o.pruning = false;
    const LocalModel ball = build_local_model(graph, start, rewards_for(*w, s), o, scratch);
    o.pruning = true;
    const LocalModel m = build_local_model(graph, start, rewards_for(*w, s), o, scratch);
    // All-pairs shortest distances inside the ball (Floyd-Warshall; integer mm, so exact).
    const auto n = static_cast<std::size_t>(ball.size());
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> d(n * n, inf);
    for (std::size_t i = 0; i < n; ++i) {
      d[i * n + i] = 0;
      for (const auto& [j, len] : ball.adj[i]) d[i * n + static_cast<std::size_t>(j)] = std::min(d[i * n + static_cast<std::size_t>(j)], len);
    }
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
      }
    }
    std::vector<std::pair<int, int>> pairs;
    for (std::size_t a = 0; a < ball.tasks.size(); ++a) {
      pairs.emplace_back(ball.start, ball.tasks[a]);
      for (std::size_t b = a + 1; b < ball.tasks.size(); ++b) pairs.emplace_back(ball.tasks[a], ball.tasks[b]);
    }
    std::vector<int> expected;
    for (std::size_t x = 0; x < n; ++x) {
      bool keep = static_cast<int>(x) == ball.start ||
                  std::find(ball.tasks.begin(), ball.tasks.end(), static_cast<int>(x)) != ball.tasks.end();
      for (const auto& [p, q] : pairs) {
        const auto pu = static_cast<std::size_t>(p), qu = static_cast<std::size_t>(q);
        keep = keep || (std::isfinite(d[pu * n + qu]) && d[pu * n + x] + d[x * n + qu] == d[pu * n + qu]);
      }
      if (keep) expected.push_back(ball.node[x]);
    }
    std::sort(expected.begin(), expected.end());
    ASSERT_EQ(nodes_of(m), expected) << "trial " << trial;
    EXPECT_EQ(m.hops, hop_distances(m)) << "trial " << trial;
  }
}

// Dynamic horizon on a path 0-1-...-9 with fires at 2, 4, 5 and 7: the BFS from 0 stops at the k-th fire.
TEST(DynamicHorizon, DepthOfTheKthBurningVertex) {
  std::vector<testing::DrawnVertex> vs;
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < 10; ++i) {
    vs.push_back(i == 2 || i == 4 || i == 5 || i == 7 ? building(i * 100.0, 0, 10) : road(i * 100.0, 0));
    if (i > 0) {
      edges.emplace_back(i - 1, i);
    }
  }
  auto w = testing::drawn_world(vs, edges);
  const std::vector<int> fires{2, 4, 5, 7};
  const State s = State::make(*w, {0}, fires);
  NodeGraph graph(*w);
  LocalModelScratch scratch;
  LocalModelOptions o;
  o.pruning = false;
  // k = 1..5: horizon = depth of the k-th fire, and the BFS stops there (the vertices behind it are dropped);
  // k = 5 > 4 fires: the BFS runs out of graph, horizon = depth of the deepest fire, all 10 vertices kept.
  const int horizon[] = {0, 2, 4, 5, 7, 7};
  const int size[] = {0, 3, 5, 6, 8, 10};
  for (int k = 1; k <= 5; ++k) {
    o.k = k;
    const LocalModel m = build_local_model(graph, 0, rewards_for(*w, s), o, scratch);
    EXPECT_EQ(m.horizon, horizon[k]) << "k = " << k;
    EXPECT_EQ(m.size(), size[k]) << "k = " << k;
  }
  o.k = 3;
  o.horizon_cap = 3;
  EXPECT_EQ(build_local_model(graph, 0, rewards_for(*w, s), o, scratch).horizon,
            2);  // cap: only the fire at 2
  o.dynamic_horizon = false;
  o.horizon = 6;
  o.horizon_cap = 100;
  const LocalModel fixed = build_local_model(graph, 0, rewards_for(*w, s), o, scratch);
  EXPECT_EQ(fixed.horizon, 6);
  EXPECT_EQ(fixed.size(), 7);
}

// Clustering on a row: A(0 m) B(20 m) C(45 m) D(200 m), centroid distances.
//   d_c = 30: A-B 20 < 30, B-C 25 < 30 (single link) -> {A,B,C}, {D};  d_c = 22 -> {A,B}, {C}, {D};
//   d_c = 20: A-B is not strictly closer -> four singletons.
TEST(Clustering, SingleLinkWithThreshold) {
  auto w = testing::drawn_world(
      {building(0, 0, 10), building(20, 0, 10), building(45, 0, 10), building(200, 0, 10)},
      {{0, 1}, {1, 2}, {2, 3}}, 50);
  const std::vector<int> all{3, 1, 0, 2};
  EXPECT_EQ(cluster_tasks(*w, all, 30), (std::vector<std::vector<int>>{{0, 1, 2}, {3}}));
  EXPECT_EQ(cluster_tasks(*w, all, 22), (std::vector<std::vector<int>>{{0, 1}, {2}, {3}}));
  EXPECT_EQ(cluster_tasks(*w, all, 20), (std::vector<std::vector<int>>{{0}, {1}, {2}, {3}}));
  EXPECT_EQ(cluster_tasks(*w, all, 500),
            (std::vector<std::vector<int>>{{0, 1, 2, 3}}));  // beyond near radius
  const std::vector<int> some{0, 2};                         // B not burning: A and C are 45 m apart
  EXPECT_EQ(cluster_tasks(*w, some, 30), (std::vector<std::vector<int>>{{0}, {2}}));
}

// Contraction: clusters become one node with the union of the members' neighbours and summed reward.
TEST(Clustering, ContractedGraphMergesNeighbours) {
  //  r0 - b1 - b2 - r3,  b1 and b2 form one cluster: node 4 (= world.size() + 0) adjacent to r0 and r3.
  auto w = testing::drawn_world({road(0, 0), building(10, 0, 10), building(20, 0, 30), road(30, 0)},
                                {{0, 1}, {1, 2}, {2, 3}});
  NodeGraph g(*w);
  g.set_clusters({{1, 2}});
  EXPECT_EQ(g.node_count(), 5);
  EXPECT_EQ(g.node_of(1), 4);
  EXPECT_EQ(g.node_of(2), 4);
  std::vector<int> nbs;
  g.for_each_neighbour(4, [&](int n, double) { nbs.push_back(n); });
  EXPECT_EQ(nbs, (std::vector<int>{0, 3}));
  std::vector<double> reward(5, 0.0);
  reward[4] = 1.0;
  LocalModelScratch scratch;
  LocalModelOptions o;
  const LocalModel m = build_local_model(g, 0, reward, o, scratch);
  EXPECT_EQ(m.horizon, 1);  // the cluster is one move away from r0
  g.set_clusters({});
  EXPECT_EQ(g.node_of(1), 1);
  EXPECT_EQ(g.node_count(), 4);
}

// Priority order: from the root, branch L holds a big fire two moves away (behind a small one) and branch R a
// medium fire one move away.
//     L2[big] - L1[small] - root - R1[medium]
// Values after h = 3 sweeps (gamma 0.95): moving into L1 is worth most (it leads to the big fire), so the DFS
// lists L1, then L2 (deeper on the same branch), then R1.
TEST(PriorityOrder, DepthFirstWalkOfTheValueFunction) {
  auto w =
      testing::drawn_world({road(0, 0), building(-10, 0, 10), building(-20, 0, 100), building(10, 0, 20)},
                           {{0, 1}, {1, 2}, {0, 3}});
  const std::vector<int> fires{1, 2, 3};
  const State s = State::make(*w, {0}, fires);
  NodeGraph g(*w);
  LocalModelScratch scratch;
  LocalModelOptions o;
  o.dynamic_horizon = false;
  o.horizon = 3;
  const LocalModel m = build_local_model(g, 0, rewards_for(*w, s), o, scratch);
  const StaticTaskValues v = solve_static_tasks(m, 0.95, nullptr);
  const Eigen::VectorXd key = move_values(m, v, m.horizon, 0.95, nullptr);
  std::vector<int> order;
  for (int t : priority_order(m, key)) {
    order.push_back(m.node[static_cast<std::size_t>(t)]);
  }
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
}

// Presence mass: with tau -> 0 the Boltzmann policy is greedy, so another agent's occupancy is a point mass
// walking to its target; an agent's factor is 1 - f there and 1 elsewhere.
TEST(PresenceMass, OtherAgentsDiscountWhereTheyWillBe) {
  //  0 - 1 - 2[fire] ; both agents start on 0.
  auto w = testing::drawn_world({road(0, 0), road(10, 0), building(20, 0, 100)}, {{0, 1}, {1, 2}});
  const std::vector<int> fires{2};
  const State s = State::make(*w, {0, 0}, fires);
  NodeGraph g(*w);
  LocalModelScratch scratch;
  LocalModelOptions o;
  const LocalModel m = build_local_model(g, 0, rewards_for(*w, s), o, scratch);
  ASSERT_EQ(m.horizon, 2);
  const StaticTaskValues v = solve_static_tasks(m, 0.95, nullptr);
  const Eigen::MatrixXd occ = boltzmann_occupancy(m, v, 0.95, 1e-6);
  for (int t = 0; t <= m.horizon; ++t) {
    EXPECT_NEAR(occ.col(t).sum(), 1.0, 1e-12) << t;
  }
  auto local = [&](int node) {
    return static_cast<int>(std::find(m.node.begin(), m.node.end(), node) - m.node.begin());
  };
  EXPECT_NEAR(occ(local(1), 1), 1.0, 1e-9);
  EXPECT_NEAR(occ(local(2), 2), 1.0, 1e-9);
  // Uniform policy when tau is huge relative to the Q range? No: tau is relative, so test tau = 1 gives a
  // spread.
  const Eigen::MatrixXd soft = boltzmann_occupancy(m, v, 0.95, 1.0);
  EXPECT_GT(soft(local(0), 1), 0.0);
  EXPECT_LT(soft(local(1), 1), 1.0);
  PresenceField field;
  field.reset(g.node_count(), m.horizon);
  field.add(m, occ);  // agent A
  field.add(m, occ);  // agent B, same model
  const double f = presence_scale(m, v);
  EXPECT_NEAR(f, 1.0 / v.v.maxCoeff(), 1e-12);  // largest reward 1 (the only building)
  const Eigen::MatrixXd c = presence_factor(m, occ, field, f);
  EXPECT_NEAR(c(local(1), 1), 1.0 - f, 1e-9);  // the other agent is on 1 at t = 1
  EXPECT_NEAR(c(local(2), 2), 1.0 - f, 1e-9);
  EXPECT_NEAR(c(local(2), 1), 1.0, 1e-9);  // nobody at 2 at t = 1
  const StaticTaskValues discounted = solve_static_tasks(m, 0.95, &c);
  EXPECT_LT(discounted.v(local(0), 2), v.v(local(0), 2));
  EXPECT_GE(discounted.v.minCoeff(), 0.0);
}

}  // namespace
}  // namespace rcrs::planner
