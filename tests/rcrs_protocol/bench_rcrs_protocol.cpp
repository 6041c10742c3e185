// Google Benchmark: decode a KAConnectOK holding 2,000 areas with edges (about the size of the Sakae map) and
// apply it to the EntityTable. Target: under 10 ms.
#include <benchmark/benchmark.h>

#include <random>

#include "rcrs_protocol/messages.h"
#include "rcrs_protocol/urn.h"

namespace {

using namespace rcrs;  // NOLINT: benchmark file

// 1,000 roads and 1,000 buildings on a grid, each a polygon of 4–10 edges with neighbours, buildings carrying
// the §7.2 properties; 8 fire brigades; 35 config keys.
KAConnectOK sakae_sized(int areas) {
  std::mt19937 rng(20160701);
  KAConnectOK ok{1, 1000001, {}, {}};
  const int side = static_cast<int>(std::ceil(std::sqrt(areas)));
  for (int i = 0; i < areas; ++i) {
    const bool building = i % 2 == 1;
    Entity e(10000 + i, building ? urn::entity::kBuilding : urn::entity::kRoad);
    const int cx = (i % side) * 20000, cy = (i / side) * 20000;
    e.set(urn::prop::kX, cx);
    e.set(urn::prop::kY, cy);
    const int n = 4 + static_cast<int>(rng() % 7);
    std::vector<Edge> edges;
    for (int k = 0; k < n; ++k) {
      const double a0 = 2 * 3.14159265 * k / n, a1 = 2 * 3.14159265 * (k + 1) / n;
      const EntityId nb =
          (rng() % 3 == 0) ? 10000 + static_cast<int>(rng() % static_cast<unsigned>(areas)) : 0;
      edges.push_back(
          Edge{cx + static_cast<int>(8000 * std::cos(a0)), cy + static_cast<int>(8000 * std::sin(a0)),
               cx + static_cast<int>(8000 * std::cos(a1)), cy + static_cast<int>(8000 * std::sin(a1)), nb});
    }
    e.set(urn::prop::kEdges, std::move(edges));
    if (building) {
      e.set(urn::prop::kFloors, 2);
      e.set(urn::prop::kBuildingAttributes, 0);
      e.set(urn::prop::kBuildingCode, static_cast<int>(rng() % 3));
      e.set(urn::prop::kBuildingAreaGround, 100 + static_cast<int>(rng() % 900));
      e.set(urn::prop::kBuildingAreaTotal, 300 + static_cast<int>(rng() % 2000));
      e.set(urn::prop::kImportance, 1);
      e.set(urn::prop::kCapacity, 0);
    }
    ok.entities.push_back(std::move(e));
  }
  for (int f = 0; f < 8; ++f) {
    Entity fb(1000001 + f, urn::entity::kFireBrigade);
    fb.set(urn::prop::kX, 1000 * f);
    fb.set(urn::prop::kY, 1000 * f);
    fb.set(urn::prop::kPosition, 10000 + 2 * f);
    fb.set(urn::prop::kWaterQuantity, 15000);
    ok.entities.push_back(std::move(fb));
  }
  for (int k = 0; k < 35; ++k) ok.config.set("config.key." + std::to_string(k), std::to_string(k * 1000));
  return ok;
}

void BM_DecodeKAConnectOKAndApply(benchmark::State& state) {
  const Bytes body = encode_body(sakae_sized(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    auto r = decode_body(body);
    if (!r) {
      state.SkipWithError(r.error().what.c_str());
      break;
    }
    auto& ok = std::get<KAConnectOK>(*r);
    EntityTable table;
    for (auto& e : ok.entities) table.insert(std::move(e));
    benchmark::DoNotOptimize(table.size());
  }
  state.counters["body_bytes"] = static_cast<double>(body.size());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(body.size()));
}
BENCHMARK(BM_DecodeKAConnectOKAndApply)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_DecodeOnly(benchmark::State& state) {
  const Bytes body = encode_body(sakae_sized(2000));
  for (auto _ : state) {
    auto r = decode_body(body);
    benchmark::DoNotOptimize(r.ok());
  }
}
BENCHMARK(BM_DecodeOnly)->Unit(benchmark::kMillisecond);

void BM_EncodeKAConnectOK(benchmark::State& state) {
  const auto ok = sakae_sized(2000);
  for (auto _ : state) benchmark::DoNotOptimize(encode_body(ok).size());
}
BENCHMARK(BM_EncodeKAConnectOK)->Unit(benchmark::kMillisecond);

// One cycle's KASense (as in the captured session: ~25 changes, a few heard messages) decoded and merged.
void BM_DecodeKASenseAndApply(benchmark::State& state) {
  KAConnectOK world = sakae_sized(2000);
  EntityTable table;
  for (auto& e : world.entities) table.insert(std::move(e));
  KASense sense{1000001, 5, {}, {}};
  for (int i = 0; i < 25; ++i) {
    sense.updates.changes.push_back(
        EntityChange{10001 + 2 * i,
                     urn::entity::kBuilding,
                     {Property{urn::prop::kTemperature, 100 + i}, Property{urn::prop::kFieryness, 1},
                      Property{urn::prop::kBrokenness, 0}, Property{urn::prop::kCapacity, 0}}});
  }
  for (int i = 0; i < 3; ++i) sense.hearing.push_back(AKSpeak{1000002 + i, 4, 1, Bytes(20, 'x')});
  const Bytes body = encode_body(sense);
  for (auto _ : state) {
    auto r = decode_body(body);
    const auto stats = table.apply(std::get<KASense>(*r).updates);
    benchmark::DoNotOptimize(stats.updated);
  }
}
BENCHMARK(BM_DecodeKASenseAndApply)->Unit(benchmark::kMicrosecond);

void BM_EncodeDecodeCommand(benchmark::State& state) {
  const Message m = AKMove{.agent_id = 1, .time = 5, .path = {1, 2, 3, 4, 5, 6}};
  for (auto _ : state) {
    auto r = decode_body(encode_body(m));
    benchmark::DoNotOptimize(r.ok());
  }
}
BENCHMARK(BM_EncodeDecodeCommand);

}  // namespace

BENCHMARK_MAIN();
