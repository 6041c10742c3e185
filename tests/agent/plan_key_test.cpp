// Incremental planning (issue 11, item 3): a brigade keeps its last own team plan while nothing that matters
// changed (the same fires in the same bands, brigades where the plan left them or on their way), and calls
// the planner again when a fire is new or gone, changes fieryness, a brigade leaves its route, a tank goes
// below the refill level or the plan is too old. Brigades that know the same hold the same team plan.

#include "agent/plan_key.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include "agent/target_selector.h"
#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

using testing::chain_world;
using testing::see_building;
using testing::see_self;

/// Brigade `self` of the two-brigade chain world, deciding with plan keeping on (decentralised, or in centre
/// mode with `heard` as the station's newest assignment).
struct Keeper {
  explicit Keeper(EntityId self = 301, PlanKeySettings keep = {},
                  const std::string& planner_name = "spatap_ext", WaterModel water = WaterModel::kResq,
                  bool centre = false, bool station_between_turns = false)
      : world(self, chain_world(2)),
        graph(std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(world.table()))),
        planner(graph, settings(planner_name, water), FireRules{}),
        selector(&planner, SelectorSettings{centre, true, 3, with_rules(keep), station_between_turns},
                 graph) {
    budget.configure(1e6, 1);
  }
  static TeamPlannerSettings settings(const std::string& name, WaterModel water) {
    TeamPlannerSettings s;
    s.planner = name;
    s.water_model = water;
    return s;
  }
  static PlanKeySettings with_rules(PlanKeySettings k) {
    k.max_sum = FireRules{}.max_sum;
    k.refill_below = 0.25 * FireRules{}.tank_max;
    return k;
  }
  /// Cycle t: the brigade sees `seen` and both brigades where given (area, x), with their water.
  TargetChoice at(int t, std::vector<EntityChange> seen, EntityId area301 = 1, EntityId area302 = 2,
                  int water301 = 15000) {
    ChangeSet cs;
    cs.changes = std::move(seen);
    cs.changes.push_back(see_self(301, area301, (area301 - 1) * 20000, 0, water301));
    cs.changes.push_back(see_self(302, area302, (area302 - 1) * 20000, 0, 15000));
    world.apply_sense(t, cs);
    budget.begin(t);
    TargetChoice c = selector.select(world, heard, budget);
    budget.end();
    return c;
  }
  std::optional<AssignmentMessage> heard;  ///< The station's newest assignment as heard (centre mode).
  WorldModel world;
  std::shared_ptr<const map::PlanningGraph> graph;
  TeamPlanner planner;
  TargetSelector selector;
  CycleBudget budget;
};

TEST(PlanKeeping, AnUnchangedWorldKeepsThePlanWithoutCallingThePlanner) {
  Keeper k;
  const TargetChoice first = k.at(3, {see_building(101, 1), see_building(104, 1)});
  EXPECT_EQ(k.selector.planner_calls(), 1);
  EXPECT_NE(first.status, "reused");
  EXPECT_EQ(first.target, 101);
  const TargetChoice second = k.at(4, {see_building(101, 1), see_building(104, 1)});
  EXPECT_EQ(k.selector.planner_calls(), 1) << "nothing that matters changed: the planner is not called";
  EXPECT_EQ(k.selector.reused_plans(), 1);
  EXPECT_EQ(second.status, "reused");
  EXPECT_EQ(second.mode, "decentralised");
  EXPECT_EQ(second.plan_ms, 0);
  EXPECT_EQ(second.target, first.target);
  ASSERT_NE(first.targets, nullptr);
  ASSERT_NE(second.targets, nullptr);
  EXPECT_EQ(*second.targets, *first.targets);
  EXPECT_EQ(second.targets, first.targets) << "a kept plan's cycles share its targets (no copy per cycle)";
  EXPECT_EQ(second.fires, first.fires);
}

