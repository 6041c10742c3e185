#include "agent/launcher.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <pthread.h>
#include <thread>

#include "agent/fire_brigade_agent.h"
#include "agent/fire_station_agent.h"
#include "planner/registry.h"
#include "rcrs_protocol/connection.h"

namespace rcrs::agent {

namespace {

/// Starts agents of one kind: `count` at once, or (count < 0) one after the other until "No more agents".
class AgentChain {
 public:
  AgentChain(std::string role, int count, boost::asio::io_context& io, std::shared_ptr<TeamContext> ctx,
             std::shared_ptr<spdlog::logger> log, int& next_request_id,
             std::vector<std::unique_ptr<BaseAgent>>& agents, std::function<void()> on_agent_end)
      : role_(std::move(role)),
        count_(count),
        io_(io),
        ctx_(std::move(ctx)),
        log_(std::move(log)),
        next_request_id_(next_request_id),
        agents_(agents),
        on_agent_end_(std::move(on_agent_end)) {}

  void start() {
    if (count_ < 0) {
      launch_one();
    } else {
      for (int i = 0; i < count_; ++i) launch_one();
    }
  }
  bool counting_up() const { return count_ < 0; }

 private:
  void launch_one() {
    Connection::Options o;
    o.host = ctx_->settings.host;
    o.port = static_cast<std::uint16_t>(ctx_->settings.port);
    o.logger = log_;
    o.label = role_ + " #" + std::to_string(next_request_id_);
    auto link = Connection::create(io_, o);
    std::unique_ptr<BaseAgent> a;
    if (role_ == "station") {
      a = std::make_unique<FireStationAgent>(link, ctx_, log_, next_request_id_++);
    } else {
      a = std::make_unique<FireBrigadeAgent>(link, ctx_, log_, next_request_id_++);
    }
    const bool chain = count_ < 0;
    a->on_connected = [this, chain, weak = std::weak_ptr<Connection>(link)](BaseAgent& agent) {
      if (auto c = weak.lock()) c->set_label((agent.role() == "station" ? "fs " : "fb ") + std::to_string(agent.id()));
      if (chain) launch_one();
    };
    a->on_finished = [this](BaseAgent&) { on_agent_end_(); };
    BaseAgent* raw = a.get();
    agents_.push_back(std::move(a));
    raw->start();
  }

