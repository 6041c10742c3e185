// Optimal against brute-force enumeration, and every other planner's exact policy value against Optimal's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planner/dynamics.h"
#include "planner/grid_world.h"
#include "planner/optimal_planner.h"
#include "planner/policy_evaluation.h"
#include "planner/registry.h"
#include "test_worlds.h"

namespace rcrs::planner {
namespace {

using testing::building;
using testing::road;

// Three buildings (100, 200, 300 m^2) 20 m apart along three roads: r0 - r1 - r2, b3 off r0, b4 off r1, b5
// off r2.
std::shared_ptr<World> tiny_world() {
  return testing::drawn_world({road(0, 0), road(20, 0), road(40, 0), building(0, 10, 100),
                               building(20, 10, 200), building(40, 10, 300)},
                              {{0, 1}, {1, 2}, {0, 3}, {1, 4}, {2, 5}});
}

// max over joint moves of the expected reward, enumerated recursively (no value iteration, no sharing).
double brute_force(const Dynamics& dyn, const State& s, int horizon) {
  if (horizon == 0) {
    return 0.0;
  }
  const World& w = dyn.world();
  std::vector<std::vector<int>> moves;
  for (int v : s.agent_vertex) {
    std::vector<int> m{v};
    for (const Neighbour& n : w.neighbours(v)) {
      m.push_back(n.vertex);
    }
    moves.push_back(m);
  }
  double best = -1;
  std::vector<std::size_t> choice(moves.size(), 0);
  while (true) {
    std::vector<int> next;
    for (std::size_t i = 0; i < moves.size(); ++i) {
      next.push_back(moves[i][choice[i]]);
    }
    double value = 0;
    for (FireOutcome& o : dyn.distribution(s, next)) {
      const double r = dyn.reward(o.burning);
      const double p = o.probability;
      value += p * (r + brute_force(dyn, Dynamics::successor(s, next, std::move(o.burning)), horizon - 1));
    }
    best = std::max(best, value);
    std::size_t i = 0;
    while (i < choice.size() && ++choice[i] == moves[i].size()) {
      choice[i++] = 0;
    }
    if (i == choice.size()) {
      break;
    }
  }
  return best;
}

std::vector<State> tiny_states(const World& w) {
  std::vector<State> out;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    out.push_back(make_random_state(w, 2, 1 + seed % 2, seed));
  }
  out.push_back(State::make(w, {0, 0}, std::vector<int>{5}));     // both far from the big fire
  out.push_back(State::make(w, {3, 5}, std::vector<int>{3, 4}));  // agents on buildings
  return out;
}

TEST(Optimal, EqualsBruteForceOnATinyWorld) {
  auto w = tiny_world();
  const double p = 0.3;  // spread matters within three steps
  Dynamics dyn(w, FireModel{50.0, p});
  auto opt = std::make_unique<OptimalPlanner>(w);
  opt->params().set_double("p", p);
  opt->params().set_int("horizon", 3);
  int index = 0;
  for (const State& s : tiny_states(*w)) {
    SCOPED_TRACE("state " + std::to_string(index++) + " (seeds 1-4, then hand-placed)");
    const double expected = brute_force(dyn, s, 3);
    EXPECT_NEAR(opt->optimal_value(s, 3), expected, 1e-9);
    State with_horizon = s;
    with_horizon.steps_left = 3;
    const Plan plan = opt->plan(with_horizon);
    EXPECT_EQ(plan.status, PlannerStatus::kExact);
    EXPECT_NEAR(plan.expected_value, expected, 1e-9);
    EXPECT_EQ(plan.model_size.states, 36 * 8);  // 6^2 positions x 2^3 fire states
    for (int h = 1; h <= 2; ++h) {
      EXPECT_NEAR(opt->optimal_value(s, h), brute_force(dyn, s, h), 1e-9);
    }
  }
}

TEST(Optimal, NoOtherPlannerBeatsOptimalOverTheFullMmdp) {
  auto w = tiny_world();
  const double p = 0.3;
  Dynamics dyn(w, FireModel{50.0, p});
  auto opt = std::make_unique<OptimalPlanner>(w);
  opt->params().set_double("p", p);
  opt->params().set_int("horizon", 4);
  for (int horizon : {3, 4}) {
    int index = 0;
    for (const State& s : tiny_states(*w)) {
      const double best = opt->optimal_value(s, horizon);
      SCOPED_TRACE("horizon " + std::to_string(horizon) + ", state " + std::to_string(index++));
      EXPECT_NEAR(exact_policy_value(dyn, *opt, s, horizon), best, 1e-9);  // Optimal follows its own values
      for (const std::string& name : PlannerRegistry::builtin().names()) {
        if (name == "optimal") {
          continue;
        }
        for (std::uint64_t seed : {1u, 2u}) {
          auto planner = make_planner(name, w, {{"seed", std::to_string(seed)}});
          const double value = exact_policy_value(dyn, *planner, s, horizon);
          EXPECT_LE(value, best + 1e-9) << name << " seed " << seed;
          EXPECT_GE(value, 0.0);
        }
      }
    }
  }
}

TEST(Optimal, TooLargeIsInvalidInputNamingTheSize) {
  GridWorldSpec spec;
  spec.buildings = 37;
  auto w = std::make_shared<const World>(make_grid_world(spec));
  const State s = make_random_state(*w, 2, 3, 1);
  auto opt = make_planner("optimal", w, {{"max_fire_buildings", "24"}});
  const Plan p = opt->plan(s);
  EXPECT_EQ(p.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(p.message.find("max_fire_buildings"), std::string::npos) << p.message;
  EXPECT_NE(p.message.find(std::to_string(w->size()) + "^2 positions x 2^37"), std::string::npos)
      << p.message;
  Dynamics dyn(w);
  EXPECT_TRUE(dyn.valid_joint_move(s, p.next_vertices()));  // greedy fallback
  for (const AgentPlan& a : p.agents) {
    EXPECT_TRUE(a.fallback);
  }
  // A small world over the state limit: 12^2 x 2^5 = 4608 states.
  auto small = std::make_shared<const World>(make_district(5, 12, 11));
  const State t = make_random_state(*small, 2, 1, 1);
  const Plan q = make_planner("optimal", small, {{"max_joint_states", "4000"}})->plan(t);
  EXPECT_EQ(q.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(q.message.find("12^2 positions x 2^5 fire states = 4608 states exceeds max_joint_states = 4000"),
            std::string::npos)
      << q.message;
}

TEST(Optimal, DeadlineGivesTimeoutThenResumes) {
  auto w = std::make_shared<const World>(make_district(5, 12, 11));
  const State s = make_random_state(*w, 2, 2, 4);
  auto opt = make_planner("optimal", w, {{"horizon", "6"}});
  const Plan first = opt->plan(s, Deadline::expired());
  EXPECT_EQ(first.status, PlannerStatus::kTimeout);
  Dynamics dyn(w);
  EXPECT_TRUE(dyn.valid_joint_move(s, first.next_vertices()));
  const Plan second = opt->plan(s);
  EXPECT_EQ(second.status, PlannerStatus::kExact);
  EXPECT_EQ(second.model_size.sweeps, 6);
  EXPECT_EQ(second.model_size.states, 144 * 32);
  EXPECT_GT(second.expected_value, 0.0);
  EXPECT_LE(second.expected_value, 6.0);
  // Cached: a third call is the same plan.
  EXPECT_EQ(opt->plan(s).next_vertices(), second.next_vertices());
}

}  // namespace
}  // namespace rcrs::planner
