// The memo of single-agent models: a hit gives exactly what a build gives, different inputs never share an
// entry, the bound holds, and SPATAP-Ext plans the same with a shared memo as without one, also when
// planners on several threads share it.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <thread>
#include <vector>

#include "planner/grid_world.h"
#include "planner/model_cache.h"
#include "planner/plan_memo.h"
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

// A grid world with a random state (world and state seeded by `seed`), its rewards, and what every look-up
// takes besides (gamma 0.95, tau 0.1).
struct Grid {
  Grid(std::uint64_t seed, int buildings, int agents, int fires)
      : w(grid(seed, buildings)), s(make_random_state(*w, agents, fires, seed)), r(rewards(*w, s)), g(*w) {}
  std::shared_ptr<const ModelContext> context(const std::vector<double>& rw) const {
    return std::make_shared<const ModelContext>(g, rw, o, 0.95, 0.1, true);
  }
  std::shared_ptr<const CachedAgentModel> get(ModelCache& cache, const std::shared_ptr<const ModelContext>& c,
                                              int start, const std::vector<double>& rw) {
    return cache.get(c, g, start, rw, o, 0.95, 0.1, scratch);
  }
  // `got` is what a fresh build for `start` over `rw` gives, occupancy included.
  void expect_as_built(const CachedAgentModel& got, int start, const std::vector<double>& rw) const {
    LocalModelScratch fresh;
    const LocalModel m = build_local_model(g, start, rw, o, fresh);
    const StaticTaskValues v = solve_static_tasks(m, 0.95, nullptr);
    expect_same(got, m, v);
    EXPECT_TRUE(got.occupancy == boltzmann_occupancy(m, v, 0.95, 0.1));
  }

  std::shared_ptr<const World> w;
  State s;
  std::vector<double> r;
  NodeGraph g;
  LocalModelOptions o;
  LocalModelScratch scratch;
};

TEST(ModelCache, AHitIsExactlyWhatABuildGives) {
  Grid x(3, 60, 6, 8);
  ModelCache cache;
  for (int start : x.s.agent_vertex) {
    // Two contexts built separately from equal inputs: the second lookup is a hit.
    const auto a = x.get(cache, x.context(x.r), start, x.r);
    const auto b = x.get(cache, x.context(x.r), start, x.r);
    EXPECT_EQ(a.get(), b.get());
    x.expect_as_built(*b, start, x.r);
  }
  EXPECT_EQ(cache.stats().misses, x.s.agent_vertex.size());
  EXPECT_EQ(cache.stats().hits, x.s.agent_vertex.size());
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
  Grid x(6, 80, 8, 10);
  ModelCache cache;
  const auto ctx = x.context(x.r);
  for (int start : x.s.agent_vertex) x.get(cache, ctx, start, x.r);
  std::vector<double> later = x.r;
  for (double& v : later) v *= 0.8125;  // every reward other, every task still a task
  const auto ctx2 = x.context(later);
  EXPECT_NE(ctx2->hash(), ctx->hash());
  EXPECT_EQ(ctx2->shape_hash(), ctx->shape_hash());
  const auto before = cache.stats();
  for (int start : x.s.agent_vertex) x.expect_as_built(*x.get(cache, ctx2, start, later), start, later);
  const auto after = cache.stats();
  const std::set<int> starts(x.s.agent_vertex.begin(), x.s.agent_vertex.end());
  EXPECT_EQ(after.misses - before.misses, starts.size());      // new rewards: every model solved again
  EXPECT_EQ(after.shape_hits - before.shape_hits, starts.size());  // on the kept shapes
  // One task fewer: another shape.
  std::vector<double> fewer = x.r;
  fewer[static_cast<std::size_t>(x.s.burning_vertices().front())] = 0.0;
  const auto ctx3 = x.context(fewer);
  EXPECT_NE(ctx3->shape_hash(), ctx->shape_hash());
  const auto hits = cache.stats().shape_hits;
  for (int start : x.s.agent_vertex) x.expect_as_built(*x.get(cache, ctx3, start, fewer), start, fewer);
  EXPECT_EQ(cache.stats().shape_hits, hits);
}

