// The DCOP allocators (dcop_greedy, dsa, max_sum, binary_max_sum): known answers on hand-drawn worlds and
// hand-built models, the DSA move rules, Max-Sum's optimum on trees, the cardinality messages against brute
// force, determinism and deadlines.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "planner/binary_max_sum_planner.h"
#include "planner/dcop_model.h"
#include "planner/dsa_planner.h"
#include "planner/grid_world.h"
#include "planner/max_sum_planner.h"
#include "planner/registry.h"
#include "test_worlds.h"

namespace rcrs::planner {
namespace {

using testing::building;
using testing::road;

const std::vector<std::string> kDcopPlanners{"dcop_greedy", "dsa", "max_sum", "binary_max_sum"};

// Roads 0..9 in a row, 10 m apart; building 10 hangs off road `a`, building 11 off road `b`.
std::shared_ptr<World> corridor(int a, int b, double area_a, double area_b) {
  return testing::row_world(10, {{a * 10.0, 10, area_a, a}, {b * 10.0, 10, area_b, b}}, 5);
}

// Two agents at the two ends, a fire near each: each takes its own and steps towards it.
TEST(DcopKnownAnswers, EachAgentTakesTheFireNearIt) {
  auto w = corridor(1, 8, 50, 50);
  const State s = State::make(*w, {0, 9}, std::vector<int>{10, 11});
  for (const std::string& name : kDcopPlanners) {
    SCOPED_TRACE(name);
    const Plan p = make_planner(name, w)->plan(s);
    EXPECT_EQ(p.status, PlannerStatus::kApproximate);
    EXPECT_EQ(p.agents[0].targets, (std::vector<int>{10}));
    EXPECT_EQ(p.agents[1].targets, (std::vector<int>{11}));
    EXPECT_EQ(p.next_vertices(), (std::vector<int>{1, 8}));
    EXPECT_FALSE(p.agents[0].fallback);
  }
}

// A big fire B (100 m^2, w = 10 wS) off road 2, a small S (10 m^2) off road 7; agents on roads 1 and 3.
// u = w x 0.5^hops: B is 2 moves from both (u = wB / 4 = vB), S 7 and 5 moves (u = wS / 128, wS / 32).
//  - B's water need calls for 2 brigades: (B, B) = 2 vB beats (B, S) = vB + wS / 32 - vB / 2 (B is
//    under-assigned) -> both go to B.
//  - one brigade per fire: (B, B) = 2 vB - vB (over-assigned) = vB < (B, S) = vB + wS / 32 -> they split.
//  - no over-assignment penalty: both go to B again.
TEST(DcopKnownAnswers, WaterNeedCallsForTwoBrigadesAndOverAssigningIsPenalised) {
  auto w = corridor(2, 7, 100, 10);
  State s = State::make(*w, {1, 3}, std::vector<int>{10, 11});
  s.water_need.assign(static_cast<std::size_t>(w->size()), 0.0);
  s.water_need[10] = 6000;  // 2 x water_per_agent_step
  for (const std::string& name : kDcopPlanners) {
    SCOPED_TRACE(name);
    const Plan both = make_planner(name, w)->plan(s);
    EXPECT_EQ(both.agents[0].targets.front(), 10);
    EXPECT_EQ(both.agents[1].targets.front(), 10);
    EXPECT_EQ(both.next_vertices(), (std::vector<int>{2, 2}));
    const Plan split = make_planner(name, w, {{"multi_agent_targets", "false"}})->plan(s);
    EXPECT_EQ(split.agents[0].targets.front(), 10);
    EXPECT_EQ(split.agents[1].targets.front(), 11);
    EXPECT_EQ(split.next_vertices(), (std::vector<int>{2, 4}));
    const Plan free =
        make_planner(name, w, {{"multi_agent_targets", "false"}, {"over_penalty", "0"}})->plan(s);
    EXPECT_EQ(free.agents[0].targets.front(), 10);
    EXPECT_EQ(free.agents[1].targets.front(), 10);
  }
}

// A hand-built model: fires 0..f-1 with values and capacities, domains as (fire, utility) lists.
DcopModel hand_model(std::vector<double> value, std::vector<int> capacity,
                     const std::vector<std::vector<std::pair<int, double>>>& domains) {
  DcopModel m;
  m.value = std::move(value);
  m.capacity = std::move(capacity);
  for (std::size_t f = 0; f < m.value.size(); ++f) {
    m.fire_vertex.push_back(static_cast<int>(f));
  }
  for (std::size_t a = 0; a < domains.size(); ++a) {
    m.agent.push_back(static_cast<int>(a));
    std::vector<DcopCandidate> d;
    for (const auto& [f, u] : domains[a]) {
      d.push_back({f, u, -1});
    }
    m.domain.push_back(d);
  }
  m.index();
  return m;
}

// The best assignment by enumeration.
double brute_force_optimum(const DcopModel& m) {
  std::vector<int> x(static_cast<std::size_t>(m.agent_count()), 0);
  double best = -std::numeric_limits<double>::infinity();
  while (true) {
    best = std::max(best, m.evaluate(x));
    std::size_t a = 0;
    while (a < x.size() && ++x[a] == static_cast<int>(m.domain[a].size())) {
      x[a++] = 0;
    }
    if (a == x.size()) {
      return best;
    }
  }
}

TEST(DcopModelTest, ObjectiveAndPenaltiesByHand) {
  // Fire 0: value 1, capacity 1; fire 1: value 2, capacity 3. Two agents with both fires in their domain.
  DcopModel m = hand_model({1.0, 2.0}, {1, 3}, {{{0, 0.9}, {1, 1.5}}, {{0, 0.8}, {1, 1.4}}});
  EXPECT_DOUBLE_EQ(m.fire_term(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.fire_term(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(m.fire_term(0, 3), -2.0);  // two too many x value 1 x over_penalty 1
  EXPECT_DOUBLE_EQ(m.fire_term(1, 0), 0.0);   // untouched: no penalty
  EXPECT_DOUBLE_EQ(m.fire_term(1, 1), -2.0);  // 2 missing x value 2 x under_penalty 0.5
  EXPECT_DOUBLE_EQ(m.fire_term(1, 2), -1.0);
  EXPECT_DOUBLE_EQ(m.evaluate({0, 0}), 0.9 + 0.8 - 1.0);
  EXPECT_DOUBLE_EQ(m.evaluate({1, 1}), 1.5 + 1.4 - 1.0);
  EXPECT_DOUBLE_EQ(m.evaluate({0, 1}), 0.9 + 1.4 - 2.0);
  const std::vector<int> n = m.counts({0, 0});
  EXPECT_NEAR(m.move_gain(1, 0, 1, n), m.evaluate({0, 1}) - m.evaluate({0, 0}), 1e-12);
  const auto [alt, gain] = m.best_alternative(0, 0, n);
  EXPECT_EQ(alt, 1);
  EXPECT_NEAR(gain, m.evaluate({1, 0}) - m.evaluate({0, 0}), 1e-12);
}

TEST(DcopModelTest, BuilderBoundsDomainsAndStepsAlongShortestPaths) {
  GridWorldSpec spec;
  spec.buildings = 37;
  auto w = std::make_shared<const World>(make_grid_world(spec));
  State s = make_random_state(*w, 6, 12, 3);
  s.water_need.assign(static_cast<std::size_t>(w->size()), 0.0);
  const int big = s.burning_vertices().front();
  s.water_need[static_cast<std::size_t>(big)] = 7000;
  DcopModelBuilder builder(*w);
  DcopOptions o;
  o.domain_size = 4;
  std::vector<std::uint8_t> searched;
  const DcopModel m = builder.build(s, o, Deadline::never(), searched);
  ASSERT_EQ(m.agent_count(), 6);
  for (int a = 0; a < m.agent_count(); ++a) {
    const auto& d = m.domain[static_cast<std::size_t>(a)];
    EXPECT_EQ(d.size(), 4u);
    const int here = s.agent_vertex[static_cast<std::size_t>(m.agent[static_cast<std::size_t>(a)])];
    for (std::size_t k = 0; k < d.size(); ++k) {
      const int v = m.fire_vertex[static_cast<std::size_t>(d[k].fire)];
      EXPECT_TRUE(s.is_burning(v));
      EXPECT_TRUE(d[k].first_step == here || w->adjacent(here, d[k].first_step));
      EXPECT_LE(d[k].utility, m.value[static_cast<std::size_t>(d[k].fire)] + 1e-15);
      if (k > 0) {
        EXPECT_GE(d[k - 1].utility, d[k].utility);
      }
    }
  }
  for (int f = 0; f < m.fire_count(); ++f) {
    EXPECT_EQ(m.capacity[static_cast<std::size_t>(f)],
              m.fire_vertex[static_cast<std::size_t>(f)] == big ? 3 : 1);
  }
  // Zero budget: nobody searched.
  const DcopModel none = builder.build(s, o, Deadline::expired(), searched);
  EXPECT_EQ(none.agent_count(), 0);
  EXPECT_EQ(searched, std::vector<std::uint8_t>(6, 0));
}

TEST(Dsa, MoveRulesOfTheVariants) {
  for (bool conflict : {false, true}) {
    for (DsaVariant v : {DsaVariant::kA, DsaVariant::kB, DsaVariant::kC}) {
      EXPECT_TRUE(dsa_wants_move(v, 0.1, conflict));
      EXPECT_FALSE(dsa_wants_move(v, -0.1, conflict));
    }
  }
  EXPECT_FALSE(dsa_wants_move(DsaVariant::kA, 0.0, true));
  EXPECT_FALSE(dsa_wants_move(DsaVariant::kB, 0.0, false));
  EXPECT_TRUE(dsa_wants_move(DsaVariant::kB, 0.0, true));
  EXPECT_TRUE(dsa_wants_move(DsaVariant::kC, 0.0, false));
}

// One round from a tie: agent 0 stands on fire 0 (value 1, needs 2 brigades: under-assigned, a conflict),
// its alternative fire 1 is worth exactly as much (gain 0). Agent 1 sits on fire 2 with an equal-valued
// alternative fire 3 and no conflict. A stays put; B moves only the agent in conflict; C moves both.
TEST(Dsa, VariantsDifferOnTies) {
  const DcopModel m =
      hand_model({1.0, 1.0, 1.0, 1.0}, {2, 1, 1, 1}, {{{0, 1.0}, {1, 0.5}}, {{2, 0.7}, {3, 0.7}}});
  const std::vector<int> x{0, 0};
  ASSERT_DOUBLE_EQ(m.best_alternative(0, 0, m.counts(x)).second, 0.0);
  ASSERT_DOUBLE_EQ(m.best_alternative(1, 0, m.counts(x)).second, 0.0);
  DsaOptions o;
  o.activation = 1.0;
  const std::vector<std::pair<DsaVariant, std::vector<int>>> expected{
      {DsaVariant::kA, {0, 0}}, {DsaVariant::kB, {1, 0}}, {DsaVariant::kC, {1, 1}}};
  for (const auto& [variant, after] : expected) {
    o.variant = variant;
    std::mt19937_64 rng(1);
    EXPECT_EQ(dsa_round(m, o, rng, x), after) << "variant " << static_cast<int>(variant);
  }
  // Activation 0: nobody moves, whatever the gain.
  o.activation = 0.0;
  std::mt19937_64 rng(1);
  EXPECT_EQ(dsa_round(m, o, rng, {1, 0}), (std::vector<int>{1, 0}));
}

// Strict improvements only: DSA-A from a bad start (both on one single-brigade fire) ends in a local optimum,
// (a0 f1, a1 f0) = 1.7 or (a0 f0, a1 f1) = 1.1, from 0.8, where no brigade can gain alone.
TEST(Dsa, VariantAEndsInALocalOptimum) {
  const DcopModel m = hand_model({1.0, 1.0}, {1, 1}, {{{0, 0.9}, {1, 0.8}}, {{0, 0.9}, {1, 0.2}}});
  DsaOptions o;
  o.variant = DsaVariant::kA;
  ASSERT_NEAR(m.evaluate({0, 0}), 0.8, 1e-12);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    o.seed = seed;
    const DcopResult r = dsa_solve(m, o, Deadline::never(), {0, 0});
    EXPECT_TRUE(std::abs(r.value - 1.7) < 1e-12 || std::abs(r.value - 1.1) < 1e-12) << r.value;
    const std::vector<int> n = m.counts(r.slots);
    for (int a = 0; a < 2; ++a) {
      EXPECT_LT(m.best_alternative(a, r.slots[static_cast<std::size_t>(a)], n).second, 0.0);
    }
    EXPECT_EQ(r.iterations, o.iterations);
  }
}

// A chain f0 - a0 - f1 - a1 - f2 - a2 - f3 (a tree). dcop_greedy gets 1.0 + 0.3 + 0.2 = 1.5; the optimum
// (a0 f0, a1 f1, a2 f2) is 2.4. Max-Sum and binary Max-Sum are exact on trees.
TEST(MaxSum, FindsTheOptimumOnATreeShapedFactorGraph) {
  const DcopModel m = hand_model({1.0, 1.0, 1.0, 1.0}, {1, 1, 1, 1},
                                 {{{1, 1.0}, {0, 0.5}}, {{1, 0.9}, {2, 0.3}}, {{2, 1.0}, {3, 0.2}}});
  EXPECT_NEAR(dcop_greedy_assignment(m).value, 1.5, 1e-12);
  ASSERT_NEAR(brute_force_optimum(m), 2.4, 1e-12);
  MaxSumOptions o;
  for (double damping : {0.0, 0.5}) {
    o.damping = damping;
    const DcopResult a = max_sum_solve(m, o, Deadline::never());
    const DcopResult b = binary_max_sum_solve(m, o, Deadline::never());
    EXPECT_NEAR(a.value, 2.4, 1e-12) << "damping " << damping;
    EXPECT_NEAR(b.value, 2.4, 1e-12) << "damping " << damping;
    EXPECT_EQ(a.slots, (std::vector<int>{1, 0, 0}));
    EXPECT_EQ(b.slots, (std::vector<int>{1, 0, 0}));
  }
}

// Random chains of 2..5 agents (each agent's domain: its two neighbouring fires, random utilities and
// capacities): a tree every time; both Max-Sums reach the brute-force optimum.
TEST(MaxSum, RandomTreesReachTheBruteForceOptimum) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial) + " (seed 7)");
    const int agents = 2 + trial % 4;
    std::vector<double> value;
    std::vector<int> capacity;
    for (int f = 0; f <= agents; ++f) {
      value.push_back(0.5 + unit(rng));
      capacity.push_back(1 + static_cast<int>(unit(rng) * 2));
    }
    std::vector<std::vector<std::pair<int, double>>> domains;
    for (int a = 0; a < agents; ++a) {
      domains.push_back({{a, value[a] * unit(rng)}, {a + 1, value[a + 1] * unit(rng)}});
    }
    const DcopModel m = hand_model(value, capacity, domains);
    const double best = brute_force_optimum(m);
    MaxSumOptions o;
    EXPECT_NEAR(max_sum_solve(m, o, Deadline::never()).value, best, 1e-9);
    EXPECT_NEAR(binary_max_sum_solve(m, o, Deadline::never()).value, best, 1e-9);
  }
}

