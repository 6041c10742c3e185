// Known-answer tests of the Rescue-SPATAP simulator on hand-made worlds (sim_test_worlds.h draws them).
#include "experiments/episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "planner/greedy_planner.h"
#include "planner/state.h"
#include "sim_test_worlds.h"

namespace rcrs::experiments {
namespace {

using testing::fork_world;
using testing::ScriptedPlanner;

planner::FireModel no_spread() {
  return {50.0, 0.0};
}

/// One scripted episode on the fork world: fire model `fire`, agents on `agents`, fires at `fires`, the
/// planner's `moves` (none: every agent stays), `horizon` steps, every step recorded.
EpisodeResult scripted_episode(planner::FireModel fire, std::vector<int> agents, std::vector<int> fires,
                               std::vector<std::vector<int>> moves, int horizon) {
  auto world = fork_world();
  const Simulator sim(world, fire);
  ScriptedPlanner planner(world, std::move(moves));
  const auto initial = planner::State::make(*world, std::move(agents), fires);
  EpisodeConfig config;
  config.horizon = horizon;
  config.record_steps = true;
  return sim.run(planner, initial, config);
}

TEST(Simulator, NoFireGivesRewardOneEveryStep) {
  const EpisodeResult r = scripted_episode(no_spread(), {0}, {}, {}, 5);
  EXPECT_DOUBLE_EQ(r.average_reward, 1.0);
  ASSERT_EQ(r.records.size(), 5u);
  for (const auto& rec : r.records) EXPECT_DOUBLE_EQ(rec.reward, 1.0);
  EXPECT_EQ(r.invalid_moves, 0);
  EXPECT_EQ(r.model_states_total, 5 * 7);
}

TEST(Simulator, RewardIsNoFireAreaShareAndExtinguishingHappensOnArrival) {
  // B (300 of 400 m²) burns, no spread. The agent waits on the road for two steps, then steps onto B.
  // Step rewards: 100/400, 100/400, then B is out: 1, 1.  Average over 4 steps = 0.625.
  const EpisodeResult r = scripted_episode(no_spread(), {0}, {2}, {{0}, {0}, {2}, {2}}, 4);
  ASSERT_EQ(r.records.size(), 4u);
  EXPECT_DOUBLE_EQ(r.records[0].reward, 0.25);
  EXPECT_DOUBLE_EQ(r.records[1].reward, 0.25);
  EXPECT_DOUBLE_EQ(r.records[2].reward, 1.0);
  EXPECT_DOUBLE_EQ(r.records[3].reward, 1.0);
  EXPECT_DOUBLE_EQ(r.average_reward, 0.625);
  EXPECT_DOUBLE_EQ(r.total_reward, 2.5);
  EXPECT_EQ(r.final_burning, 0);
  EXPECT_EQ(r.final_state.agent_vertex, std::vector<int>{2});
}

TEST(Simulator, CertainSpreadIgnitesTheNeighbourNextStep) {
  // p = 1: A burns, B is 20 m away (within d) and catches fire in the first step; nobody acts.
  const EpisodeResult r = scripted_episode({50.0, 1.0}, {0}, {1}, {}, 3);
  for (const auto& rec : r.records) {
    EXPECT_DOUBLE_EQ(rec.reward, 0.0);
    EXPECT_EQ(rec.burning, 2);
  }
  EXPECT_EQ(r.final_burning, 2);
}

TEST(Simulator, SpreadOutsideDistanceNeverHappens) {
  // d = 10 m < the 20 m gap: even p = 1 does not spread.
  const EpisodeResult r = scripted_episode({10.0, 1.0}, {0}, {1}, {}, 10);
  EXPECT_DOUBLE_EQ(r.average_reward, 0.75);  // only A (100 of 400 m²) burns, every step
  EXPECT_EQ(r.final_burning, 1);
}

TEST(Simulator, AnAgentOnABuildingKeepsItFromIgniting) {
  // p = 1 from A to B, but the agent stands on B: B stays `no fire`; reward 300/400 every step.
  const EpisodeResult r = scripted_episode({50.0, 1.0}, {2}, {1}, {}, 6);
  EXPECT_DOUBLE_EQ(r.average_reward, 0.75);
}

TEST(Simulator, IgnitionFrequencyMatchesP) {
  // One step, A burns, B ignites with p = 0.3: the mean reward is 0.75 * (1 - 0.3) + 0 * 0.3 = 0.525 in
  // expectation (step reward: B's 300 m² are lost when it ignites, A's 100 m² always).
  auto world = fork_world();
  const Simulator sim(world, {50.0, 0.3});
  const auto initial = planner::State::make(*world, {0}, std::vector<int>{1});
  const int n = 4000;
  int ignited = 0;
  for (int s = 0; s < n; ++s) {
    ScriptedPlanner planner(world, {});
    EpisodeConfig config;
    config.horizon = 1;
    config.fire_seed = static_cast<std::uint64_t>(1000 + s);
    const EpisodeResult r = sim.run(planner, initial, config);
    ignited += r.final_burning == 2 ? 1 : 0;
  }
  const double f = static_cast<double>(ignited) / n;
  // 4000 Bernoulli(0.3) draws: sd 0.0072; 5 sd tolerance.
  EXPECT_NEAR(f, 0.3, 0.036) << "seeds 1000.." << 1000 + n - 1;
}

TEST(Simulator, DeterministicForAFireSeed) {
  auto world = fork_world();
  const Simulator sim(world, {50.0, 0.5});
  const auto initial = planner::State::make(*world, {0}, std::vector<int>{1});
  auto run = [&](std::uint64_t seed) {
    ScriptedPlanner planner(world, {{0}, {1}, {0}, {2}, {0}, {1}});
    EpisodeConfig config;
    config.horizon = 12;
    config.fire_seed = seed;
    config.record_steps = true;
    std::vector<double> rewards;
    for (const auto& rec : sim.run(planner, initial, config).records) rewards.push_back(rec.reward);
    return rewards;
  };
  EXPECT_EQ(run(42), run(42));
  int different = 0;
  for (std::uint64_t s = 1; s <= 20; ++s) different += run(s) != run(42) ? 1 : 0;
  EXPECT_GT(different, 0);
}

TEST(Simulator, PlannerSeesStepsLeftCountingDown) {
  auto world = fork_world();
  const Simulator sim(world, no_spread());
  ScriptedPlanner planner(world, {});
  const auto initial = planner::State::make(*world, {0, 1}, std::vector<int>{2});
  EpisodeConfig config;
  config.horizon = 4;
  sim.run(planner, initial, config);
  EXPECT_EQ(planner.seen_steps_left, (std::vector<int>{4, 3, 2, 1}));
}

// A planner that carries its allocation over (dsa_distributed) is shown, from the second step on, the first
// target each agent's last plan gave it, as a radio without loss would tell it; others are shown none.
TEST(Simulator, APlannerThatReadsCommitmentsSeesTheLastPlansTargets) {
  auto world = fork_world();
  const Simulator sim(world, no_spread());
  const auto initial = planner::State::make(*world, {0, 1}, std::vector<int>{2});
  EpisodeConfig config;
  config.horizon = 3;
  ScriptedPlanner reading(world, {});
  reading.reading_commitments = true;
  reading.targets = {2, -1};
  sim.run(reading, initial, config);
  EXPECT_EQ(reading.seen_commitments, (std::vector<std::vector<int>>{{}, {2, -1}, {2, -1}}));
  ScriptedPlanner plain(world, {});
  plain.targets = {2, -1};
  sim.run(plain, initial, config);
  EXPECT_EQ(plain.seen_commitments, (std::vector<std::vector<int>>(3)));
}

TEST(Simulator, GreedyPutsOutTheOnlyFireAtOnce) {
  // Known answer: the agent on the road goes straight to B and puts it out in step 0: reward 1 every step.
  auto world = fork_world();
  const Simulator sim(world, no_spread());
  planner::GreedyPlanner greedy(world);
  const auto initial = planner::State::make(*world, {0}, std::vector<int>{2});
  EpisodeConfig config;
  config.horizon = 5;
  const EpisodeResult r = sim.run(greedy, initial, config);
  EXPECT_DOUBLE_EQ(r.average_reward, 1.0);
  EXPECT_EQ(r.invalid_moves, 0);
}

TEST(Simulator, RejectsMisuse) {
  auto world = fork_world();
  auto other = fork_world();
  const Simulator sim(world, no_spread());
  ScriptedPlanner foreign(other, {});
  const auto initial = planner::State::make(*world, {0}, std::vector<int>{2});
  EXPECT_THROW(sim.run(foreign, initial, {}), std::invalid_argument);
  ScriptedPlanner planner(world, {});
  EpisodeConfig zero;
  zero.horizon = 0;
  EXPECT_THROW(sim.run(planner, initial, zero), std::invalid_argument);
  planner::State bad = initial;
  bad.agent_vertex = {17};
  EXPECT_THROW(sim.run(planner, bad, {}), std::invalid_argument);
  EXPECT_THROW(Simulator(nullptr), std::invalid_argument);
  EXPECT_THROW(Simulator(world, {80.0, 0.05}), std::invalid_argument);  // d beyond the 50 m near radius
}

}  // namespace
}  // namespace rcrs::experiments
