// Google Benchmark of the mini kernel's socket-free step on Sakae: begin_step, 48 KASense computed and
// encoded, 48 commands (half moves) filtered and applied, fire model, score.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "rcrs_protocol/messages.h"
#include "rcrs_protocol/urn.h"
#include "mini_kernel/kernel_engine.h"

namespace {

using namespace rcrs;
using namespace rcrs::kernel;

const std::filesystem::path kSakae = std::filesystem::path(RCRS_SHARED_DIR) / "rcrs-maps/sakae/map";

std::unique_ptr<KernelEngine> make_engine() {
  KernelConfig cfg;
  KernelScenario sc = load_kernel_scenario(kSakae, cfg);
  for (std::size_t i = 0; i < sc.world.ids_of_type(urn::entity::kBuilding).size() && i < 600; i += 60) {
    sc.fires.push_back(sc.world.ids_of_type(urn::entity::kBuilding)[i]);
  }
  return std::make_unique<KernelEngine>(std::move(sc), cfg);
}

void BM_SakaeStep(benchmark::State& state) {
  if (!std::filesystem::exists(kSakae / "map.gml")) {
    state.SkipWithError("needs ../shared (rcrs-maps/sakae)");
    return;
  }
  auto engine = make_engine();
  std::vector<EntityId> agents;
  for (const auto& a : engine->agents()) agents.push_back(a.id);
  std::size_t bytes = 0;
  for (auto _ : state) {
    engine->begin_step();
    const int t = engine->time();
    std::vector<KernelCommand> cmds;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      Bytes frame = encode_frame(engine->sense(agents[i]));
      bytes += frame.size();
      const Entity* me = engine->world().find(agents[i]);
      const EntityId pos = me->position().value_or(0);
      const auto nb = engine->world().find(pos)->neighbours();
      if (t % 2 == 0 && !nb.empty()) {
        cmds.push_back(
            {agents[i], AKMove{.agent_id = agents[i], .time = t, .path = {pos, nb[(t + i) % nb.size()]}}});
      } else {
        cmds.push_back({agents[i], AKRest{.agent_id = agents[i], .time = t}});
      }
    }
    benchmark::DoNotOptimize(engine->end_step(cmds));
  }
  state.counters["sense_bytes_per_step"] = benchmark::Counter(double(bytes) / state.iterations());
}
BENCHMARK(BM_SakaeStep)->Unit(benchmark::kMillisecond)->Iterations(100);

}  // namespace

BENCHMARK_MAIN();
