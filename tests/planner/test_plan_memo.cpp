// The memo of whole plans: a served plan is exactly what a solve gives, every input a planner reads is part
// of the key (and the fields it must not read are not), only complete plans are kept, impure planners are
// never served, and the bound holds.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "planner/grid_world.h"
#include "planner/plan_memo.h"
#include "planner/registry.h"
#include "plan_compare.h"

namespace rcrs::planner {
namespace {

using testing::expect_same_plan;

std::shared_ptr<const World> town(std::uint64_t seed = 4) {
  GridWorldSpec spec;
  spec.buildings = 60;
  spec.seed = seed;
  return std::make_shared<const World>(make_grid_world(spec));
}

State with_needs(const World& w, State s) {
  s.water_need.assign(static_cast<std::size_t>(w.size()), 0.0);
  s.fire_weight.assign(static_cast<std::size_t>(w.size()), 1.0);
  for (int b : s.burning_vertices()) s.water_need[static_cast<std::size_t>(b)] = 4000.0 + 10.0 * b;
  s.steps_left = 80;
  return s;
}

TEST(PlanMemo, AServedPlanIsExactlyWhatASolveGives) {
  const auto w = town();
  const State s = with_needs(*w, make_random_state(*w, 6, 9, 4));
  for (const std::string name : {"spatap_ext", "greedy", "dsa", "binary_max_sum"}) {
    SCOPED_TRACE(name);
    auto memo = std::make_shared<PlanMemo>();
    auto first = make_planner(name, w, {});
    auto second = make_planner(name, w, {});  // another agent of the process
    first->set_plan_memo(memo);
    second->set_plan_memo(memo);
    const Plan solved = first->plan(s);
    const Plan served = second->plan(s);
    EXPECT_EQ(memo->stats().hits, 1u);
    EXPECT_EQ(memo->stats().stored, 1u);
    expect_same_plan(served, solved);
    auto alone = make_planner(name, w, {});
    expect_same_plan(served, alone->plan(s));
  }
}

TEST(PlanMemo, EveryFieldAPlannerReadsIsInTheKey) {
  const auto w = town();
  auto p = make_planner("spatap_ext", w, {});
  const State base = with_needs(*w, make_random_state(*w, 5, 8, 7));
  const PlanKey k(*p, base);
  EXPECT_TRUE(PlanKey(*p, base) == k);

  std::vector<std::pair<std::string, State>> changed;
  State s = base;
  s.agent_vertex[2] = s.agent_vertex[2] == 0 ? 1 : 0;
  changed.emplace_back("an agent's vertex", s);
  s = base;
  s.agent_vertex.pop_back();
  changed.emplace_back("one agent fewer", s);
  s = base;
  const int fire = base.burning_vertices().front();
  s.burning[static_cast<std::size_t>(fire)] = 0;
  changed.emplace_back("a fire gone", s);
  s = base;
  s.water_need[static_cast<std::size_t>(fire)] += 1e-9;
  changed.emplace_back("a water need by a hair", s);
  s = base;
  s.water_need.clear();
  changed.emplace_back("water need not given", s);
  s = base;
  s.fire_weight[static_cast<std::size_t>(fire)] = 0.5;
  changed.emplace_back("a fire's confidence", s);
  s = base;
  s.fire_value.assign(static_cast<std::size_t>(w->size()), 0.0);
  s.fire_value[static_cast<std::size_t>(fire)] = 500.0;
  changed.emplace_back("a fire's value", s);
  s = base;
  s.steps_left = 79;
  changed.emplace_back("steps left", s);
  s = base;
  s.agent_commitment.assign(s.agent_vertex.size(), -1);
  changed.emplace_back("commitments given, none made", s);
  s.agent_commitment[1] = fire;
  changed.emplace_back("an agent's commitment", s);
  for (const auto& [what, st] : changed) {
    EXPECT_FALSE(PlanKey(*p, st) == k) << what;
  }
  // A parameter, the planner and the world are part of the key too.
  auto q = make_planner("spatap_ext", w, {{"gamma", "0.9"}});
  EXPECT_FALSE(PlanKey(*q, base) == k) << "a parameter";
  auto g = make_planner("greedy", w, {});
  EXPECT_FALSE(PlanKey(*g, base) == k) << "the planner";
  auto other = make_planner("spatap_ext", std::make_shared<const World>(*w), {});
  EXPECT_FALSE(PlanKey(*other, base) == k) << "another world object";

  // Not read by planners (state.h): the cycle label and the tanks.
  s = base;
  s.cycle = 42;
  s.agent_water.assign(s.agent_vertex.size(), 1234.0);
  EXPECT_TRUE(PlanKey(*p, s) == k);
}

TEST(PlanMemo, PurePlannersIgnoreTheTanksAndTheCycle) {
  // What makes leaving agent_water and cycle out of the key right: no pure planner reads them.
  const auto w = town();
  const State a = with_needs(*w, make_random_state(*w, 5, 8, 11));
  State b = a;
  b.cycle = 77;
  b.agent_water.assign(b.agent_vertex.size(), 0.0);
  b.agent_water[0] = 15000.0;
  for (const std::string& name : PlannerRegistry::builtin().names()) {
    auto p = make_planner(name, w, {});
    if (!p->pure()) continue;
    SCOPED_TRACE(name);
    const Plan pa = p->plan(a);
    auto fresh = make_planner(name, w, {});
    expect_same_plan(fresh->plan(b), pa);
  }
}

TEST(PlanMemo, AnImpurePlannerIsNeverServed) {
  const auto w = town();
  const State s = make_random_state(*w, 4, 6, 2);
  auto memo = std::make_shared<PlanMemo>();
  auto p = make_planner("random", w, {});
  ASSERT_FALSE(p->pure());
  p->set_plan_memo(memo);
  p->plan(s);
  p->plan(s);
  EXPECT_EQ(memo->stats().hits + memo->stats().misses + memo->stats().stored, 0u);
}

TEST(PlanMemo, OnlyCompletePlansAreKept) {
  const auto w = town();
  const State s = with_needs(*w, make_random_state(*w, 6, 9, 5));
  auto memo = std::make_shared<PlanMemo>();
  auto p = make_planner("spatap_ext", w, {});
  p->set_plan_memo(memo);
  const Plan cut = p->plan(s, Deadline::expired());
  EXPECT_EQ(cut.status, PlannerStatus::kTimeout);
  EXPECT_EQ(memo->stats().stored, 0u);
  const Plan full = p->plan(s);  // not served the cut plan
  EXPECT_EQ(full.status, PlannerStatus::kApproximate);
  EXPECT_EQ(memo->stats().hits, 0u);
  EXPECT_EQ(memo->stats().stored, 1u);
  // An invalid state is reported, never stored or served.
  State bad = s;
  bad.agent_vertex[0] = w->size() + 5;
  EXPECT_EQ(p->plan(bad).status, PlannerStatus::kInvalidInput);
  EXPECT_EQ(memo->stats().stored, 1u);
}

TEST(PlanMemo, TheBoundHoldsAndTheOldestGoFirst) {
  const auto w = town();
  auto p = make_planner("greedy", w, {});
  std::vector<State> states;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) states.push_back(make_random_state(*w, 4, 6, seed));
  PlanMemo probe;
  probe.put(PlanKey(*p, states[0]), p->plan(states[0]));
  const std::size_t one = probe.stats().bytes;
  PlanMemo memo(one * 3 + one / 2);  // room for three
  for (const State& s : states) memo.put(PlanKey(*p, s), p->plan(s));
  const PlanMemoStats st = memo.stats();
  EXPECT_LE(st.bytes, one * 3 + one / 2 + one / 4);  // plans differ in size by a few targets
  EXPECT_GE(st.entries, 2u);
  EXPECT_EQ(st.evictions, 12u - st.entries);
  EXPECT_TRUE(memo.find(PlanKey(*p, states.back())).has_value());
  EXPECT_FALSE(memo.find(PlanKey(*p, states.front())).has_value());
  // Storing an equal key again replaces the entry.
  memo.put(PlanKey(*p, states.back()), p->plan(states.back()));
  EXPECT_EQ(memo.stats().entries, st.entries);
}

}  // namespace
}  // namespace rcrs::planner
