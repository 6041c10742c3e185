#include "agent/world_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <tuple>

#include "agent/area_router.h"
#include "agent/search_planner.h"
#include "rcrs_map/scenario.h"
#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

using testing::chain_world;
using testing::see_building;
using testing::see_self;

TEST(WorldModel, SenseRecordsFierynessAndObservationTime) {
  WorldModel w(301, chain_world(2));
  EXPECT_EQ(w.buildings().size(), 8u);  // 6 buildings, refuge, station
  EXPECT_EQ(w.water_sources(), std::vector<EntityId>{200});
  EXPECT_EQ(w.stations(), std::vector<EntityId>{400});
  ChangeSet cs;
  cs.changes = {see_self(301, 1, 0, 0, 15000), see_building(101, 2)};
  w.apply_sense(4, cs);
  ASSERT_NE(w.building(101), nullptr);
  EXPECT_EQ(w.building(101)->fieryness, 2);
  EXPECT_EQ(w.building(101)->observed_at, 4);
  EXPECT_EQ(w.building(101)->burning_since, 4);
  const auto fires = w.fires(0.0);
  ASSERT_EQ(fires.size(), 1u);
  EXPECT_EQ(fires[0].building, 101);
  EXPECT_DOUBLE_EQ(fires[0].confidence, 1.0);
}

TEST(WorldModel, ConfidenceDecaysWithAgeAndOldFiresAreDropped) {
  WorldModelSettings s;
  s.confidence_half_life = 5;
  s.report_max_age = 12;
  WorldModel w(301, chain_world(2), s);
  ChangeSet cs;
  cs.changes = {see_building(103, 1)};
  w.apply_sense(3, cs);
  w.apply_sense(8, ChangeSet{});
  EXPECT_NEAR(w.confidence(103), 0.5, 1e-9);
  EXPECT_EQ(w.fires(0.6).size(), 0u);
  EXPECT_EQ(w.fires(0.4).size(), 1u);
  // One building's fire, as fires() lists it: by the same confidence bound, none for a building not burning
  // or an id that is no building.
  ASSERT_TRUE(w.fire(103, 0.4).has_value());
  EXPECT_EQ(w.fire(103, 0.4)->building, 103);
  EXPECT_DOUBLE_EQ(w.fire(103, 0.4)->confidence, w.fires(0.4).front().confidence);
  EXPECT_EQ(w.fire(103, 0.4)->fieryness, w.fires(0.4).front().fieryness);
  EXPECT_FALSE(w.fire(103, 0.6).has_value());
  EXPECT_FALSE(w.fire(104, 0.0).has_value());
  EXPECT_FALSE(w.fire(3, 0.0).has_value());
  w.apply_sense(16, ChangeSet{});
  EXPECT_EQ(w.fires(0.0).size(), 0u);  // older than report_max_age
  EXPECT_FALSE(w.fire(103, 0.0).has_value());
}

TEST(WorldModel, ReportsMergeOnlyNewerInformation) {
  WorldModel w(301, chain_world(3));
  ChangeSet cs;
  cs.changes = {see_building(104, 0)};
  w.apply_sense(10, cs);
  // 302 saw 104 burning at 8: older than our own look at 10 → ignored.
  w.apply_teammate(302, TeammateReport{10, 2, 9000, false, {{104, 1, 8, -1}, {105, 2, 10, -1}}, {}}, 11);
  EXPECT_EQ(w.building(104)->fieryness, 0);
  EXPECT_EQ(w.building(105)->fieryness, 2);
  EXPECT_EQ(w.building(105)->observed_at, 10);
  EXPECT_EQ(w.brigade(302)->position, 2);
  EXPECT_EQ(w.brigade(302)->water, 9000);
  // Reports from a non-brigade or from the future are not trusted.
  w.apply_teammate(400, TeammateReport{11, 2, 0, false, {{106, 3, 11, -1}}, {}}, 11);
  w.apply_teammate(303, TeammateReport{50, 2, 0, false, {{106, 3, 50, -1}}, {}}, 11);
  w.apply_teammate(301, TeammateReport{11, 2, 0, false, {{106, 3, 11, -1}}, {}}, 11);  // itself
  EXPECT_EQ(w.building(106)->observed_at, -1);
}

