// Google Benchmarks of one decision step (plan() for all agents together), each case with Greedy in the same
// run.
//   Town37:   37 buildings, 8 agents, 10 burning           (target <= 1 ms)
//   City600:  600 buildings, 48 agents, 100 burning        (target <= 10 ms)
//   City10k:  10,000 buildings, 100 agents, 300 burning    (target <= 100 ms, peak memory <= 500 MB)
//   City2kFewFires: 2,000 buildings, 100 agents, 2 burning (the city game once its first fires are out)
//   DCOP allocators (dcop_greedy, dsa, max_sum, binary_max_sum): City600 (target dsa <= 5 ms, binary_max_sum
//   <= 10 ms) and City10k under a 100 ms deadline (target <= 100 ms with a valid plan; `fallback_agents`
//   counts agents the greedy fallback had to plan, `timeouts` plans that did not finish)
//   District: Optimal on 8 buildings, 2 agents, horizon 20, 30-vertex district, full solve (target <= 2 s)
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "planner/grid_world.h"
#include "planner/model_cache.h"
#include "planner/registry.h"

namespace rcrs::planner {
namespace {

struct Case {
  std::shared_ptr<const World> world;
  std::vector<State> states;
};

const Case& city(int buildings, int agents, int burning) {
  static std::map<std::tuple<int, int, int>, Case> cache;
  const auto key = std::make_tuple(buildings, agents, burning);
  auto it = cache.find(key);
  if (it != cache.end()) {
    return it->second;
  }
  GridWorldSpec spec;
  spec.buildings = buildings;
  spec.non_flammable_fraction = 0.02;
  Case c;
  c.world = std::make_shared<const World>(make_grid_world(spec));
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    c.states.push_back(make_random_state(*c.world, agents, burning, seed, true));
  }
  return cache.emplace(key, std::move(c)).first->second;
}

// Planner parameters by name.
using Params = std::map<std::string, std::string>;

// budget_ms < 0: no deadline; 0: zero budget; > 0: a deadline that far from the start of each plan().
// Every plan starts with an empty model memo (a plan from scratch) unless `warm`: then the memo is kept, as
// when a process's brigades plan the same states one after the other.
void run(benchmark::State& bs, const Case& c, const std::string& name, double budget_ms = -1,
         bool warm = false, const Params& params = {}) {
  auto planner = make_planner(name, c.world, params);
  std::size_t i = 0;
  std::int64_t states = 0;
  int timeouts = 0;
  int fallback = 0;
  for (auto _ : bs) {
    if (!warm) planner->set_model_cache(std::make_shared<ModelCache>());
    const Deadline deadline =
        budget_ms < 0 ? Deadline::never()
        : budget_ms == 0
            ? Deadline::expired()
            : Deadline::in(std::chrono::microseconds(static_cast<std::int64_t>(budget_ms * 1000)));
    const Plan p = planner->plan(c.states[i++ % c.states.size()], deadline);
    states += p.model_size.states;
    timeouts += p.status == PlannerStatus::kTimeout ? 1 : 0;
    for (const AgentPlan& a : p.agents) {
      fallback += a.fallback ? 1 : 0;
      if (a.next_vertex < 0) {
        bs.SkipWithError("invalid plan: an agent without a move");
      }
    }
    benchmark::DoNotOptimize(p.agents.data());
  }
  bs.counters["model_states"] =
      benchmark::Counter(static_cast<double>(states), benchmark::Counter::kAvgIterations);
  bs.counters["vertices"] = c.world->size();
  bs.counters["timeouts"] = timeouts;
  bs.counters["fallback_agents"] =
      benchmark::Counter(static_cast<double>(fallback), benchmark::Counter::kAvgIterations);
}

void Town37(benchmark::State& bs, const std::string& name) {
  run(bs, city(37, 8, 10), name);
}
void City600(benchmark::State& bs, const std::string& name, const Params& params = {}) {
  run(bs, city(600, 48, 100), name, -1, false, params);
}
void City600Warm(benchmark::State& bs, const std::string& name, const Params& params = {}) {
  run(bs, city(600, 48, 100), name, -1, true, params);
}
// The next cycle: the same burning buildings with other confidences (every fire's weight decays a little
// each plan), the memo kept: models are solved again, on kept shapes.
void City600Reweighted(benchmark::State& bs, const std::string& name, bool shapes, const Params& params = {}) {
  const Case& c = city(600, 48, 100);
  auto planner = make_planner(name, c.world, params);
  planner->set_model_cache(std::make_shared<ModelCache>(8u << 20, shapes));
  State s = c.states[0];
  if (s.fire_weight.empty()) s.fire_weight.assign(static_cast<std::size_t>(c.world->size()), 1.0);
  std::int64_t states = 0;
  for (auto _ : bs) {
    for (const int v : s.burning_vertices()) s.fire_weight[static_cast<std::size_t>(v)] *= 0.999;
    const Plan p = planner->plan(s);
    states += p.model_size.states;
    benchmark::DoNotOptimize(p.agents.data());
  }
  bs.counters["model_states"] =
      benchmark::Counter(static_cast<double>(states), benchmark::Counter::kAvgIterations);
}
void City10k(benchmark::State& bs, const std::string& name) {
  run(bs, city(10000, 100, 300), name);
}
// A big city with few fires (the real kernel's 2,000-building game after its first fires are out): every
// agent's breadth-first search runs until it has found them all, across most of the map.
void City2kFewFires(benchmark::State& bs, const std::string& name, const Params& params = {}) {
  run(bs, city(2000, 100, 2), name, -1, false, params);
}
// Zero budget: the greedy fallback for every agent.
void City10kZeroBudget(benchmark::State& bs, const std::string& name) {
  run(bs, city(10000, 100, 300), name, 0);
}
// A 100 ms deadline per plan (the DCOP allocators' target).
void City10kDeadline100(benchmark::State& bs, const std::string& name) {
  run(bs, city(10000, 100, 300), name, 100);
}

const Case& district() {
  static const Case c = [] {
    Case d;
    d.world = std::make_shared<const World>(make_district(8, 30, 5));
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      d.states.push_back(make_random_state(*d.world, 2, 3, seed));
    }
    return d;
  }();
  return c;
}

