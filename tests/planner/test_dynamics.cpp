#include <gtest/gtest.h>

#include <map>

#include "planner/dynamics.h"
#include "test_worlds.h"

namespace rcrs::planner {
namespace {

using testing::building;
using testing::road;

// Buildings 0 (100 m^2), 1 (200), 2 (300) in a row 30 m apart, refuge 3 (400) next to 1; road 4 joins them
// all.
std::shared_ptr<World> row_world() {
  std::vector<testing::DrawnVertex> vs{building(0, 0, 100), building(30, 0, 200), building(60, 0, 300),
                                       building(30, 30, 400), road(30, -20)};
  vs[3].flammable = false;
  return testing::drawn_world(vs, {{0, 4}, {1, 4}, {2, 4}, {3, 4}});
}

TEST(Dynamics, RewardIsNoFireAreaOverAllBuildingArea) {
  auto w = row_world();
  Dynamics dyn(w);
  const std::vector<int> none;
  EXPECT_DOUBLE_EQ(dyn.reward(State::make(*w, {4}, none)), 1.0);
  const std::vector<int> fires{0, 2};
  EXPECT_DOUBLE_EQ(dyn.reward(State::make(*w, {4}, fires)), 600.0 / 1000.0);
}

TEST(Dynamics, IgnitionAddsPPerBurningNeighbourWithinD) {
  auto w = row_world();
  Dynamics dyn(w, FireModel{50.0, 0.05});
  const std::vector<int> fires{0, 2};
  const std::vector<double> q = dyn.ignition_probabilities(State::make(*w, {4}, fires).burning);
  EXPECT_DOUBLE_EQ(q[1], 0.10);  // two burning neighbours within 50 m (paper's example)
  EXPECT_DOUBLE_EQ(q[0], 0.0);   // burning already
  EXPECT_DOUBLE_EQ(q[3], 0.0);   // refuge never burns
  Dynamics short_range(w, FireModel{40.0, 0.05});
  const std::vector<int> one{0};
  EXPECT_DOUBLE_EQ(short_range.ignition_probabilities(State::make(*w, {4}, one).burning)[2],
                   0.0);                                                    // 60 m > 40 m
  EXPECT_THROW(Dynamics(w, FireModel{80.0, 0.05}), std::invalid_argument);  // beyond the near radius
  EXPECT_THROW(Dynamics(w, FireModel{50.0, 1.5}), std::invalid_argument);
}

TEST(Dynamics, AgentExtinguishesTheBuildingItMovesOnto) {
  auto w = row_world();
  Dynamics dyn(w, FireModel{50.0, 0.0});
  const std::vector<int> fires{0, 2};
  const State s = State::make(*w, {4}, fires);
  std::mt19937_64 rng(1);
  const std::vector<int> next{0};
  const State t = dyn.sample(s, next, rng);
  EXPECT_FALSE(t.is_burning(0));
  EXPECT_TRUE(t.is_burning(2));
  EXPECT_EQ(t.agent_vertex, next);
  const std::vector<int> bad{1};  // 4 -> 1 is an edge, fine; 0 -> 2 is not
  EXPECT_NO_THROW(dyn.sample(s, bad, rng));
  const State at0 = State::make(*w, {0}, fires);
  const std::vector<int> jump{2};
  EXPECT_THROW(dyn.sample(at0, jump, rng), std::invalid_argument);
}

TEST(Dynamics, ExactDistributionSumsToOneAndMatchesSampling) {
  auto w = row_world();
  Dynamics dyn(w, FireModel{50.0, 0.3});
  const std::vector<int> fires{1};  // neighbours 0 and 2 at 30 m may ignite; the refuge may not
  const State s = State::make(*w, {4}, fires);
  const std::vector<int> stay{4};
  const std::vector<FireOutcome> dist = dyn.distribution(s, stay);
  double total = 0;
  std::map<std::vector<std::uint8_t>, double> exact;
  for (const FireOutcome& o : dist) {
    total += o.probability;
    exact[o.burning] += o.probability;
    EXPECT_TRUE(o.burning[1]);  // keeps burning
    EXPECT_FALSE(o.burning[3]);
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  ASSERT_EQ(dist.size(), 4u);
  EXPECT_NEAR(exact[dist.back().burning], 0.3 * 0.3, 1e-12);  // both ignite
  const std::uint64_t seed = 20261212;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::map<std::vector<std::uint8_t>, int> counts;
  const int runs = 20000;
  for (int r = 0; r < runs; ++r) {
    ++counts[dyn.sample(s, stay, rng).burning];
  }
  for (const auto& [burning, p] : exact) {
    EXPECT_NEAR(counts[burning] / double(runs), p, 0.015);
  }
}

TEST(Dynamics, SamplingIsDeterministicForASeed) {
  auto w = row_world();
  Dynamics dyn(w, FireModel{50.0, 0.5});
  const std::vector<int> fires{1};
  const State s = State::make(*w, {4}, fires);
  const std::vector<int> stay{4};
  std::mt19937_64 a(7);
  std::mt19937_64 b(7);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(dyn.sample(s, stay, a).burning, dyn.sample(s, stay, b).burning);
  }
}

}  // namespace
}  // namespace rcrs::planner
