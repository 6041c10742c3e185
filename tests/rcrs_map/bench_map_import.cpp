// Google Benchmarks of the map part: importing the RCRS maps, generating and importing cities up to the
// competition maximum of 10,000 buildings, and building the planning graph.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "rcrs_map/gml_map.h"
#include "rcrs_map/map_generator.h"
#include "rcrs_map/planning_graph.h"

namespace {

const std::filesystem::path kShared(RCRS_SHARED_DIR);

void import_file(benchmark::State& state, const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("needs ../shared: " + file.string() + " is absent").c_str());
    return;
  }
  const std::string text = rcrs::map::read_text_file(file);
  for (auto _ : state) {
    rcrs::map::GmlMap map = rcrs::map::parse_gml_map(text, file.string());
    benchmark::DoNotOptimize(map.entities.size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(text.size()));
}

void BM_ImportTestMap(benchmark::State& state) {
  import_file(state, kShared / "rcrs-maps/test/map/map.gml");
}
BENCHMARK(BM_ImportTestMap)->Unit(benchmark::kMillisecond);

void BM_ImportSakae(benchmark::State& state) {
  import_file(state, kShared / "rcrs-maps/sakae/map/map.gml");
}
BENCHMARK(BM_ImportSakae)->Unit(benchmark::kMillisecond);

void BM_LoadSakaeFromDisk(benchmark::State& state) {
  const auto file = kShared / "rcrs-maps/sakae/map/map.gml";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("needs ../shared");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(rcrs::map::load_gml_map(file).entities.size());
}
BENCHMARK(BM_LoadSakaeFromDisk)->Unit(benchmark::kMillisecond);

void BM_GenerateCity(benchmark::State& state) {
  const int buildings = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(rcrs::map::generate_city({.buildings = buildings, .seed = 3}).gml.size());
  }
}
BENCHMARK(BM_GenerateCity)->Arg(600)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_ImportGeneratedCity(benchmark::State& state) {
  const std::string gml =
      rcrs::map::generate_city({.buildings = static_cast<int>(state.range(0)), .seed = 3}).gml;
  for (auto _ : state) benchmark::DoNotOptimize(rcrs::map::parse_gml_map(gml, "generated").entities.size());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(gml.size()));
}
BENCHMARK(BM_ImportGeneratedCity)->Arg(600)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_PlanningGraphSakae(benchmark::State& state) {
  const auto file = kShared / "rcrs-maps/sakae/map/map.gml";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("needs ../shared");
    return;
  }
  const rcrs::map::GmlMap map = rcrs::map::load_gml_map(file);
  for (auto _ : state) {
    const auto g = rcrs::map::PlanningGraph::build(map.entities, {.near_radius_m = 50});
    benchmark::DoNotOptimize(g.size());
  }
}
BENCHMARK(BM_PlanningGraphSakae)->Unit(benchmark::kMillisecond);

void BM_PlanningGraphGenerated(benchmark::State& state) {
  const rcrs::map::GmlMap map = rcrs::map::parse_gml_map(
      rcrs::map::generate_city({.buildings = static_cast<int>(state.range(0)), .seed = 3}).gml,
      "generated");
  for (auto _ : state) {
    const auto g = rcrs::map::PlanningGraph::build(map.entities, {.near_radius_m = 50});
    benchmark::DoNotOptimize(g.size());
  }
}
BENCHMARK(BM_PlanningGraphGenerated)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