// out[i] = max_{x_-i} [F(1 + |x_-i|) + sum in_j x_j] - max_{x_-i} [F(|x_-i|) + sum in_j x_j], enumerated.
std::vector<double> brute_force_messages(const std::vector<double>& in, const std::vector<double>& factor) {
  const std::size_t n = in.size();
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    double on = -std::numeric_limits<double>::infinity();
    double off = on;
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
      if (mask & (1u << i)) {
        continue;
      }
      double sum = 0;
      int count = 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (mask & (1u << j)) {
          sum += in[j];
          ++count;
        }
      }
      on = std::max(on, factor[static_cast<std::size_t>(count) + 1] + sum);
      off = std::max(off, factor[static_cast<std::size_t>(count)] + sum);
    }
    out[i] = on - off;
  }
  return out;
}

TEST(BinaryMaxSum, CardinalityMessagesEqualBruteForce) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  const DcopModel fires = hand_model({1.0, 2.0}, {1, 3}, {});
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial) + " (seed 11)");
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 8);
    std::vector<double> in(n);
    for (double& x : in) {
      x = normal(rng);
    }
    if (trial % 5 == 0 && n > 1) {
      in[1] = in[0];  // ties
    }
    std::vector<double> factor(n + 1);
    for (std::size_t m = 0; m <= n; ++m) {
      // Arbitrary tables, and the model's own fire terms (over- and under-assignment).
      factor[m] = trial % 3 == 0 ? normal(rng) : fires.fire_term(trial % 3 - 1, static_cast<int>(m));
    }
    const std::vector<double> expected = brute_force_messages(in, factor);
    const std::vector<double> fast = cardinality_messages(in, factor);
    const std::vector<double> naive = cardinality_messages_naive(in, factor);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(fast[i], expected[i], 1e-12) << "variable " << i << " of " << n;
      EXPECT_NEAR(naive[i], expected[i], 1e-12) << "variable " << i << " of " << n;
    }
  }
}