TEST(WorldModel, SharedAreaViewsGiveTheCoverageOfOwnOnesAndAreFoundOncePerAreaAndRange) {
  const auto entities = chain_world(3);
  WorldModel own(301, entities), a(301, entities), b(302, entities);
  WorldModelSettings narrow;
  narrow.view_range_mm = 1000;  // sees less than the default range
  WorldModel c(303, entities, narrow), c_own(303, entities, narrow);
  auto views = std::make_shared<AreaViews>();
  a.share_area_views(views);
  b.share_area_views(views);
  c.share_area_views(views);
  // Team mates report from areas 2 and 5 (roads of the chain) at cycles 7 and 9, and from 2 again at 12.
  for (WorldModel* w : {&own, &a, &b, &c, &c_own}) {
    const EntityId self = w->self();
    for (const auto& [sender, area, time] : {std::tuple{302, 2, 7}, {303, 5, 9}, {301, 2, 12}}) {
      if (sender == self) continue;
      w->apply_teammate(sender, TeammateReport{time, area, 15000, false, {}, {}}, 12);
    }
  }
  // The reports' marks wait until the coverage is asked for: no list is made before.
  EXPECT_EQ(views->computed(), 0u);
  // 301 heard 302 and 303 (areas 2 and 5), 302 heard 303 and 301 (5 and 2): the same areas, the same lists.
  EXPECT_EQ(a.coverage(), own.coverage());
  EXPECT_EQ(views->computed(), 2u);
  (void)b.coverage();
  EXPECT_EQ(views->computed(), 2u) << "302 found the lists 301 made";
  EXPECT_EQ(c.coverage(), c_own.coverage()) << "another range gets its own lists";
  ASSERT_EQ(views->computed(), 3u) << "areas 2 and 5 at the default range, and 2 at the narrow one";
  EXPECT_NE(c.coverage(), own.coverage()) << "the narrow range covers less (else the test shows nothing)";
  EXPECT_GT(std::count_if(own.coverage().begin(), own.coverage().end(), [](int t) { return t >= 0; }), 0);
}

TEST(WorldModel, HeardCoverMarksKeepTheNewestTimeWhateverTheOrderAndHowManyWait) {
  const auto entities = chain_world(3);
  WorldModel in_order(301, entities), reversed(301, entities), last_only(301, entities), many(301, entities);
  // Two team mates report from area 2 at cycles 7 and 12: heard in either order, the newest time marks.
  in_order.apply_teammate(303, TeammateReport{7, 2, 15000, false, {}, {}}, 12);
  in_order.apply_teammate(302, TeammateReport{12, 2, 15000, false, {}, {}}, 12);
  reversed.apply_teammate(302, TeammateReport{12, 2, 15000, false, {}, {}}, 12);
  reversed.apply_teammate(303, TeammateReport{7, 2, 15000, false, {}, {}}, 12);
  last_only.apply_teammate(302, TeammateReport{12, 2, 15000, false, {}, {}}, 12);
  EXPECT_EQ(in_order.coverage(), reversed.coverage());
  EXPECT_EQ(in_order.coverage(), last_only.coverage());
  EXPECT_EQ(*std::max_element(in_order.coverage().begin(), in_order.coverage().end()), 12);
  // More reports than wait unmarked (they are marked on the way): the same as the newest of each area.
  const int n = 10000;
  for (int t = 1; t <= n; ++t)
    many.apply_teammate(302, TeammateReport{t, t % 2 == 0 ? 2 : 5, 15000, false, {}, {}}, n);
  WorldModel newest(301, entities);
  newest.apply_teammate(303, TeammateReport{n - 1, 5, 15000, false, {}, {}}, n);
  newest.apply_teammate(302, TeammateReport{n, 2, 15000, false, {}, {}}, n);
  EXPECT_EQ(many.coverage(), newest.coverage());
  EXPECT_NE(many.coverage(), in_order.coverage()) << "the later reports moved the marks";
}