TEST(ModelCache, StaysWithinItsBound) {
  Grid x(5, 120, 1, 20);
  x.o.pruning = false;  // big models
  ModelCache cache(64 << 10);
  const auto ctx = x.context(x.r);
  for (int v = 0; v < x.w->size(); ++v) {
    x.get(cache, ctx, v, x.r);
    ASSERT_LE(cache.stats().bytes, std::size_t{64} << 10);
  }
  EXPECT_GT(cache.stats().evictions, 0u);
  EXPECT_LT(cache.stats().entries, static_cast<std::size_t>(x.w->size()));
  // A model evicted and asked for again is rebuilt, equal to the first build.
  x.expect_as_built(*x.get(cache, ctx, 0, x.r), 0, x.r);
}

TEST(ModelCache, TheLeastRecentlyUsedGoFirst) {
  // Entry `kept` is asked for after every other insertion, entry `idle` only once: when the bound forces
  // evictions, `idle` goes and `kept` stays.
  Grid x(5, 120, 1, 20);
  x.o.pruning = false;
  ModelCache cache(64 << 10, false);
  const auto ctx = x.context(x.r);
  const auto kept = x.get(cache, ctx, 0, x.r);
  const auto idle = x.get(cache, ctx, 1, x.r);
  for (int v = 2; v < x.w->size(); ++v) {
    x.get(cache, ctx, v, x.r);
    EXPECT_EQ(x.get(cache, ctx, 0, x.r).get(), kept.get());
  }
  ASSERT_GT(cache.stats().evictions, 0u);
  EXPECT_EQ(x.get(cache, ctx, 0, x.r).get(), kept.get());
  EXPECT_NE(x.get(cache, ctx, 1, x.r).get(), idle.get());  // rebuilt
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

TEST(ModelCache, PlannersOnSeveralThreadsPlanAsOneAloneWithTheSharedMemos) {
  // The agents of a process may plan on several threads (launcher.threads) with one model memo and one plan
  // memo: four threads of planners, each planning the same rounds (equal states at once, so lookups, builds,
  // kept shapes and stores of one entry race), a small bound forcing evictions meanwhile; every plan equals
  // that of a planner alone without memos.
  const auto w = grid(9, 100);
  std::vector<State> states;
  std::vector<Plan> expect;
  for (int round = 0; round < 6; ++round) {
    states.push_back(make_random_state(*w, 8, 6 + round * 2, 90 + static_cast<std::uint64_t>(round)));
    expect.push_back(make_planner("spatap_ext", w, {})->plan(states.back()));
  }
  auto models = std::make_shared<ModelCache>(256 << 10);
  auto plans = std::make_shared<PlanMemo>(64 << 10);
  constexpr int kThreads = 4;
  std::vector<std::vector<Plan>> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      auto p = make_planner("spatap_ext", w, {});
      p->set_model_cache(models);
      p->set_plan_memo(plans);
      for (int pass = 0; pass < 3; ++pass) {
        for (std::size_t i = 0; i < states.size(); ++i) {
          const std::size_t k = (i + static_cast<std::size_t>(t)) % states.size();  // threads start apart
          if (pass == 2) got[static_cast<std::size_t>(t)].push_back(p->plan(states[k]));
          else (void)p->plan(states[k]);
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    for (std::size_t i = 0; i < states.size(); ++i) {
      SCOPED_TRACE("thread " + std::to_string(t) + " state " + std::to_string(i));
      const std::size_t k = (i + static_cast<std::size_t>(t)) % states.size();
      testing::expect_same_plan(got[static_cast<std::size_t>(t)][i], expect[k]);
    }
  }
  const ModelCacheStats m = models->stats();
  EXPECT_GT(m.hits, 0u);
  EXPECT_GT(m.evictions, 0u);
  EXPECT_LE(m.bytes, std::size_t{256} << 10);
  EXPECT_GT(plans->stats().hits, 0u);
}

}  // namespace
}  // namespace rcrs::planner