// dsa_distributed starts its one round from what the agents said. Swapped commitments (the agent at road 0
// on the far fire 11, the one at road 9 on 10) are a local optimum for single moves: leaving one's fire
// over-assigns the other. So the round keeps them, where dsa, which never reads commitments, sends each to
// the fire near it. Without commitments, or with a fire outside an agent's domain, the greedy start stands.
TEST(DistributedDsa, TheRoundStartsFromTheCommitments) {
  auto w = corridor(1, 8, 50, 50);
  State s = State::make(*w, {0, 9}, std::vector<int>{10, 11});
  s.agent_commitment = {11, 10};
  auto distributed = make_planner("dsa_distributed", w, {{"activation", "1"}});
  const Plan kept = distributed->plan(s);
  ASSERT_EQ(kept.status, PlannerStatus::kApproximate) << kept.message;
  EXPECT_EQ(kept.agents[0].targets, (std::vector<int>{11}));
  EXPECT_EQ(kept.agents[1].targets, (std::vector<int>{10}));
  EXPECT_EQ(kept.next_vertices(), (std::vector<int>{1, 8}));  // each steps towards its own commitment
  EXPECT_EQ(kept.model_size.sweeps, 1);
  const Plan dsa = make_planner("dsa", w)->plan(s);
  EXPECT_EQ(dsa.agents[0].targets, (std::vector<int>{10}));
  EXPECT_EQ(dsa.agents[1].targets, (std::vector<int>{11}));
  for (const std::vector<int>& none :
       {std::vector<int>{}, std::vector<int>{-1, -1}, std::vector<int>{3, 5}}) {
    s.agent_commitment = none;
    const Plan p = distributed->plan(s);
    EXPECT_EQ(p.agents[0].targets, (std::vector<int>{10}));
    EXPECT_EQ(p.agents[1].targets, (std::vector<int>{11}));
  }
}

