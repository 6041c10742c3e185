// The one suite every registered planner must pass (OMPL's PlannerTest idea): valid moves only, repeated
// plans, zero and tiny budgets, no fire, every agent on one vertex, a disconnected graph, more agents than
// fires.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "planner/dynamics.h"
#include "planner/grid_world.h"
#include "planner/plan_memo.h"
#include "planner/registry.h"
#include "plan_compare.h"
#include "test_worlds.h"

namespace rcrs::planner {
namespace {

using testing::expect_same_plan;

class PlannerSuite : public ::testing::TestWithParam<std::string> {
 protected:
  static std::shared_ptr<const World> small_district() {
    static auto w = std::make_shared<const World>(make_district(5, 12, 11));
    return w;
  }
  // 3 buildings on 8 vertices: small enough for Optimal with 4 agents (8^4 x 2^3 states) under sanitizers.
  static std::shared_ptr<const World> tiny_district() {
    static auto w = std::make_shared<const World>(make_district(3, 8, 11));
    return w;
  }
  static std::shared_ptr<const World> town() {
    static auto w = [] {
      GridWorldSpec spec;
      spec.buildings = 37;
      spec.non_flammable_fraction = 0.05;
      return std::make_shared<const World>(make_grid_world(spec));
    }();
    return w;
  }
  std::unique_ptr<Planner> make(std::shared_ptr<const World> w, std::uint64_t seed = 1) const {
    return make_planner(GetParam(), std::move(w), {{"seed", std::to_string(seed)}});
  }
  static void expect_valid(const World& w, const State& s, const Plan& p) {
    ASSERT_EQ(p.agents.size(), s.agent_vertex.size());
    for (std::size_t i = 0; i < p.agents.size(); ++i) {
      const int from = s.agent_vertex[i];
      const int to = p.agents[i].next_vertex;
      EXPECT_TRUE(to == from || w.adjacent(from, to)) << "agent " << i << ": " << from << " -> " << to;
      for (int t : p.agents[i].targets) {
        EXPECT_TRUE(w.valid(t) && s.is_burning(t)) << "agent " << i << " target " << t << " does not burn";
      }
    }
    EXPECT_NE(p.status, PlannerStatus::kInvalidInput) << p.message;
  }
};

TEST_P(PlannerSuite, ValidMovesOnlyAlongEpisodes) {
  for (const auto& w : {small_district(), town()}) {
    Dynamics dyn(w);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", world of " + std::to_string(w->size()) + " vertices");
      auto planner = make(w, seed);
      const int agents = w->size() > 20 ? 8 : 2;
      const int fires = w->size() > 20 ? 10 : 2;
      State s = make_random_state(*w, agents, fires, seed);
      std::mt19937_64 rng(seed);
      for (int step = 0; step < 5; ++step) {
        const Plan p = planner->plan(s, Deadline::in(std::chrono::seconds(5)));
        if (GetParam() == "optimal" && w->size() > 20) {
          // Too large for the exact MMDP: invalid input naming the size, but still a valid (greedy) plan.
          EXPECT_EQ(p.status, PlannerStatus::kInvalidInput);
          EXPECT_NE(p.message.find("states"), std::string::npos) << p.message;
          EXPECT_TRUE(dyn.valid_joint_move(s, p.next_vertices()));
        } else {
          expect_valid(*w, s, p);
        }
        s = dyn.sample(s, p.next_vertices(), rng);
      }
    }
  }
}