// Optimal: a fresh planner per iteration, so every iteration builds and solves the full MMDP (20 sweeps).
void DistrictOptimal(benchmark::State& bs) {
  const Case& c = district();
  std::int64_t states = 0;
  for (auto _ : bs) {
    auto planner = make_planner("optimal", c.world, {{"horizon", "20"}});
    const Plan p = planner->plan(c.states[0]);
    if (p.status != PlannerStatus::kExact) {
      bs.SkipWithError(p.message.c_str());
    }
    states = p.model_size.states;
    benchmark::DoNotOptimize(p.agents.data());
  }
  bs.counters["model_states"] = static_cast<double>(states);
}
void District(benchmark::State& bs, const std::string& name) {
  run(bs, district(), name);
}

BENCHMARK_CAPTURE(Town37, greedy, std::string("greedy"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Town37, spatap_ext, std::string("spatap_ext"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Town37, spatap, std::string("spatap"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Town37, sa, std::string("sa"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(City600, greedy, std::string("greedy"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600, spatap_ext, std::string("spatap_ext"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600, spatap_ext_cluster_values, std::string("spatap_ext"), Params{{"cluster_values", "true"}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600Warm, spatap_ext, std::string("spatap_ext"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600Warm, spatap_ext_cluster_values, std::string("spatap_ext"),
                  Params{{"cluster_values", "true"}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600Reweighted, spatap_ext, std::string("spatap_ext"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600Reweighted, spatap_ext_cluster_values, std::string("spatap_ext"), true,
                  Params{{"cluster_values", "true"}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600Reweighted, spatap_ext_no_shapes, std::string("spatap_ext"), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City10k, greedy, std::string("greedy"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City10k, spatap_ext, std::string("spatap_ext"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City2kFewFires, greedy, std::string("greedy"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City2kFewFires, spatap_ext, std::string("spatap_ext"))->Unit(benchmark::kMillisecond);
// As the team runs it: team.horizon-cap 50 (the planner's own cap is 100).
BENCHMARK_CAPTURE(City2kFewFires, spatap_ext_team_cap, std::string("spatap_ext"),
                  Params{{"horizon_cap", "50"}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City10kZeroBudget, spatap_ext, std::string("spatap_ext"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600, dcop_greedy, std::string("dcop_greedy"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600, dsa, std::string("dsa"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600, dsa_distributed, std::string("dsa_distributed"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600, max_sum, std::string("max_sum"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City600, binary_max_sum, std::string("binary_max_sum"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City10kDeadline100, dcop_greedy, std::string("dcop_greedy"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City10kDeadline100, dsa, std::string("dsa"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City10kDeadline100, dsa_distributed, std::string("dsa_distributed"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City10kDeadline100, max_sum, std::string("max_sum"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(City10kDeadline100, binary_max_sum, std::string("binary_max_sum"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(DistrictOptimal)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(District, greedy, std::string("greedy"))->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rcrs::planner

BENCHMARK_MAIN();