// Both agents said 10, a one-brigade fire: each gains by leaving it, and in one synchronous round on the same
// information both leave (activation 1), the thrashing DSA's activation damps; with activation 0 nobody
// moves. At 0.5 each agent's coin differs from step to step (steps_left), so over 200 steps each leaves in
// some and stays in others, and a state planned twice gives the same plan.
TEST(DistributedDsa, OneRoundAStepWithCoinsThatChangeWithTheStep) {
  auto w = corridor(1, 8, 50, 50);
  State s = State::make(*w, {0, 9}, std::vector<int>{10, 11});
  s.agent_commitment = {10, 10};
  const Plan all = make_planner("dsa_distributed", w, {{"activation", "1"}})->plan(s);
  EXPECT_EQ(all.agents[0].targets, (std::vector<int>{11}));
  EXPECT_EQ(all.agents[1].targets, (std::vector<int>{11}));
  const Plan none = make_planner("dsa_distributed", w, {{"activation", "0"}})->plan(s);
  EXPECT_EQ(none.agents[0].targets, (std::vector<int>{10}));
  EXPECT_EQ(none.agents[1].targets, (std::vector<int>{10}));
  auto half = make_planner("dsa_distributed", w);
  std::array<int, 2> left{};
  for (int step = 1; step <= 200; ++step) {
    s.steps_left = step;
    const Plan p = half->plan(s);
    EXPECT_EQ(half->plan(s).next_vertices(), p.next_vertices());
    for (std::size_t a = 0; a < 2; ++a) left[a] += p.agents[a].targets.front() == 11 ? 1 : 0;
  }
  for (std::size_t a = 0; a < 2; ++a) {
    EXPECT_GT(left[a], 60) << "agent " << a;
    EXPECT_LT(left[a], 140) << "agent " << a;
  }
}

