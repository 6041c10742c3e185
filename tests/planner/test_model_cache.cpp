// The memo of single-agent models: a hit gives exactly what a build gives, different inputs never share an
// entry, the bound holds, and SPATAP-Ext plans the same with a shared memo as without one.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <vector>

#include "planner/grid_world.h"
#include "planner/model_cache.h"
#include "planner/registry.h"
#include "planner/static_task_model.h"
#include "plan_compare.h"

namespace rcrs::planner {
namespace {

std::shared_ptr<const World> grid(std::uint64_t seed, int buildings = 60) {
  GridWorldSpec spec;
  spec.buildings = buildings;
  spec.seed = seed;
  return std::make_shared<const World>(make_grid_world(spec));
}

std::vector<double> rewards(const World& w, const State& s) {
  std::vector<double> r(static_cast<std::size_t>(w.size()), 0.0);
  for (int b : s.burning_vertices()) r[static_cast<std::size_t>(b)] = w.vertex(b).area_m2 / 1000.0;
  return r;
}

void expect_same(const CachedAgentModel& a, const LocalModel& m, const StaticTaskValues& v) {
  EXPECT_EQ(a.model.node, m.node);
  EXPECT_EQ(a.model.adj, m.adj);
  EXPECT_EQ(a.model.tasks, m.tasks);
  EXPECT_EQ(a.model.start, m.start);
  EXPECT_EQ(a.model.horizon, m.horizon);
  EXPECT_TRUE(a.model.reward == m.reward);
  EXPECT_TRUE(a.values.v == v.v);
}

TEST(ModelCache, AHitIsExactlyWhatABuildGives) {
  const auto w = grid(3);
  const State s = make_random_state(*w, 6, 8, 3);
  const std::vector<double> r = rewards(*w, s);
  NodeGraph g(*w);
  LocalModelOptions o;
  ModelCache cache;
  LocalModelScratch scratch;
  for (int start : s.agent_vertex) {
    // Two contexts built separately from equal inputs: the second lookup is a hit.
    const auto c1 = std::make_shared<const ModelContext>(g, r, o, 0.95, 0.1, true);
    const auto c2 = std::make_shared<const ModelContext>(g, r, o, 0.95, 0.1, true);
    const auto a = cache.get(c1, g, start, r, o, 0.95, 0.1, scratch);
    const auto b = cache.get(c2, g, start, r, o, 0.95, 0.1, scratch);
    EXPECT_EQ(a.get(), b.get());
    LocalModelScratch fresh;
    const LocalModel m = build_local_model(g, start, r, o, fresh);
    const StaticTaskValues v = solve_static_tasks(m, 0.95, nullptr);
    expect_same(*b, m, v);
    EXPECT_TRUE(b->occupancy == boltzmann_occupancy(m, v, 0.95, 0.1));
  }
  EXPECT_EQ(cache.stats().misses, s.agent_vertex.size());
  EXPECT_EQ(cache.stats().hits, s.agent_vertex.size());
}

TEST(ModelCache, DifferentInputsNeverShareAnEntry) {
  const auto w = grid(4);
  const State s = make_random_state(*w, 1, 8, 4);
  std::vector<double> r = rewards(*w, s);
  NodeGraph g(*w);
  LocalModelOptions o;
  ModelCache cache;
  LocalModelScratch scratch;
  const int start = s.agent_vertex[0];
  auto get = [&](const std::vector<double>& rw, const LocalModelOptions& opt, double gamma) {
    return cache.get(std::make_shared<const ModelContext>(g, rw, opt, gamma, 0.1, false), g, start, rw, opt,
                     gamma, 0.1, scratch);
  };
  const auto base = get(r, o, 0.95);
  // Another start, another reward value, another option, another gamma, another contraction: all misses.
  const int other = s.agent_vertex[0] == 0 ? 1 : 0;
  cache.get(std::make_shared<const ModelContext>(g, r, o, 0.95, 0.1, false), g, other, r, o, 0.95, 0.1, scratch);
  std::vector<double> r2 = r;
  ASSERT_FALSE(base->model.tasks.empty());
  const int in_model = base->model.node[static_cast<std::size_t>(base->model.tasks.front())];
  r2[static_cast<std::size_t>(in_model)] *= 1.0000001;
  const auto changed = get(r2, o, 0.95);
  EXPECT_NE(changed.get(), base.get());
  EXPECT_TRUE(changed->model.reward != base->model.reward);
  LocalModelOptions o2 = o;
  o2.k = 1;
  get(r, o2, 0.95);
  get(r, o, 0.9);
  g.set_clusters({{s.burning_vertices()[0], s.burning_vertices()[1]}});
  std::vector<double> rc(static_cast<std::size_t>(g.node_count()), 0.0);
  rc[static_cast<std::size_t>(w->size())] = 1.0;
  get(rc, o, 0.95);
  EXPECT_EQ(cache.stats().misses, 6u);
  EXPECT_EQ(cache.stats().hits, 0u);
  g.set_clusters({});
  EXPECT_EQ(get(r, o, 0.95).get(), base.get());  // contraction undone: the first entry again
}

TEST(ModelCache, AModelOnAKeptShapeIsExactlyWhatABuildGives) {
  // The fires of one cycle with the next cycle's rewards (other confidences, same burning buildings): the
  // model is a miss, its shape a hit, and the result equals a fresh build. Another set of burning buildings
  // never uses the shape.
  const auto w = grid(6, 80);
  const State s = make_random_state(*w, 8, 10, 6);
  const std::vector<double> r = rewards(*w, s);
  NodeGraph g(*w);
  LocalModelOptions o;
  ModelCache cache;
  LocalModelScratch scratch;
  const auto ctx = std::make_shared<const ModelContext>(g, r, o, 0.95, 0.1, true);
  for (int start : s.agent_vertex) cache.get(ctx, g, start, r, o, 0.95, 0.1, scratch);
  std::vector<double> later = r;
  for (double& x : later) x *= 0.8125;  // every reward other, every task still a task
  const auto ctx2 = std::make_shared<const ModelContext>(g, later, o, 0.95, 0.1, true);
  EXPECT_NE(ctx2->hash(), ctx->hash());
  EXPECT_EQ(ctx2->shape_hash(), ctx->shape_hash());
  const auto before = cache.stats();
  for (int start : s.agent_vertex) {
    const auto got = cache.get(ctx2, g, start, later, o, 0.95, 0.1, scratch);
    LocalModelScratch fresh;
    const LocalModel m = build_local_model(g, start, later, o, fresh);
    const StaticTaskValues v = solve_static_tasks(m, 0.95, nullptr);
    expect_same(*got, m, v);
    EXPECT_TRUE(got->occupancy == boltzmann_occupancy(m, v, 0.95, 0.1));
  }
  const auto after = cache.stats();
  const std::set<int> starts(s.agent_vertex.begin(), s.agent_vertex.end());
  EXPECT_EQ(after.misses - before.misses, starts.size());      // new rewards: every model solved again
  EXPECT_EQ(after.shape_hits - before.shape_hits, starts.size());  // on the kept shapes
  // One task fewer: another shape.
  std::vector<double> fewer = r;
  fewer[static_cast<std::size_t>(s.burning_vertices().front())] = 0.0;
  const auto ctx3 = std::make_shared<const ModelContext>(g, fewer, o, 0.95, 0.1, true);
  EXPECT_NE(ctx3->shape_hash(), ctx->shape_hash());
  const auto hits = cache.stats().shape_hits;
  for (int start : s.agent_vertex) {
    const auto got = cache.get(ctx3, g, start, fewer, o, 0.95, 0.1, scratch);
    LocalModelScratch fresh;
    const LocalModel m = build_local_model(g, start, fewer, o, fresh);
    expect_same(*got, m, solve_static_tasks(m, 0.95, nullptr));
  }
  EXPECT_EQ(cache.stats().shape_hits, hits);
}

TEST(ModelCache, StaysWithinItsBound) {
  const auto w = grid(5, 120);
  const State s = make_random_state(*w, 1, 20, 5);
  const std::vector<double> r = rewards(*w, s);
  NodeGraph g(*w);
  LocalModelOptions o;
  o.pruning = false;  // big models
  ModelCache cache(64 << 10);
  LocalModelScratch scratch;
  const auto ctx = std::make_shared<const ModelContext>(g, r, o, 0.95, 0.1, true);
  for (int v = 0; v < w->size(); ++v) {
    cache.get(ctx, g, v, r, o, 0.95, 0.1, scratch);
    ASSERT_LE(cache.stats().bytes, std::size_t{64} << 10);
  }
  EXPECT_GT(cache.stats().evictions, 0u);
  EXPECT_LT(cache.stats().entries, static_cast<std::size_t>(w->size()));
  // A model evicted and asked for again is rebuilt, equal to the first build.
  const auto again = cache.get(ctx, g, 0, r, o, 0.95, 0.1, scratch);
  LocalModelScratch fresh;
  const LocalModel m = build_local_model(g, 0, r, o, fresh);
  expect_same(*again, m, solve_static_tasks(m, 0.95, nullptr));
}

TEST(ModelCache, TheLeastRecentlyUsedGoFirst) {
  // Entry `kept` is asked for after every other insertion, entry `idle` only once: when the bound forces
  // evictions, `idle` goes and `kept` stays.
  const auto w = grid(5, 120);
  const State s = make_random_state(*w, 1, 20, 5);
  const std::vector<double> r = rewards(*w, s);
  NodeGraph g(*w);
  LocalModelOptions o;
  o.pruning = false;
  ModelCache cache(64 << 10, false);
  LocalModelScratch scratch;
  const auto ctx = std::make_shared<const ModelContext>(g, r, o, 0.95, 0.1, true);
  const auto kept = cache.get(ctx, g, 0, r, o, 0.95, 0.1, scratch);
  const auto idle = cache.get(ctx, g, 1, r, o, 0.95, 0.1, scratch);
  for (int v = 2; v < w->size(); ++v) {
    cache.get(ctx, g, v, r, o, 0.95, 0.1, scratch);
    EXPECT_EQ(cache.get(ctx, g, 0, r, o, 0.95, 0.1, scratch).get(), kept.get());
  }
  ASSERT_GT(cache.stats().evictions, 0u);
  EXPECT_EQ(cache.get(ctx, g, 0, r, o, 0.95, 0.1, scratch).get(), kept.get());
  EXPECT_NE(cache.get(ctx, g, 1, r, o, 0.95, 0.1, scratch).get(), idle.get());  // rebuilt
}

TEST(ModelCache, SpatapExtPlansTheSameWithASharedMemo) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto w = grid(seed, 80);
    auto shared = std::make_shared<ModelCache>();
    auto a = make_planner("spatap_ext", w, {});
    auto b = make_planner("spatap_ext", w, {});
    a->set_model_cache(shared);
    b->set_model_cache(shared);
    for (int round = 0; round < 3; ++round) {
      const State s = make_random_state(*w, 8, 6 + round * 4, seed * 10 + static_cast<std::uint64_t>(round));
      auto alone = make_planner("spatap_ext", w, {});
      const Plan expect = alone->plan(s);
      for (Planner* p : {a.get(), b.get()}) {
        testing::expect_same_plan(p->plan(s), expect);
      }
    }
    // The second planner found every model the first had built.
    EXPECT_GE(shared->stats().hits, shared->stats().misses);
  }
}

}  // namespace
}  // namespace rcrs::planner