TEST_P(PlannerSuite, RepeatedPlansAreDeterministicForASeed) {
  auto w = small_district();
  for (std::uint64_t seed : {3u, 17u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const State s = make_random_state(*w, 2, 2, seed);
    auto a = make(w, seed);
    auto b = make(w, seed);
    for (int i = 0; i < 3; ++i) {
      const Plan pa = a->plan(s);
      const Plan pb = b->plan(s);
      EXPECT_EQ(pa.next_vertices(), pb.next_vertices());
      EXPECT_EQ(pa.status, pb.status);
      for (std::size_t j = 0; j < pa.agents.size(); ++j) {
        EXPECT_EQ(pa.agents[j].targets, pb.agents[j].targets);
      }
      expect_valid(*w, s, pa);
    }
  }
}

// Nothing a call leaves behind (caches, scratch, a contracted graph) changes the next call's result: planning
// A, then B, then A again on one instance gives the first plan again. Random's only state is its random
// stream, so its third plan is compared with an instance that planned A three times.
TEST_P(PlannerSuite, APlanDoesNotDependOnThePreviousCalls) {
  for (const auto& w : {small_district(), town()}) {
    SCOPED_TRACE("world of " + std::to_string(w->size()) + " vertices");
    const int fires = w->size() > 20 ? 12 : 3;
    const State a = make_random_state(*w, 3, fires, 5);
    const State b = make_random_state(*w, 3, fires + 2, 9);
    auto planner = make(w);
    const Plan first = planner->plan(a);
    planner->plan(b);
    const Plan third = planner->plan(a);
    if (GetParam() == "random") {
      auto reference = make(w);
      reference->plan(a);
      reference->plan(a);
      expect_same_plan(third, reference->plan(a));
    } else {
      expect_same_plan(third, first);
    }
  }
}

// A shared plan memo (plan_memo.h) changes no plan: A, B, A planned by two instances sharing a memo give what
// one instance without a memo gives; a pure planner is served the repeated states, an impure one never.
TEST_P(PlannerSuite, APlanMemoChangesNoPlan) {
  const auto w = town();
  const State a = make_random_state(*w, 3, 12, 5);
  const State b = make_random_state(*w, 3, 14, 9);
  auto memo = std::make_shared<PlanMemo>();
  auto first = make(w);
  auto second = make(w);
  first->set_plan_memo(memo);
  second->set_plan_memo(memo);
  auto alone = make(w);
  for (const State* s : {&a, &b, &a}) {
    const Plan reference = alone->plan(*s);
    expect_same_plan(first->plan(*s), reference);
    expect_same_plan(second->plan(*s), reference);
  }
  if (first->pure()) {
    EXPECT_EQ(memo->stats().hits, 4u);  // second's three, first's repeat of A
    EXPECT_EQ(memo->stats().stored, 2u);
  } else {
    EXPECT_EQ(memo->stats().hits + memo->stats().stored, 0u);
  }
}

TEST_P(PlannerSuite, ZeroAndTinyBudgetsStillGiveValidPlans) {
  for (const auto& w : {small_district(), town()}) {
    const int agents = w->size() > 20 ? 8 : 2;
    const State s = make_random_state(*w, agents, agents > 2 ? 10 : 2, 5);
    auto planner = make(w);
    for (auto deadline :
         {Deadline::expired(), Deadline::in(std::chrono::microseconds(1)), Deadline::in({})}) {
      const Plan p = planner->plan(s, deadline);
      if (GetParam() == "optimal" && w->size() > 20) {
        EXPECT_EQ(p.status, PlannerStatus::kInvalidInput);
        continue;
      }
      expect_valid(*w, s, p);
      for (const AgentPlan& a : p.agents) {
        EXPECT_GE(a.next_vertex, 0);
      }
    }
  }
  // A planner that did not finish says so.
  auto w = town();
  const State s = make_random_state(*w, 8, 10, 5);
  const Plan p = make(w)->plan(s, Deadline::expired());
  if (GetParam() == "spatap_ext" || GetParam() == "sa" || GetParam() == "spatap") {
    EXPECT_EQ(p.status, PlannerStatus::kTimeout);
    for (const AgentPlan& a : p.agents) {
      EXPECT_TRUE(a.fallback);
    }
  }
}

TEST_P(PlannerSuite, NoFireMeansNoTargets) {
  auto w = small_district();
  const State s = make_random_state(*w, 2, 0, 9);
  const Plan p = make(w)->plan(s);
  expect_valid(*w, s, p);
  for (const AgentPlan& a : p.agents) {
    EXPECT_TRUE(a.targets.empty());
  }
}

TEST_P(PlannerSuite, EveryAgentOnOneVertex) {
  auto w = tiny_district();
  State s = make_random_state(*w, 3, 3, 21);
  s.agent_vertex.assign(3, s.agent_vertex[0]);
  const Plan p = make(w)->plan(s);
  expect_valid(*w, s, p);
  if (GetParam() == "greedy" || GetParam() == "spatap_ext") {  // they coordinate targets: all different
    ASSERT_FALSE(p.agents[0].targets.empty());
    ASSERT_FALSE(p.agents[1].targets.empty());
    ASSERT_FALSE(p.agents[2].targets.empty());
    EXPECT_NE(p.agents[0].targets[0], p.agents[1].targets[0]);
    EXPECT_NE(p.agents[0].targets[0], p.agents[2].targets[0]);
    EXPECT_NE(p.agents[1].targets[0], p.agents[2].targets[0]);
  }
}

TEST_P(PlannerSuite, DisconnectedGraph) {
  using testing::building;
  using testing::road;
  // Component A: 0 - 1 - [2 fire];  component B: 3 - [4]; an isolated road 5.
  auto w = testing::drawn_world(
      {road(0, 0), road(10, 0), building(20, 0, 50), road(500, 0), building(510, 0, 50), road(900, 900)},
      {{0, 1}, {1, 2}, {3, 4}});
  const std::vector<int> fire{2};
  const State s = State::make(*w, {0, 3, 5}, fire);
  const Plan p = make(w)->plan(s);
  expect_valid(*w, s, p);
  EXPECT_EQ(p.agents[2].next_vertex, 5);  // nowhere to go
  if (GetParam() != "random") {
    EXPECT_EQ(p.agents[0].next_vertex, 1);  // the only agent that can reach the fire goes for it
  }
}

TEST_P(PlannerSuite, MoreAgentsThanFires) {
  auto w = tiny_district();
  const State s = make_random_state(*w, 4, 1, 33);
  const Plan p = make(w)->plan(s);
  expect_valid(*w, s, p);
  if (GetParam() != "random") {
    int on_fire = 0;
    for (const AgentPlan& a : p.agents) {
      on_fire += a.targets.empty() ? 0 : 1;
    }
    EXPECT_GE(on_fire, 1);
  }
}

TEST_P(PlannerSuite, NoAgentsAndNoBuildings) {
  auto w = small_district();
  const State none = make_random_state(*w, 0, 2, 4);
  const Plan p = make(w)->plan(none);
  EXPECT_TRUE(p.agents.empty());
  EXPECT_NE(p.status, PlannerStatus::kInvalidInput) << p.message;
  auto roads = testing::drawn_world({testing::road(0, 0), testing::road(10, 0)}, {{0, 1}});
  const State s = State::make(*roads, {0, 1}, std::vector<int>{});
  const Plan q = make(roads)->plan(s);
  expect_valid(*roads, s, q);
}

TEST_P(PlannerSuite, InvalidStateIsReportedNotThrown) {
  auto w = small_district();
  State s = make_random_state(*w, 2, 1, 1);
  s.agent_vertex[1] = w->size() + 3;
  Plan p;
  EXPECT_NO_THROW(p = make(w)->plan(s));
  EXPECT_EQ(p.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(p.message.find("agent 1"), std::string::npos) << p.message;
  EXPECT_EQ(p.agents[0].next_vertex, s.agent_vertex[0]);
  EXPECT_EQ(p.agents[1].next_vertex, -1);
  State short_fire = make_random_state(*w, 1, 1, 1);
  short_fire.burning.pop_back();
  EXPECT_EQ(make(w)->plan(short_fire).status, PlannerStatus::kInvalidInput);
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, PlannerSuite, ::testing::ValuesIn(PlannerRegistry::builtin().names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace rcrs::planner