TEST(DistributedDsa, ACommitmentListThatDoesNotFitTheStateIsInvalidInput) {
  auto w = corridor(1, 8, 50, 50);
  State s = State::make(*w, {0, 9}, std::vector<int>{10, 11});
  s.agent_commitment = {10};
  const Plan p = make_planner("dsa_distributed", w)->plan(s);
  EXPECT_EQ(p.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(p.message.find("agent_commitment has 1 entries for 2 agents"), std::string::npos) << p.message;
  s.agent_commitment = {10, 99};
  const Plan q = make_planner("dsa_distributed", w)->plan(s);
  EXPECT_EQ(q.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(q.message.find("agent 1 is committed to invalid vertex 99"), std::string::npos) << q.message;
}

class DcopPlanners : public ::testing::TestWithParam<std::string> {};

TEST_P(DcopPlanners, DeterministicForASeedAndNoStateBetweenCalls) {
  GridWorldSpec spec;
  spec.buildings = 120;
  auto w = std::make_shared<const World>(make_grid_world(spec));
  const State s = make_random_state(*w, 12, 20, 5);
  const State other = make_random_state(*w, 12, 20, 6);
  for (std::uint64_t seed : {1u, 9u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    auto a = make_planner(GetParam(), w, {{"seed", std::to_string(seed)}});
    auto b = make_planner(GetParam(), w, {{"seed", std::to_string(seed)}});
    const Plan first = a->plan(s);
    (void)a->plan(other);  // a call in between must not change the next one
    const Plan again = a->plan(s);
    const Plan fresh = b->plan(s);
    EXPECT_EQ(first.next_vertices(), again.next_vertices());
    EXPECT_EQ(first.next_vertices(), fresh.next_vertices());
    for (std::size_t i = 0; i < first.agents.size(); ++i) {
      EXPECT_EQ(first.agents[i].targets, fresh.agents[i].targets);
    }
    EXPECT_EQ(first.model_size.sweeps, fresh.model_size.sweeps);
  }
}

// The iterative allocators never end below their dcop_greedy start (they keep the best assignment seen).
TEST_P(DcopPlanners, NeverWorseThanTheGreedyStart) {
  GridWorldSpec spec;
  spec.buildings = 120;
  auto w = std::make_shared<const World>(make_grid_world(spec));
  DcopModelBuilder builder(*w);
  std::vector<std::uint8_t> searched;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    State s = make_random_state(*w, 16, 12, seed);
    s.water_need.assign(static_cast<std::size_t>(w->size()), 4000.0);  // every fire calls for 2
    const DcopModel m = builder.build(s, DcopOptions{}, Deadline::never(), searched);
    const double start = dcop_greedy_assignment(m).value;
    DcopResult r;
    if (GetParam() == "dsa") {
      r = dsa_solve(m, DsaOptions{}, Deadline::never(), dcop_greedy_assignment(m).slots);
    } else if (GetParam() == "max_sum") {
      r = max_sum_solve(m, MaxSumOptions{}, Deadline::never());
    } else if (GetParam() == "binary_max_sum") {
      r = binary_max_sum_solve(m, MaxSumOptions{}, Deadline::never());
    } else {
      r = dcop_greedy_assignment(m);
    }
    EXPECT_GE(r.value, start - 1e-15) << "seed " << seed;
    EXPECT_DOUBLE_EQ(r.value, m.evaluate(r.slots));
  }
}

TEST_P(DcopPlanners, ZeroBudgetGivesTheGreedyFallback) {
  GridWorldSpec spec;
  spec.buildings = 37;
  auto w = std::make_shared<const World>(make_grid_world(spec));
  const State s = make_random_state(*w, 8, 10, 5);
  const Plan p = make_planner(GetParam(), w)->plan(s, Deadline::expired());
  EXPECT_EQ(p.status, PlannerStatus::kTimeout);
  for (std::size_t i = 0; i < p.agents.size(); ++i) {
    EXPECT_TRUE(p.agents[i].fallback);
    const int from = s.agent_vertex[i];
    EXPECT_TRUE(p.agents[i].next_vertex == from || w->adjacent(from, p.agents[i].next_vertex));
  }
  // Run-to-deadline with a short deadline: a complete plan (no fallback) once the domains are built.
  if (GetParam() != "dcop_greedy") {
    auto q = make_planner(GetParam(), w, {{"run_to_deadline", "true"}});
    const Plan r = q->plan(s, Deadline::in(std::chrono::milliseconds(20)));
    EXPECT_NE(r.status, PlannerStatus::kInvalidInput);
    for (std::size_t i = 0; i < r.agents.size(); ++i) {
      const int from = s.agent_vertex[i];
      EXPECT_TRUE(r.agents[i].next_vertex == from || w->adjacent(from, r.agents[i].next_vertex));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, DcopPlanners, ::testing::ValuesIn(kDcopPlanners),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace rcrs::planner
