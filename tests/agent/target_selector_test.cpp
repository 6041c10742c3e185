// A brigade's choice of target: its own plan (first in centre mode), the station's fresh assignment, the
// last target while the budget is spent, the fallback; and what the decision log keeps of the plan.

#include "agent/target_selector.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "agent/decision_log.h"
#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

using testing::chain_world;
using testing::see_building;
using testing::see_self;

TeamPlannerSettings greedy() {
  TeamPlannerSettings s;
  s.planner = "greedy";
  return s;
}

SelectorSettings with_follow_known(SelectorSettings s, bool follow_known) {
  s.follow_known = follow_known;
  return s;
}

/// Brigade 301 of the two-brigade chain world, selecting with the greedy planner.
struct Selection {
  explicit Selection(bool centre, bool follow_known = true, std::vector<Entity> entities = chain_world(2))
      : world(301, std::move(entities)),
        graph(std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(world.table()))),
        planner(graph, greedy(), FireRules{}),
        selector(&planner, with_follow_known(SelectorSettings{centre, true, 3, {}}, follow_known)) {
    budget.configure(1e6, 1);
  }
  TargetChoice at(int t, std::vector<EntityChange> seen, const std::optional<AssignmentMessage>& heard = {},
                  int water = 15000) {
    ChangeSet cs;
    cs.changes = std::move(seen);
    cs.changes.push_back(see_self(301, 1, 0, 0, water));
    world.apply_sense(t, cs);
    budget.begin(t);
    TargetChoice c = selector.select(world, heard, budget);
    budget.end();
    return c;
  }
  WorldModel world;
  std::shared_ptr<const map::PlanningGraph> graph;
  TeamPlanner planner;
  TargetSelector selector;
  CycleBudget budget;
};

TEST(TargetSelector, DecentralisedBrigadesPlanForTheTeam) {
  Selection s(false);
  const TargetChoice c = s.at(3, {see_building(101, 1), see_building(104, 1)});
  EXPECT_EQ(c.mode, "decentralised");
  EXPECT_EQ(c.target, 101);  // the nearer fire
  EXPECT_NE(c.status, "-");
  EXPECT_EQ(c.fires, 2);
  ASSERT_NE(c.targets, nullptr);
  EXPECT_EQ(c.targets->at(302), std::vector<EntityId>{104});
  EXPECT_EQ(c.planned_fires(), (std::vector<EntityId>{101, 104}));
  ASSERT_TRUE(c.own_step.has_value());
  EXPECT_EQ(c.own_step->cluster, -1);  // greedy has no clusters
  EXPECT_FALSE(c.own_step->fallback);
  EXPECT_EQ(c.own_step->next_area, 101);  // the planner's graph steps straight into the building
  EXPECT_EQ(s.selector.fallback_cycles(), 0);
  EXPECT_EQ(s.selector.assigned_cycles(), 0);
}

TEST(TargetSelector, CentreModeActsOnItsOwnPlanFirst) {
  Selection s(true);
  const TargetChoice c = s.at(4, {see_building(101, 1)}, AssignmentMessage{3, {{301, 105}, {302, 0}}});
  EXPECT_EQ(c.mode, "own plan (centre)");
  EXPECT_EQ(c.target, 101);
  EXPECT_EQ(s.selector.assigned_cycles(), 0);
}

TEST(TargetSelector, AFreshAssignmentServesABrigadeItsOwnPlanLeavesIdle) {
  Selection s(true);
  const TargetChoice c = s.at(4, {}, AssignmentMessage{3, {{301, 105}, {302, 0}}});
  EXPECT_EQ(c.mode, "assigned");
  EXPECT_EQ(c.target, 105);
  ASSERT_NE(c.targets, nullptr);
  EXPECT_EQ(c.targets->at(301), std::vector<EntityId>{105});
  EXPECT_TRUE(c.targets->at(302).empty());
  EXPECT_EQ(c.searchers, std::vector<EntityId>{302});
  EXPECT_FALSE(c.own_step.has_value()) << "the target is the station's, not the own plan's";
  EXPECT_EQ(s.selector.assigned_cycles(), 1);
  // A target seen out since the station's cycle is dropped: the brigade searches.
  const TargetChoice out = s.at(5, {see_building(105, 8)}, AssignmentMessage{3, {{301, 105}}});
  EXPECT_EQ(out.mode, "assigned");
  EXPECT_EQ(out.target, 0);
  // Older than the timeout (3 cycles): the brigade falls back on its own plan.
  const TargetChoice stale = s.at(7, {}, AssignmentMessage{3, {{301, 105}}});
  EXPECT_EQ(stale.mode, "fallback");
  EXPECT_EQ(s.selector.fallback_cycles(), 1);
  EXPECT_EQ(s.selector.assigned_cycles(), 2);
}

