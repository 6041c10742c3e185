// rcrs-replay: a game (the kernel's truth and the team's decisions) as one self-contained HTML page.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <map>

#include "replay/decisions_reader.h"
#include "replay/kernel_log_reader.h"
#include "replay/map_areas.h"
#include "replay/mini_record_reader.h"
#include "replay/page_writer.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  CLI::App app{
      "rcrs-replay: writes one self-contained HTML page of a game: the map, the kernel's truth step by step and "
      "the team's decisions"};
  std::string map, kernel_log, record, scores, out, title, log_level = "warn";
  std::vector<std::string> decisions;
  bool no_scores = false;
  std::vector<int> print_burning;
  app.add_option("--map", map, "map folder (map.gml or map/map.gml) or GML file; checked against the log");
  auto* klog = app.add_option("--kernel-log", kernel_log, "rcrs-server game log (rescue.log.7z)");
  auto* rec = app.add_option("--record", record, "mini kernel record (rcrs-mini-kernel --record)");
  klog->excludes(rec);
  app.add_option("--scores", scores, "score per step, `step<TAB>score` (default: scores.tsv beside the kernel log)");
  app.add_flag("--no-scores", no_scores, "ignore scores.tsv; compute the building-damage score from the truth");
  app.add_option("--decisions", decisions, "decision log(s) of rcrs-fire-agent --decision-log (repeatable)");
  app.add_option("--out", out, "the HTML page to write")->required();
  app.add_option("--title", title, "page title (default: the log's file name)");
  app.add_option("--print-burning", print_burning,
                 "also print `burning at step N: id id ...` (fieryness 1..3 in the truth) for step N (repeatable)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");
  CLI11_PARSE(app, argc, argv);
  if (kernel_log.empty() == record.empty()) {
    std::fprintf(stderr, "rcrs-replay: give exactly one of --kernel-log FILE or --record FILE\n");
    return 2;
  }
  auto log = spdlog::stderr_color_mt("replay");
  log->set_level(spdlog::level::from_str(log_level));
  log->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  const auto start = std::chrono::steady_clock::now();
  try {
    // The decision logs (and a kernel log's map) are read on a second thread while the game is decompressed.
    auto team = std::async(std::launch::async, [&] {
      rcrs::replay::Game t;
      for (const auto& d : decisions) rcrs::replay::read_decisions(d, t);
      return t;
    });
    std::future<std::vector<rcrs::replay::Area>> map_areas;
    if (!kernel_log.empty() && !map.empty())
      map_areas = std::async(std::launch::async, [&] { return rcrs::replay::load_map_areas(map); });
    rcrs::replay::Game game;
    if (!kernel_log.empty()) {
      game = rcrs::replay::read_kernel_log(kernel_log, log);
      if (map_areas.valid())
        rcrs::replay::check_map_matches(map_areas.get(), rcrs::replay::find_map_gml(map).string(), game);
      fs::path score_file = scores;
      if (score_file.empty() && !no_scores) {
        const fs::path beside = fs::path(kernel_log).parent_path() / "scores.tsv";
        if (fs::is_regular_file(beside)) score_file = beside;
      }
      if (!score_file.empty()) rcrs::replay::read_scores_tsv(score_file, game);
      else rcrs::replay::compute_building_damage_scores(game);
    } else {
      game = rcrs::replay::read_mini_record(record, map);
      if (!scores.empty()) rcrs::replay::read_scores_tsv(scores, game);
    }
    const auto read_done = std::chrono::steady_clock::now();
    log->info("read the game in {:.0f} ms", std::chrono::duration<double, std::milli>(read_done - start).count());
    {
      rcrs::replay::Game t = team.get();
      game.decisions = std::move(t.decisions);
      game.decisions_source = std::move(t.decisions_source);
    }
    rcrs::replay::check_decisions_match(game);
    log->info("waited {:.0f} ms more for the decisions",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - read_done).count());
    if (title.empty()) title = "rcrs-replay: " + fs::path(game.source).filename().string();
    for (int step : print_burning) {
      if (step < 0 || step > static_cast<int>(game.frames.size())) {
        std::fprintf(stderr, "rcrs-replay: --print-burning %d: the game has steps 0..%zu\n", step, game.frames.size());
        return 2;
      }
      std::map<rcrs::EntityId, int> fiery;
      for (const auto& b : game.initial_buildings) fiery[b.id] = b.fieryness;
      for (int t = 1; t <= step; ++t)
        for (const auto& b : game.frames[static_cast<std::size_t>(t - 1)].buildings) fiery[b.id] = b.fieryness;
      std::printf("burning at step %d:", step);
      for (const auto& [id, f] : fiery)
        if (f >= 1 && f <= 3) std::printf(" %d", id);
      std::printf("\n");
    }
    rcrs::replay::write_page(game, title, out);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("rcrs-replay: wrote %s (%d steps, %zu areas, %zu decisions, %.1f MB) in %.0f ms\n", out.c_str(),
                static_cast<int>(game.frames.size()), game.areas.size(), game.decisions.size(),
                static_cast<double>(fs::file_size(out)) / 1e6, ms);
    return 0;
  } catch (const rcrs::replay::ReplayError& e) {
    std::fprintf(stderr, "rcrs-replay: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcrs-replay: unexpected failure: %s\n", e.what());
    return 1;
  }
}