TEST(PlanKeeping, ANewFireCallsThePlanner) {
  Keeper k;
  k.at(3, {see_building(101, 1)});
  k.at(4, {see_building(101, 1)});
  ASSERT_EQ(k.selector.planner_calls(), 1);
  const TargetChoice c = k.at(5, {see_building(101, 1), see_building(104, 1)});
  EXPECT_EQ(k.selector.planner_calls(), 2);
  EXPECT_NE(c.status, "reused");
  EXPECT_EQ(c.fires, 2);
  EXPECT_NE(k.selector.replan_reason().find("new or gone"), std::string::npos) << k.selector.replan_reason();
}

TEST(PlanKeeping, AFireGoneOrChangingFierynessCallsThePlanner) {
  Keeper k;
  k.at(3, {see_building(101, 1), see_building(104, 1)});
  // (101 is seen burning again: unseen after 301's spray onto it, it would be presumed out, a fire gone.)
  k.at(4, {see_building(101, 1), see_building(104, 2)});
  EXPECT_EQ(k.selector.planner_calls(), 2);
  EXPECT_NE(k.selector.replan_reason().find("fieryness"), std::string::npos) << k.selector.replan_reason();
  const TargetChoice out = k.at(5, {see_building(101, 8)});  // put out
  EXPECT_EQ(k.selector.planner_calls(), 3);
  EXPECT_EQ(out.fires, 1);
  ASSERT_NE(out.targets, nullptr);
  EXPECT_EQ(out.targets->count(301) ? out.targets->at(301).size() : 0u, 1u);
}

TEST(PlanKeeping, ABrigadeOnItsWayKeepsThePlanOneLeavingItsRouteDoesNot) {
  PlanKeySettings keep;
  keep.slack_mm = 5000;
  // The linear water model: by resq-fire's physics the unseen 600 m² fire's need grows from three brigades'
  // water to five in one cycle, a change that concerns the team and replans whatever the route.
  Keeper k(301, keep, "spatap_ext", WaterModel::kLinear);
  // 301 on road 1, 302 on road 2; one fire at building 106 (above road 6).
  const TargetChoice first = k.at(3, {see_building(106, 1)}, 1, 2);
  ASSERT_EQ(first.target, 106);
  // 301 moves east to road 3, towards its fire: the plan is kept.
  const TargetChoice on_way = k.at(4, {}, 3, 2);
  EXPECT_EQ(on_way.status, "reused");
  EXPECT_EQ(k.selector.planner_calls(), 1);
  // The plan's reference is where it was made (road 1): road 2 is still on the way.
  EXPECT_EQ(k.at(5, {}, 2, 2).status, "reused");
  // A plan made with 301 on road 3, then 301 back on road 1: 40 m farther from its fire than where the
  // plan left it (beyond the slack).
  Keeper k2(301, keep, "spatap_ext", WaterModel::kLinear);
  ASSERT_EQ(k2.at(3, {see_building(106, 1)}, 3, 2).target, 106);
  const TargetChoice off = k2.at(4, {}, 1, 2);
  EXPECT_NE(off.status, "reused");
  EXPECT_EQ(k2.selector.planner_calls(), 2);
  EXPECT_NE(k2.selector.replan_reason().find("off its route"), std::string::npos) << k2.selector.replan_reason();
}

TEST(PlanKeeping, ATankBelowTheRefillLevelCallsThePlanner) {
  Keeper k;
  k.at(3, {see_building(101, 1)}, 1, 2, 15000);
  EXPECT_EQ(k.at(4, {see_building(101, 1)}, 1, 2, 12000).status, "reused") << "water within the band";
  k.at(5, {see_building(101, 1)}, 1, 2, 1000);
  EXPECT_EQ(k.selector.planner_calls(), 2);
  EXPECT_NE(k.selector.replan_reason().find("refilling"), std::string::npos) << k.selector.replan_reason();
}

TEST(PlanKeeping, AnOldPlanIsMadeAgain) {
  PlanKeySettings keep;
  keep.max_age = 3;
  Keeper k(301, keep);
  for (int t = 3; t <= 9; ++t) k.at(t, {see_building(101, 1)});
  // Planned at 3, kept at 4 and 5, planned at 6 (3 cycles old), kept 7, 8, planned at 9.
  EXPECT_EQ(k.selector.planner_calls(), 3);
  EXPECT_EQ(k.selector.reused_plans(), 4);
}

