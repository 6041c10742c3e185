// rcrs-mini-kernel: a loopback RCRS kernel for tests and the demo (see README "mini kernel").
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <utility>

#include "mini_kernel/kernel_config.h"
#include "mini_kernel/kernel_engine.h"
#include "mini_kernel/kernel_server.h"

#ifndef RCRS_DEFAULT_MAP_DIR
#define RCRS_DEFAULT_MAP_DIR "maps/small"
#endif

namespace {

// The command line.
struct CliOptions {
  std::string map_dir = RCRS_DEFAULT_MAP_DIR;
  std::vector<std::string> config_files;
  rcrs::kernel::ServerOptions so;
  int port = 27931;
  std::optional<int> steps, think, ignore_until, connect_time;
  std::optional<std::int64_t> seed;
  std::string log_level = "info";
  std::string buildings;
  std::string fire_model, rays;
};

void add_options(CLI::App& app, CliOptions& o) {
  app.add_option("--map", o.map_dir, "map folder with map.gml and scenario.xml (or a map/ subfolder)");
  app.add_option("--port", o.port, "TCP port (0 = ephemeral, printed)")->check(CLI::Range(0, 65535));
  app.add_option("--bind", o.so.bind, "listen address (loopback only unless --allow-remote)");
  app.add_flag("--allow-remote", o.so.allow_remote, "allow a non-loopback --bind address");
  app.add_option("--steps", o.steps, "kernel.timesteps (default 300)")->check(CLI::PositiveNumber);
  app.add_option("--think-time", o.think, "kernel.agents.think-time, ms (default 1000)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--ignore-until", o.ignore_until, "kernel.agents.ignoreuntil (default 3)");
  app.add_option("--connect-time", o.connect_time, "kernel.startup.connect-time, ms (default 300000)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", o.seed, "random.seed: fire model jitter and comms noise (default 1023)");
  app.add_option("-c,--config", o.config_files,
                 "config file(s), `key: value` per line, # comments (repeatable)");
  app.add_flag("--fast", o.so.fast, "end a step as soon as every agent has sent an action");
  app.add_option("--fast-grace", o.so.fast_grace_ms,
                 "with --fast: ms to wait after the last action for trailing Speak/Subscribe (default 20)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-connections", o.so.max_connections,
                 "most connections open at once; beyond it KAConnectError (default 0: 2 x slots + 16)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--score-csv", o.so.score_csv, "write the score after every step to this CSV");
  app.add_option("--summary", o.so.summary,
                 "write a JSON summary (score, rejected commands by reason, timing)");
  app.add_option("--record", o.so.record,
                 "write the game (per-step changes, extinguish commands, score) as JSON lines for rcrs-replay");
  app.add_option("--buildings", o.buildings,
                 "CSV of building,floors[,code]: the floors and materials the real kernel's GIS drew (its "
                 "fire.log; scripts/real-buildings), instead of the GML's");
  app.add_option("--fire-model", o.fire_model,
                 "fire-model.kind: outline (this project's own model) or resq (resq-fire's physics)")
      ->check(CLI::IsMember({"outline", "resq"}));
  app.add_option(
      "--rays", o.rays,
      "fire-model.rays-dir: resq-fire's ray cache folder (e.g. rcrs-server's rays/); without it, or "
      "without a file for the map, the resq model samples the rays as resq-fire does");
  app.add_option("--log-level", o.log_level, "trace, debug, info, warn, error, off");
}

// The config files, then the command line's overrides; the server options that come from the config.
rcrs::kernel::KernelConfig make_config(CliOptions& o) {
  rcrs::kernel::KernelConfig config;
  for (const auto& f : o.config_files) config.load_file(f);
  if (o.steps) config.set("kernel.timesteps", std::to_string(*o.steps), "--steps");
  if (o.think) config.set("kernel.agents.think-time", std::to_string(*o.think), "--think-time");
  if (o.ignore_until) config.set("kernel.agents.ignoreuntil", std::to_string(*o.ignore_until), "--ignore-until");
  if (o.connect_time) config.set("kernel.startup.connect-time", std::to_string(*o.connect_time), "--connect-time");
  if (o.seed) config.set("random.seed", std::to_string(*o.seed), "--seed");
  if (!o.fire_model.empty()) config.set("fire-model.kind", o.fire_model, "--fire-model");
  if (!o.rays.empty()) config.set("fire-model.rays-dir", o.rays, "--rays");
  o.so.port = static_cast<std::uint16_t>(o.port);
  o.so.record_map = std::filesystem::absolute(o.map_dir);
  o.so.steps = static_cast<int>(config.get_int("kernel.timesteps", 300));
  o.so.think_time_ms = static_cast<int>(config.get_int("kernel.agents.think-time", 1000));
  o.so.connect_time_ms = static_cast<int>(config.get_int("kernel.startup.connect-time", 300000));
  return config;
}

void print_summary(const rcrs::kernel::RunSummary& s, const rcrs::kernel::KernelEngine& engine) {
  std::printf("steps run: %d\nfinal score: %.6f\nagents acknowledged: %d, connect errors: %d, dropped: %zu\n",
              s.steps_run, s.final_score, s.agents_acknowledged, s.connect_errors, s.dropped.size());
  for (const auto& d : s.dropped) {
    if (d.agent != 0) {
      std::printf("  dropped agent %d at t=%d: %s\n", d.agent, d.time, d.reason.c_str());
    } else {
      std::printf("  closed connection from %s (never an agent) at t=%d: %s\n", d.remote.c_str(), d.time,
                  d.reason.c_str());
    }
  }
  std::printf("rejected commands by reason:\n%s", engine.counters().to_text().c_str());
  std::printf("kernel CPU per step: mean %.3f ms, max %.3f ms (kernel thread; wall %.1f ms incl. think time)\n",
              s.timing.cpu_ms_mean, s.timing.cpu_ms_max, s.timing.wall_ms_mean);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rcrs-mini-kernel: a loopback RCRS kernel (protobuf protocol v2) with its own fire model"};
  CliOptions o;
  add_options(app, o);
  CLI11_PARSE(app, argc, argv);

  auto log = spdlog::stderr_color_mt("kernel");
  log->set_level(spdlog::level::from_str(o.log_level));
  log->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  try {
    const rcrs::kernel::KernelConfig config = make_config(o);
    rcrs::kernel::KernelScenario scenario = rcrs::kernel::load_kernel_scenario(o.map_dir, config);
    if (!o.buildings.empty()) {
      const int n = rcrs::kernel::apply_buildings(scenario.world, o.buildings);
      log->info("floors and materials of {} buildings from {}", n, o.buildings);
    }
    rcrs::kernel::KernelEngine engine(std::move(scenario), config, log);
    rcrs::kernel::KernelServer server(engine, o.so, log);
    std::printf("rcrs-mini-kernel listening on %s:%u (map %s, %zu agent slot(s))\n", o.so.bind.c_str(),
                static_cast<unsigned>(server.port()), o.map_dir.c_str(), engine.agents().size());
    std::fflush(stdout);
    print_summary(server.run(), engine);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcrs-mini-kernel: %s\n", e.what());
    return 2;
  }
}