TEST(TargetSelector, WithoutFollowKnownTheOwnPlanLeavingAKnownFireOutIsNotOverruled) {
  // No refuge and 500 litres left: the own plan leaves the known fire at 106 (600 m2) out, as beyond what
  // the team's water can save, while the station (older reports) assigns 301 to it.
  const AssignmentMessage to_known{3, {{301, 106}, {302, 106}}};
  Selection follows(true, true, chain_world(2, false, true, 500));
  const TargetChoice a = follows.at(4, {see_building(106, 1)}, to_known, 500);
  EXPECT_EQ(a.mode, "assigned");
  EXPECT_EQ(a.target, 106);
  Selection own(true, /*follow_known=*/false, chain_world(2, false, true, 500));
  const TargetChoice b = own.at(4, {see_building(106, 1)}, to_known, 500);
  EXPECT_EQ(b.target, 0) << "its own plan weighed fire 106 and left 301 without it";
  EXPECT_NE(b.mode, "assigned");
  EXPECT_EQ(own.selector.assigned_cycles(), 0);
  // A fire the brigade does not know burning is the station's news: it is followed.
  Selection unaware(true, /*follow_known=*/false);
  const TargetChoice c = unaware.at(4, {}, AssignmentMessage{3, {{301, 105}, {302, 0}}});
  EXPECT_EQ(c.mode, "assigned");
  EXPECT_EQ(c.target, 105);
  EXPECT_EQ(unaware.selector.assigned_cycles(), 1);
}

TEST(TargetSelector, ASpentBudgetKeepsTheLastTargetWhileItBurns) {
  Selection s(true);
  ASSERT_EQ(s.at(3, {see_building(101, 1)}).target, 101);
  s.budget.configure(0, 1);  // every cycle's budget is spent from now on
  const TargetChoice kept = s.at(4, {});
  EXPECT_EQ(kept.mode, "kept (budget spent)");
  EXPECT_EQ(kept.status, "skipped");
  EXPECT_EQ(kept.target, 101);
  // Put out: nothing to keep, and no plan either (even a fallback plan is too dear once the budget is
  // spent): the brigade searches.
  const TargetChoice after = s.at(5, {see_building(101, 8)});
  EXPECT_EQ(after.mode, "skipped (budget spent)");
  EXPECT_EQ(after.status, "skipped");
  EXPECT_EQ(after.target, 0);
  EXPECT_EQ(s.selector.fallback_cycles(), 0);
}