TEST(PlanKeeping, OthersChangesWaitForTheIntervalOwnOnesDoNot) {
  PlanKeySettings keep;
  keep.interval = 4;
  Keeper k(301, keep);
  ASSERT_EQ(k.at(5, {see_building(101, 1)}).target, 101);
  // A new fire elsewhere while 301 has its own: it waits for cycle 8.
  const TargetChoice waiting = k.at(6, {see_building(101, 1), see_building(105, 1)});
  EXPECT_EQ(waiting.status, "reused");
  EXPECT_EQ(k.at(7, {see_building(101, 1), see_building(105, 1)}).status, "reused");
  EXPECT_EQ(k.selector.planner_calls(), 1);
  const TargetChoice due = k.at(8, {see_building(101, 1), see_building(105, 1)});
  EXPECT_NE(due.status, "reused");
  EXPECT_EQ(due.fires, 2);
  EXPECT_EQ(k.selector.planner_calls(), 2);
  // Its own target put out: it plans at once (cycle 9 is no multiple of 4).
  const TargetChoice own = k.at(9, {see_building(101, 8), see_building(105, 1)});
  EXPECT_NE(own.status, "reused");
  EXPECT_EQ(k.selector.planner_calls(), 3);
  EXPECT_EQ(own.target, 105);
}

TEST(PlanKeeping, BetweenTurnsTheStationsAssignmentMeetsAChangeOfTheBrigadesOwn) {
  // Centre mode on a clock of 4. 301's own plan sends it to 101; in cycle 6, between its turns, 101 is out
  // and the station (cycle 5) gives it 105, which it knows burning.
  PlanKeySettings keep;
  keep.interval = 4;
  const auto play = [&](bool between, EntityId station_target) {
    auto k = std::make_unique<Keeper>(301, keep, "spatap_ext", WaterModel::kResq, true, between);
    k->heard = AssignmentMessage{4, {{301, 101}, {302, 0}}};
    const TargetChoice first = k->at(5, {see_building(101, 1), see_building(105, 1)});
    EXPECT_EQ(first.mode, "own plan (centre)");
    EXPECT_EQ(first.target, 101);
    k->heard = AssignmentMessage{5, {{301, station_target}, {302, 0}}};
    const TargetChoice out = k->at(6, {see_building(101, 8), see_building(105, 1)});
    return std::make_pair(std::move(k), out);
  };
  {
    auto [k, c] = play(true, 105);
    EXPECT_EQ(c.mode, "assigned") << "the station covers it until its turn";
    EXPECT_EQ(c.target, 105);
    EXPECT_EQ(k->selector.planner_calls(), 1);
    EXPECT_EQ(k->selector.deferred_cycles(), 1);
    // Its turn (cycle 8): its own plan again.
    const TargetChoice due = k->at(8, {see_building(101, 8), see_building(105, 1)});
    EXPECT_EQ(due.mode, "own plan (centre)");
    EXPECT_EQ(due.target, 105);
    EXPECT_EQ(k->selector.planner_calls(), 2);
  }
  {
    auto [k, c] = play(false, 105);  // switched off: an own plan out of turn, as before
    EXPECT_EQ(c.mode, "own plan (centre)");
    EXPECT_EQ(c.target, 105);
    EXPECT_EQ(k->selector.planner_calls(), 2);
    EXPECT_EQ(k->selector.deferred_cycles(), 0);
  }
  {
    auto [k, c] = play(true, 106);  // the station's target is not known burning here: its own plan
    EXPECT_EQ(c.mode, "own plan (centre)");
    EXPECT_EQ(c.target, 105);
    EXPECT_EQ(k->selector.deferred_cycles(), 0);
  }
}