TEST(SprayLog, OneSprayPerBrigadeAndCycleCountedInItsWindow) {
  SprayLog log;
  log.note(301, 5, Spray{104, 3000});
  log.note(302, 5, Spray{104, 2000});
  log.note(301, 6, Spray{105, 3000});
  log.note(303, 6, Spray{0, 3000});    // no building: ignored
  log.note(303, 7, Spray{104, 0});     // no water: ignored
  EXPECT_EQ(log.size(), 3u);
  EXPECT_DOUBLE_EQ(log.water(104, 5, 6), 5000.0);
  EXPECT_DOUBLE_EQ(log.water(104, 6, 100), 0.0);
  EXPECT_DOUBLE_EQ(log.water(105, 0, 100), 3000.0);
  log.note(302, 5, Spray{105, 1000});  // the same brigade and cycle again: replaced, not added
  EXPECT_DOUBLE_EQ(log.water(104, 5, 6), 3000.0);
  EXPECT_DOUBLE_EQ(log.water(105, 0, 100), 4000.0);
  ASSERT_TRUE(log.of(302, 5).has_value());
  EXPECT_EQ(*log.of(302, 5), (Spray{105, 1000}));
  EXPECT_FALSE(log.of(302, 6).has_value());
  log.forget_before(6);
  EXPECT_EQ(log.size(), 1u);
  EXPECT_DOUBLE_EQ(log.water(105, 0, 100), 3000.0);
}

TEST(SprayLog, ThePerBuildingSumsMatchEverySprayOfTheWindowAfterReplacementsAndForgetting) {
  // A brute-force log beside the real one: (cycle, brigade) -> spray, summed by a walk over all of it.
  std::mt19937 rng(11);
  SprayLog log;
  std::map<std::pair<int, EntityId>, Spray> all;
  auto brute = [&](EntityId b, int from, int to) {
    double sum = 0;
    for (const auto& [key, s] : all) {
      if (key.first >= from && key.first < to && s.building == b) sum += s.water;
    }
    return sum;
  };
  int forgotten = 0;
  for (int i = 0; i < 3000; ++i) {
    const int cycle = forgotten + static_cast<int>(rng() % 12);
    const EntityId brigade = 300 + static_cast<EntityId>(rng() % 6);
    const Spray s{100 + static_cast<EntityId>(rng() % 5), 500 * static_cast<int>(rng() % 4)};
    log.note(brigade, cycle, s);
    if (s.water > 0) all[{cycle, brigade}] = s;
    if (i % 97 == 96) {
      forgotten += 3;
      log.forget_before(forgotten);
      all.erase(all.begin(), all.lower_bound({forgotten, 0}));
    }
    const EntityId b = 100 + static_cast<EntityId>(rng() % 5);
    const int from = forgotten + static_cast<int>(rng() % 12) - 2;
    const int to = from + static_cast<int>(rng() % 6);
    ASSERT_DOUBLE_EQ(log.water(b, from, to), brute(b, from, to)) << "step " << i;
    ASSERT_EQ(log.size(), all.size());
  }
}

TEST(AreaRouter, PathsFollowPassableEdgesAndPreferRoads) {
  EntityTable t;
  for (const auto& e : chain_world(1)) t.insert(e);
  const AreaRouter r(t);
  const auto p = r.path_to_any(1, {5});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->areas, (std::vector<EntityId>{1, 2, 3, 4, 5}));
  // Within 20 m of building 104 (60 m, 15 m): road 4 (60 m, 0) is the only road in range.
  const auto q = r.path_to_range(1, 60000, 15000, 20000);
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(q->areas.back(), 4);
  EXPECT_TRUE(r.is_road(4));
  EXPECT_FALSE(r.path_to_any(1, {400}).has_value());  // the station has no edges
}