  std::string role_;
  int count_;
  boost::asio::io_context& io_;
  std::shared_ptr<TeamContext> ctx_;
  std::shared_ptr<spdlog::logger> log_;
  int& next_request_id_;
  std::vector<std::unique_ptr<BaseAgent>>& agents_;
  std::function<void()> on_agent_end_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

LauncherReport run_launcher_report(const std::vector<std::string>& args) {
  LauncherReport report;
  CLI::App app{
      "rcrs-fire-agent: the rcrs-spatap fire-brigade team (brigades and fire stations) for an RCRS kernel"};
  app.name("rcrs-fire-agent");
  app.set_help_flag("--help", "Print this help and exit");
  std::string host, mode, planner_name, config_file = "config/agent.cfg", log_level = "info", decision_log;
  int port = 0, brigades = -1, stations = -1, start_time = -1;
  std::vector<std::string> sets;
  bool list_planners = false, print_config = false;
  app.add_option("-h,--host", host, "Kernel host (kernel.host)");
  app.add_option("-p,--port", port, "Kernel port (kernel.port)")->check(CLI::Range(1, 65535));
  app.add_option("--fire-brigades", brigades, "Fire brigades to connect; -1: until the kernel has no more")
      ->check(CLI::Range(-1, 100000));
  app.add_option("--fire-stations", stations, "Fire stations to connect; -1: until the kernel has no more")
      ->check(CLI::Range(-1, 100000));
  app.add_option("--mode", mode, "centre | decentralised (team.mode)")
      ->check(CLI::IsMember({"centre", "decentralised"}));
  app.add_option("--planner", planner_name, "Planner name (team.planner); see --list-planners");
  app.add_option("--start-time", start_time, "Brigades stay idle before this step (team.start-time)")
      ->check(CLI::Range(0, 100000));
  app.add_option("-c,--config", config_file, "Config file (key: value)");
  app.add_option("--set", sets, "Override a config key: --set key=value (repeatable)");
  app.add_option("--log-level", log_level, "trace | debug | info | warn | error | off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  app.add_option("--decision-log", decision_log,
                 "Write the per-cycle decision log (JSON lines) to this file");
  app.add_flag("--list-planners", list_planners, "List the registered planners and exit");
  app.add_flag("--print-config", print_config, "Print the default config file (all keys) and exit");
  app.footer(ConfigTable::help_text());

  std::vector<std::string> rev(args.rbegin(), args.rend() - (args.empty() ? 0 : 1));
  try {
    app.parse(rev);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    report.exit_code = rc == 0 ? kExitNormal : kExitBadUsage;
    return report;
  }
  if (list_planners) {
    for (const auto& n : planner::PlannerRegistry::builtin().names()) {
      std::cout << n << "  " << planner::PlannerRegistry::builtin().description(n) << "\n";
    }
    return report;
  }
  if (print_config) {
    std::cout << ConfigTable::render_default_file();
    return report;
  }

  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto log = std::make_shared<spdlog::logger>("team", sink);
  log->set_pattern("%H:%M:%S.%e %^%l%$ %v");
  log->set_level(spdlog::level::from_str(log_level));

  auto ctx = std::make_shared<TeamContext>();
  try {
    ConfigTable table;
    const bool explicit_config = std::find(args.begin(), args.end(), "-c") != args.end() ||
                                 std::find(args.begin(), args.end(), "--config") != args.end() ||
                                 std::any_of(args.begin(), args.end(), [](const std::string& a) {
                                   return a.rfind("--config=", 0) == 0;
                                 });
    if (std::filesystem::exists(config_file) || explicit_config) {
      table.load_file(config_file);
    } else {
      log->info("launcher: no {} here; using the built-in defaults", config_file);
    }
    for (const auto& s : sets) table.apply_override(s);
    if (!host.empty()) table.set("kernel.host", host, "--host");
    if (port != 0) table.set("kernel.port", std::to_string(port), "--port");
    if (!mode.empty()) table.set("team.mode", mode, "--mode");
    if (!planner_name.empty()) table.set("team.planner", planner_name, "--planner");
    if (start_time >= 0) table.set("team.start-time", std::to_string(start_time), "--start-time");
    ctx->settings = table.settings();
    if (!planner::PlannerRegistry::builtin().contains(ctx->settings.planner)) {
      std::string names;
      for (const auto& n : planner::PlannerRegistry::builtin().names()) names += " " + n;
      throw ConfigFileError("key 'team.planner': unknown planner '" + ctx->settings.planner +
                            "' (known:" + names + ")");
    }
    if (!decision_log.empty()) ctx->decisions = std::make_shared<DecisionLog>(decision_log);
  } catch (const std::exception& e) {
    log->error("launcher: {}", e.what());
    report.exit_code = kExitBadUsage;
    return report;
  }
  const AgentSettings& s = ctx->settings;
  if (brigades == 0 && stations == 0) {
    log->error("launcher: nothing to connect (--fire-brigades 0 --fire-stations 0)");
    report.exit_code = kExitBadUsage;
    return report;
  }
  if (s.mode == "centre" && stations == 0) {
    log->warn(
        "launcher: centre mode without a station in this process: brigades plan for themselves until a "
        "station speaks");
  }
  // The planning budget of a cycle, split over the agents of this process that plan in it.
  const int planners =
      s.mode == "centre" && stations != 0 ? std::max(1, stations) + 1 : std::max(1, brigades);
  ctx->planning_agents = planners;
  ctx->budget.configure(s.think_share * s.think_time_ms, planners);
  log->info("launcher: kernel {}:{}, mode {}, planner {}, brigades {}, stations {}", s.host, s.port, s.mode,
            s.planner, brigades, stations);

  boost::asio::io_context io;
  std::vector<std::unique_ptr<BaseAgent>> agents;
  int next_request_id = 1;
  bool all_ended = false;
  boost::asio::steady_timer watchdog(io);
  std::size_t ended = 0;
  auto on_end = [&] {
    ++ended;
    bool all = true;
    for (const auto& a : agents) all = all && a->finished();
    if (all) {
      all_ended = true;
      watchdog.cancel();
    }
  };
  AgentChain fb("brigade", brigades, io, ctx, log, next_request_id, agents, on_end);
  AgentChain fs("station", stations, io, ctx, log, next_request_id, agents, on_end);

  // The no-sense watchdog: once a second, every connected agent checks how long its kernel has been silent.
  std::function<void()> arm_watchdog = [&] {
    watchdog.expires_after(std::chrono::seconds(1));
    watchdog.async_wait([&](const boost::system::error_code& ec) {
      if (ec || all_ended) return;
      const auto now = std::chrono::steady_clock::now();
      for (auto& a : agents) a->check_sense_wait(now);
      arm_watchdog();
    });
  };
  arm_watchdog();

  // SIGINT/SIGTERM are taken on their own thread (blocked on this one), so a stop is honoured whatever the
  // agents' thread is doing: the agents are stopped on their thread, and if it is still busy 800 ms later the
  // process ends at once (a second signal ends it at once too).
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  sigset_t old_mask;
  pthread_sigmask(SIG_BLOCK, &stop_signals, &old_mask);
  std::atomic<bool> run_done{false};
  std::atomic<int> signalled{0};
  std::thread signal_thread([&] {
    const timespec poll{0, 50'000'000};
    while (!run_done.load()) {
      const int sig = sigtimedwait(&stop_signals, nullptr, &poll);
      if (sig <= 0) continue;
      if (signalled.exchange(sig) != 0) {
        log->error("launcher: second signal {}: exiting now", sig);
        log->flush();
        std::_Exit(kExitAgentFailed);
      }
      log->warn("launcher: signal {}: stopping every agent", sig);
      boost::asio::post(io, [&agents, sig] {
        for (auto& a : agents) a->stop("stopped by signal " + std::to_string(sig));
      });
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(800);
      while (!run_done.load() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (!run_done.load()) {
        log->error("launcher: signal {}: the agents are still busy after 800 ms; exiting now", sig);
        log->flush();
        std::_Exit(kExitAgentFailed);
      }
    }
  });
  if (stations != 0) fs.start();
  if (brigades != 0) fb.start();
  // The think budget uses the kernel's think-time once known (the first agent to connect tells it).
  io.run();
  run_done = true;
  signal_thread.join();
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);

  // ---- summary ----
  bool ok = signalled.load() == 0;
  int connected_brigades = 0;
  for (const auto& a : agents) {
    const AgentExit& e = a->exit();
    report.exits.push_back(e);
    report.roles.push_back(a->role());
    report.ids.push_back(a->id());
    const bool counting = a->role() == "station" ? fs.counting_up() : fb.counting_up();
    const bool normal = e.end == AgentEnd::kShutdown || (e.end == AgentEnd::kNoMoreAgents && counting);
    if (!normal) ok = false;
    if (a->role() == "brigade" && a->id() != 0) ++connected_brigades;
  }
  if (brigades != 0 && connected_brigades == 0) {
    log->error("launcher: no fire brigade could connect");
    ok = false;
  }
  std::vector<double> think;
  for (const auto& [t, ms] : ctx->think_ms_per_cycle) think.push_back(ms);
  report.cycles = static_cast<int>(think.size());
  report.think_median_ms = median(think);
  report.think_max_ms = think.empty() ? 0 : *std::max_element(think.begin(), think.end());
  // VmHWM is this process's own peak; getrusage's ru_maxrss keeps the maximum of whatever ran before exec
  // (e.g. a big test process that started the launcher).
  report.peak_rss_kb = -1;
  {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("VmHWM:", 0) == 0) report.peak_rss_kb = std::stol(line.substr(6));
    }
  }
  if (report.peak_rss_kb < 0) {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    report.peak_rss_kb = ru.ru_maxrss;
  }
  int shutdowns = 0;
  for (const auto& e : report.exits) shutdowns += e.end == AgentEnd::kShutdown;
  log->info(
      "launcher: {} agents, {} ended with Shutdown; team think time per cycle: median {:.1f} ms, max {:.1f} "
      "ms over "
      "{} cycles; peak memory {:.1f} MB",
      agents.size(), shutdowns, report.think_median_ms, report.think_max_ms, report.cycles,
      static_cast<double>(report.peak_rss_kb) / 1024.0);
  report.exit_code = ok ? kExitNormal : kExitAgentFailed;
  if (!ok) log->error("launcher: the run did not end normally (exit code {})", report.exit_code);
  return report;
}

int run_launcher(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  return run_launcher_report(args).exit_code;
}

}  // namespace rcrs::agent