TEST(PlanKeeping, APhaseShiftsTheBrigadesTurnOnTheClock) {
  // The same changes as above on a clock of 4 shifted by 1: the brigade's turns are 7, 11, ...
  PlanKeySettings keep;
  keep.interval = 4;
  keep.phase = 1;
  Keeper k(301, keep);
  ASSERT_EQ(k.at(5, {see_building(101, 1)}).target, 101);
  EXPECT_EQ(k.at(6, {see_building(101, 1), see_building(105, 1)}).status, "reused");
  const TargetChoice due = k.at(7, {see_building(101, 1), see_building(105, 1)});
  EXPECT_NE(due.status, "reused") << "(7 + 1) is a multiple of 4";
  EXPECT_EQ(due.fires, 2);
  EXPECT_EQ(k.at(8, {see_building(101, 1), see_building(105, 1), see_building(106, 1)}).status, "reused")
      << "cycle 8 is no longer this brigade's turn";
  EXPECT_EQ(k.selector.planner_calls(), 2);
}

TEST(PlanKey, ChangesConcerningTheBrigadeItself) {
  PlanKey kept;
  kept.brigades = {301, 302};
  kept.areas = {1, 2};
  kept.refilling = {false, false};
  kept.fires = {{101, 1, 1, 0}};
  const std::unordered_map<EntityId, EntityId> first{{301, 101}, {302, 0}};
  PlanKey other_fire = kept;
  other_fire.fires.push_back({105, 1, 1, 0});
  EXPECT_FALSE(concerns_self(kept, other_fire, 301, first)) << "301 keeps its fire";
  EXPECT_TRUE(concerns_self(kept, other_fire, 302, first)) << "302 had none, and a fire is new";
  PlanKey gone = kept;
  gone.fires.clear();
  EXPECT_TRUE(concerns_self(kept, gone, 301, first));
  PlanKey refill = kept;
  refill.refilling = {true, false};
  EXPECT_TRUE(concerns_self(kept, refill, 301, first));
  EXPECT_FALSE(concerns_self(kept, refill, 302, first));
}

TEST(PlanKeeping, SwitchedOffEveryCycleCallsThePlanner) {
  PlanKeySettings keep;
  keep.enabled = false;
  Keeper k(301, keep);
  for (int t = 3; t <= 6; ++t) EXPECT_NE(k.at(t, {see_building(101, 1)}).status, "reused");
  EXPECT_EQ(k.selector.planner_calls(), 4);
  EXPECT_EQ(k.selector.reused_plans(), 0);
}

TEST(PlanKeeping, ASpentBudgetStillKeepsAFittingPlan) {
  Keeper k;
  ASSERT_EQ(k.at(3, {see_building(101, 1), see_building(104, 1)}).target, 101);
  k.budget.configure(0, 1);  // every cycle's budget is spent from now on
  const TargetChoice c = k.at(4, {see_building(101, 1), see_building(104, 1)});
  EXPECT_EQ(c.status, "reused");
  EXPECT_EQ(c.mode, "decentralised");
  ASSERT_NE(c.targets, nullptr);
  EXPECT_EQ(c.targets->at(302), std::vector<EntityId>{104})
      << "the whole team plan, not just the last target";
  // A change with the budget spent: the plan no longer fits; the last target is kept while it burns.
  const TargetChoice changed = k.at(5, {see_building(101, 2), see_building(104, 1)});
  EXPECT_EQ(changed.mode, "kept (budget spent)");
  EXPECT_EQ(k.selector.planner_calls(), 1);
}