TEST(AreaRouter, TheGuidedSearchToARangeFindsAsCheapAPathAsDijkstraOnARealMap) {
  // The guided search (A*, towards the target's range) against the unguided one (path_to's Dijkstra with the
  // same goal): equal costs, valid paths, on the committed medium map with random blocked and penalised
  // areas.
  const map::LoadedMap loaded =
      map::load_map_directory(std::filesystem::path(RCRS_SOURCE_DIR) / "maps" / "medium");
  const EntityTable& t = loaded.map.entities;
  const AreaRouter r(t);
  std::vector<EntityId> areas;
  for (const auto& [id, e] : t.entities()) {
    if (r.contains(id)) areas.push_back(id);
  }
  std::sort(areas.begin(), areas.end());
  ASSERT_GT(areas.size(), 100u);
  std::mt19937 rng(11);
  int found = 0;
  for (int i = 0; i < 300; ++i) {
    const EntityId from = areas[rng() % areas.size()];
    const Entity* target = t.find(areas[rng() % areas.size()]);
    const std::int64_t x = *target->x(), y = *target->y();
    const double range = 5000.0 + static_cast<double>(rng() % 40000);
    std::map<EntityId, double> factor;
    for (int k = 0; k < 15; ++k)
      factor[areas[rng() % areas.size()]] = k % 3 == 0 ? std::numeric_limits<double>::infinity() : 4.0;
    factor.erase(from);
    const AreaPenalty penalty = [&](EntityId a) {
      const auto it = factor.find(a);
      return it == factor.end() ? 1.0 : it->second;
    };
    const auto in_range = [&](EntityId a, bool roads) {
      const Entity* e = t.find(a);
      const double dx = static_cast<double>(*e->x() - x), dy = static_cast<double>(*e->y() - y);
      return (!roads || r.is_road(a)) && dx * dx + dy * dy <= range * range;
    };
    auto want = r.path_to(
        from, [&](EntityId a) { return in_range(a, true); }, penalty);
    if (!want)
      want = r.path_to(
          from, [&](EntityId a) { return in_range(a, false); }, penalty);
    const auto got = r.path_to_range(from, x, y, range, penalty);
    ASSERT_EQ(got.has_value(), want.has_value()) << "case " << i;
    if (!got) continue;
    ++found;
    EXPECT_NEAR(got->cost, want->cost, 1e-6 * std::max(1.0, want->cost)) << "case " << i;
    ASSERT_EQ(got->areas.front(), from);
    EXPECT_EQ(in_range(got->areas.back(), true), in_range(want->areas.back(), true)) << "case " << i;
    EXPECT_TRUE(in_range(got->areas.back(), false)) << "case " << i;
    for (std::size_t k = 1; k < got->areas.size(); ++k) {
      const auto nb = r.neighbours(got->areas[k - 1]);
      ASSERT_NE(std::find(nb.begin(), nb.end(), got->areas[k]), nb.end()) << "case " << i << " step " << k;
      EXPECT_LT(penalty(got->areas[k]), std::numeric_limits<double>::infinity())
          << "a blocked area entered, case " << i;
    }
  }
  EXPECT_GT(found, 250) << "most cases have a path";
}

TEST(SearchPlanner, BrigadesSpreadOverUncoveredBuildings) {
  WorldModel w(301, chain_world(2));
  SearchSettings s;
  s.spread_mm = 50000;
  SearchPlanner sp(s);
  const auto g = sp.goals(w, {301, 302});
  ASSERT_EQ(g.size(), 2u);
  const auto a = w.xy(g.at(301)), b = w.xy(g.at(302));
  EXPECT_GE(distance_mm(*a, *b), 50000.0);
  // After covering the west end, 301's goal moves east.
  ChangeSet cs;
  cs.changes = {see_self(301, 1, 0, 0, 15000)};
  w.apply_sense(3, cs);
  EXPECT_FALSE(sp.uncovered(w, 101));
  const EntityId mine = sp.goal_for_self(w, {301, 302});
  ASSERT_NE(mine, 0);
  EXPECT_TRUE(sp.uncovered(w, mine));
}

}  // namespace
}  // namespace rcrs::agent