TEST(DecisionLog, TheWriterThreadWritesInBatchesInOrderAndFlushAndDestructionWriteTheRest) {
  const auto path = std::filesystem::temp_directory_path() / ("decisions-batch-" + std::to_string(::getpid()) + ".jsonl");
  const auto cycles_in_file = [&] {
    std::ifstream in(path);
    std::vector<int> cycles;
    for (std::string line; std::getline(in, line);) {
      const auto j = nlohmann::json::parse(line);  // whole lines only
      EXPECT_TRUE(j.is_object()) << line;
      cycles.push_back(j.at("cycle").get<int>());
    }
    return cycles;
  };
  const auto ascending = [](int from, int to) {
    std::vector<int> v;
    for (int i = from; i < to; ++i) v.push_back(i);
    return v;
  };
  {
    DecisionLog log(path.string(), std::chrono::hours(1));
    DecisionRecord r;
    for (int i = 0; i < 10; ++i) {
      r.cycle = i;
      log.write(r);
    }
    EXPECT_EQ(log.lines(), 10u);
    EXPECT_TRUE(cycles_in_file().empty()) << "not due yet: no write per line";
    log.flush();
    EXPECT_EQ(cycles_in_file(), ascending(0, 10)) << "flush writes all, in order";
    // A full batch wakes the writer long before the hour is due.
    r.why = std::string(100, 'x');
    const int n = 10 + static_cast<int>(DecisionLog::kBatchRecords) + 5;
    for (int i = 10; i < n; ++i) {
      r.cycle = i;
      log.write(r);
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (cycles_in_file().size() <= 10u && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const std::vector<int> early = cycles_in_file();
    ASSERT_GT(early.size(), 10u) << "the writer wrote the batch";
    EXPECT_EQ(early, ascending(0, static_cast<int>(early.size()))) << "in the order handed over";
    r.cycle = n;
    log.write(r);
  }
  EXPECT_EQ(cycles_in_file(), ascending(0, 10 + static_cast<int>(DecisionLog::kBatchRecords) + 6))
      << "the rest on destruction";
  std::filesystem::remove(path);
}

TEST(DecisionLog, AgentsOnManyThreadsGetWholeLinesAndEveryRecord) {
  const auto path =
      std::filesystem::temp_directory_path() / ("decisions-threads-" + std::to_string(::getpid()) + ".jsonl");
  constexpr int kThreads = 4, kEach = 500;
  {
    DecisionLog log(path.string(), std::chrono::milliseconds(1));
    std::vector<std::thread> agents;
    for (int a = 0; a < kThreads; ++a) {
      agents.emplace_back([&log, a] {
        DecisionRecord r;
        r.agent = 300 + a;
        r.targets = std::make_shared<const TeamTargets>(TeamTargets{{300 + a, {100, 101, 102}}});
        for (int i = 0; i < kEach; ++i) {
          r.cycle = i;
          log.write(r);
        }
      });
    }
    for (auto& t : agents) t.join();
    EXPECT_EQ(log.lines(), static_cast<std::size_t>(kThreads * kEach));
  }
  std::map<int, std::vector<int>> per_agent;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    per_agent[j.at("agent").get<int>()].push_back(j.at("cycle").get<int>());
  }
  ASSERT_EQ(per_agent.size(), static_cast<std::size_t>(kThreads));
  for (const auto& [agent, cycles] : per_agent) {
    ASSERT_EQ(cycles.size(), static_cast<std::size_t>(kEach)) << agent;
    EXPECT_TRUE(std::is_sorted(cycles.begin(), cycles.end())) << "each agent's lines in its order";
  }
  std::filesystem::remove(path);
}

TEST(DecisionLog, PlanFieldsAreWrittenOnlyWhenKnown) {
  DecisionRecord r;
  auto j = nlohmann::json::parse(DecisionLog::to_json(r));
  EXPECT_FALSE(j.contains("plan_cluster"));
  EXPECT_FALSE(j.contains("plan_fallback"));
  EXPECT_FALSE(j.contains("plan_next"));
  EXPECT_FALSE(j.contains("route_next"));
  EXPECT_FALSE(j.contains("shot"));
  r.plan_cluster = 2;
  r.plan_fallback = true;
  r.plan_next = 5;
  r.route_next = 4;
  r.shot = 1200;
  j = nlohmann::json::parse(DecisionLog::to_json(r));
  EXPECT_EQ(j["plan_cluster"], 2);
  EXPECT_EQ(j["plan_fallback"], true);
  EXPECT_EQ(j["plan_next"], 5);
  EXPECT_EQ(j["route_next"], 4);
  EXPECT_EQ(j["shot"], 1200);
}

TEST(DecisionLog, TheLineIsByteForByteWhatAJsonObjectOfTheRecordDumps) {
  // The line is written by hand for speed; a json object built field by field is the reference, for an empty
  // record, a full one (every optional field, quotes, a backslash, a control character and UTF-8 in the
  // strings, integral, tiny and negative doubles, brigade ids whose string order is not their numeric order).
  auto reference = [](const DecisionRecord& r) {
    nlohmann::json j;
    j["cycle"] = r.cycle;
    j["agent"] = r.agent;
    j["role"] = r.role;
    j["mode"] = r.mode;
    j["status"] = r.status;
    j["plan_ms"] = r.plan_ms;
    j["think_ms"] = r.think_ms;
    j["fires"] = r.fires;
    nlohmann::json t = nlohmann::json::object();
    if (r.targets != nullptr) {
      for (const auto& [fb, list] : *r.targets) t[std::to_string(fb)] = list;
    }
    j["targets"] = t;
    j["action"] = r.action;
    j["target"] = r.target;
    j["why"] = r.why;
    j["radio_bytes"] = r.radio_bytes;
    j["believed_fires"] = r.believed_fires;
    if (r.water >= 0) j["water"] = r.water;
    if (r.position != 0) j["position"] = r.position;
    if (r.plan_cluster) j["plan_cluster"] = *r.plan_cluster;
    if (r.plan_fallback) j["plan_fallback"] = *r.plan_fallback;
    if (r.plan_next != 0) j["plan_next"] = r.plan_next;
    if (r.route_next != 0) j["route_next"] = r.route_next;
    if (r.shot > 0) j["shot"] = r.shot;
    if (!r.replan.empty()) j["replan"] = r.replan;
    return j.dump();
  };
  DecisionRecord empty;
  EXPECT_EQ(DecisionLog::to_json(empty), reference(empty));
  DecisionRecord r;
  r.cycle = 57;
  r.agent = 1102153632;
  r.role = "brigade";
  r.mode = "own plan (centre)";
  r.status = "approximate";
  r.plan_ms = 2.0;
  r.think_ms = 1.2345678901234567e-7;
  r.fires = 12;
  r.targets = std::make_shared<const TeamTargets>(
      TeamTargets{{210552869, {249, 298}}, {1102153632, {}}, {99, {7}}, {-5, {1, 2, 3}}});
  r.action = "extinguish";
  r.target = 249;
  r.why = "say \"hi\" \\ tab\there \x01 \xc3\xa9";
  r.radio_bytes = 77;
  r.believed_fires = {249, 298, 939};
  r.water = 0;
  r.position = 255;
  r.plan_cluster = -1;
  r.plan_fallback = false;
  r.plan_next = 298;
  r.route_next = 256;
  r.shot = 1734;
  r.replan = "fire 195694 needs other brigades";
  EXPECT_EQ(DecisionLog::to_json(r), reference(r));
  r.plan_ms = -0.5;
  r.think_ms = 1e300;
  r.plan_cluster.reset();
  r.water = -1;
  r.replan.clear();
  EXPECT_EQ(DecisionLog::to_json(r), reference(r));
}

}  // namespace
}  // namespace rcrs::agent