TEST(PlanKeeping, BrigadesThatKnowTheSameHoldTheSameTeamPlan) {
  // Brigades 301 and 302 each decide on their own model; both see the same fires and positions every cycle,
  // with fires appearing, changing and going out. Their team plans are equal every cycle, whether kept or
  // made again.
  Keeper a(301);
  Keeper b(302);
  const std::vector<std::vector<EntityChange>> seen = {
      {see_building(101, 1)},
      {see_building(101, 1)},
      {see_building(101, 1), see_building(105, 1)},
      {see_building(101, 2), see_building(105, 1)},
      {see_building(101, 2), see_building(105, 1)},
      {see_building(101, 8), see_building(105, 1), see_building(103, 1)},
      {see_building(105, 1), see_building(103, 1)},
  };
  const EntityId pos301[] = {1, 1, 2, 2, 3, 3, 3};
  const EntityId pos302[] = {2, 2, 3, 4, 4, 5, 5};
  int reused = 0;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const int t = 3 + static_cast<int>(i);
    const TargetChoice ca = a.at(t, seen[i], pos301[i], pos302[i]);
    const TargetChoice cb = b.at(t, seen[i], pos301[i], pos302[i]);
    ASSERT_EQ(ca.targets == nullptr, cb.targets == nullptr) << "cycle " << t;
    if (ca.targets != nullptr) {
      EXPECT_EQ(*ca.targets, *cb.targets) << "cycle " << t;
    }
    EXPECT_EQ(ca.status, cb.status) << "cycle " << t;
    reused += ca.status == "reused" ? 1 : 0;
  }
  EXPECT_GT(reused, 0) << "some cycles kept the plan";
  EXPECT_GT(a.selector.planner_calls(), 1) << "some cycles planned again";
}

TEST(PlanKey, BandsTheFiresNeedAndConfidence) {
  Keeper k;
  k.at(3, {see_building(103, 2)});
  std::vector<EntityId> order;
  int left = 0;
  const planner::State s = k.planner.build_state(k.world, k.world.active_brigades(), order, left);
  PlanKeySettings ks = Keeper::with_rules({});
  const PlanKey key = PlanKey::of(s, order, *k.graph, k.world, ks);
  ASSERT_EQ(key.fires.size(), 1u);
  EXPECT_EQ(key.fires[0].building, 103);
  EXPECT_EQ(key.fires[0].fieryness, 2);
  EXPECT_EQ(key.fires[0].weight_band, 0);
  const double need = s.need(k.graph->index_of(103));
  const int brigades = static_cast<int>(std::ceil(need / ks.max_sum));
  EXPECT_EQ(key.fires[0].need_band, std::bit_width(static_cast<unsigned>(std::max(1, brigades))));
  EXPECT_EQ(key.brigades, (std::vector<EntityId>{301, 302}));
  EXPECT_EQ(key.areas, (std::vector<EntityId>{1, 2}));
  EXPECT_EQ(key.refilling, (std::vector<bool>{false, false}));
  // The same key fits; a fire one band hotter does not.
  std::unordered_map<EntityId, EntityId> first{{301, 103}, {302, 103}};
  EXPECT_EQ(plan_change(key, key, first, *k.graph, ks), "");
  PlanKey hotter = key;
  hotter.fires[0].need_band += 1;
  EXPECT_NE(plan_change(key, hotter, first, *k.graph, ks), "");
  PlanKey other = key;
  other.brigades = {301};
  EXPECT_NE(plan_change(key, other, first, *k.graph, ks), "");
}

}  // namespace
}  // namespace rcrs::agent

namespace rcrs::agent {
namespace {

TEST(PlanInterval, AutoByTeamSizeAndASetValueAsGiven) {
  EXPECT_EQ(plan_interval(0, 8), 1);  // the test map's team: every change replans, as before
  EXPECT_EQ(plan_interval(0, 16), 1);
  EXPECT_EQ(plan_interval(0, 17), 2);
  EXPECT_EQ(plan_interval(0, 48), 2);  // Sakae
  EXPECT_EQ(plan_interval(1, 48), 1);
  EXPECT_EQ(plan_interval(3, 8), 3);
}

TEST(PlanInterval, TheCentreModesOwnPlanClock) {
  EXPECT_EQ(centre_plan_interval(0, 1, 8), 1) << "the test map's team: the team's clock, as before";
  EXPECT_EQ(centre_plan_interval(0, 3, 16), 3);
  EXPECT_EQ(centre_plan_interval(0, 2, 17), 4);
  EXPECT_EQ(centre_plan_interval(0, 2, 48), 4);  // Sakae
  EXPECT_EQ(centre_plan_interval(0, 0, 8), 1) << "never a clock of 0";
  EXPECT_EQ(centre_plan_interval(2, 2, 48), 2);
  EXPECT_EQ(centre_plan_interval(1, 2, 48), 1);
}

}  // namespace
}  // namespace rcrs::agent
