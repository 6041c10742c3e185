#include "agent/launcher.h"

#include <pthread.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "agent/fire_brigade_agent.h"
#include "agent/fire_station_agent.h"
#include "planner/registry.h"
#include "rcrs_protocol/connection.h"
#include "rcrs_protocol/shared_connection.h"

namespace rcrs::agent {

namespace {

/// The process's links to the kernel: a connection per agent (launcher.agents-per-connection 1), agents
/// sharing connections of that many, or (0) spread over one shared connection per thread the agents run on
/// (one with one thread). Used under the launcher's agents mutex.
class LinkPool {
 public:
  LinkPool(boost::asio::io_context& io, const AgentSettings& settings, int threads,
           std::shared_ptr<spdlog::logger> log)
      : io_(io),
        settings_(settings),
        log_(std::move(log)),
        round_(static_cast<std::size_t>(std::max(1, threads))) {}

  /// A link for a new agent labelled `label`.
  std::shared_ptr<KernelLink> link_for(const std::string& label) {
    const int per = settings_.agents_per_connection;
    if (per == 1) {
      ++connections_;
      return Connection::create(io_, options(label));
    }
    std::shared_ptr<SharedConnection>* slot = nullptr;
    if (per == 0) {
      // Round robin over one connection per thread, so that every thread has a strand of agents to run.
      slot = &round_[next_++ % round_.size()];
    } else {
      slot = &current_;
    }
    if (!*slot || (*slot)->closed() || (per > 0 && (*slot)->links() >= static_cast<std::size_t>(per))) {
      SharedConnection::Options o;
      o.connection = options("agents #" + std::to_string(shared_.size() + 1));
      *slot = SharedConnection::create(io_, std::move(o));
      shared_.push_back(*slot);
      ++connections_;
    }
    return (*slot)->add_link(label);
  }

  /// Connections opened.
  int connections() const { return connections_; }

  /// The shared connections' counters, summed (after the run).
  SharedConnection::Stats shared_stats() const {
    SharedConnection::Stats sum;
    for (const auto& c : shared_) {
      const auto& s = c->stats();
      sum.writes += s.writes;
      sum.frames += s.frames;
      sum.timed_out += s.timed_out;
      sum.unroutable += s.unroutable;
      sum.undecodable += s.undecodable;
    }
    return sum;
  }

 private:
  Connection::Options options(const std::string& label) const {
    Connection::Options o;
    o.host = settings_.host;
    o.port = static_cast<std::uint16_t>(settings_.port);
    o.logger = log_;
    o.label = label;
    return o;
  }

  boost::asio::io_context& io_;
  const AgentSettings& settings_;
  std::shared_ptr<spdlog::logger> log_;
  std::shared_ptr<SharedConnection> current_;             // agents-per-connection > 1
  std::vector<std::shared_ptr<SharedConnection>> round_;  // agents-per-connection 0: one per thread
  std::size_t next_ = 0;
  std::vector<std::shared_ptr<SharedConnection>> shared_;  // every shared connection opened
  int connections_ = 0;
};

/// Starts agents of one kind: `count` at once, or (count < 0) one after the other until "No more agents".
class AgentChain {
 public:
  AgentChain(std::string role, int count, LinkPool& links, std::shared_ptr<TeamContext> ctx,
             std::shared_ptr<spdlog::logger> log, int& next_request_id,
             std::vector<std::unique_ptr<BaseAgent>>& agents, std::mutex& agents_mutex,
             std::function<void()> on_agent_end)
      : role_(std::move(role)),
        count_(count),
        links_(links),
        ctx_(std::move(ctx)),
        log_(std::move(log)),
        next_request_id_(next_request_id),
        agents_(agents),
        agents_mutex_(agents_mutex),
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
    // Called from the agent thread of the agent that just connected (a chain) or before the threads run.
    std::unique_lock lock(agents_mutex_);
    const int request_id = next_request_id_++;
    auto link = links_.link_for(role_ + " #" + std::to_string(request_id));
    std::unique_ptr<BaseAgent> a;
    if (role_ == "station") {
      a = std::make_unique<FireStationAgent>(link, ctx_, log_, request_id);
    } else {
      a = std::make_unique<FireBrigadeAgent>(link, ctx_, log_, request_id);
    }
    const bool chain = count_ < 0;
    a->on_connected = [this, chain, weak = std::weak_ptr<KernelLink>(link)](BaseAgent& agent) {
      if (auto c = std::dynamic_pointer_cast<Connection>(weak.lock())) {
        c->set_label((agent.role() == "station" ? "fs " : "fb ") + std::to_string(agent.id()));
      }
      if (chain) launch_one();
    };
    a->on_finished = [this](BaseAgent&) { on_agent_end_(); };
    BaseAgent* raw = a.get();
    agents_.push_back(std::move(a));
    lock.unlock();
    // The new agent's connection is on its own strand: start it there (its handlers run only there).
    link->run_in_context([raw] { raw->start(); });
  }

  std::string role_;
  int count_;
  LinkPool& links_;
  std::shared_ptr<TeamContext> ctx_;
  std::shared_ptr<spdlog::logger> log_;
  int& next_request_id_;
  std::vector<std::unique_ptr<BaseAgent>>& agents_;
  std::mutex& agents_mutex_;
  std::function<void()> on_agent_end_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The 99th percentile, nearest rank (of 100 cycles: the second largest).
double p99(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size())));
  return v[std::max<std::size_t>(rank, 1) - 1];
}

/// The threads to run the agents on: launcher.threads, or (0) the machine's hardware threads, at most 4.
int agent_threads(int setting) {
  if (setting > 0) return setting;
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw == 0 ? 1u : hw, 1u, 4u));
}

/// Defaults < the config file < --set (in order) < flags, into `settings`; false (the error logged, naming
/// the key and the value) when a value is bad or the planner unknown.
bool read_settings(const std::string& config_file, bool file_given, const std::vector<std::string>& sets,
                   const std::vector<std::pair<const ConfigKey*, CLI::Option*>>& flags,
                   std::map<std::string, std::string>& flag_values, AgentSettings& settings,
                   spdlog::logger& log) {
  try {
    ConfigTable table;
    const bool load = file_given || std::filesystem::exists(config_file);
    if (load) table.load_file(config_file);
    for (const auto& s : sets) table.apply_override(s);
    for (const auto& [key, option] : flags) {
      if (option->count() > 0) table.set(key->name, flag_values[key->name], option->get_name());
    }
    settings = table.settings();
    log.set_level(spdlog::level::from_str(settings.log_level));
    if (!load) log.info("launcher: no {} here; using the built-in defaults", config_file);
    if (!planner::PlannerRegistry::builtin().contains(settings.planner)) {
      std::string names;
      for (const auto& n : planner::PlannerRegistry::builtin().names()) names += " " + n;
      table.config().bad_value("team.planner", "is not a registered planner (known:" + names + ")");
    }
  } catch (const std::exception& e) {
    log.error("launcher: {}", e.what());
    return false;
  }
  return true;
}

}  // namespace

CommandLine read_command_line(const std::vector<std::string>& args, spdlog::logger& log) {
  CommandLine out;
  CLI::App app{
      "rcrs-fire-agent: the rcrs-spatap fire-brigade team (brigades and fire stations) for an RCRS kernel"};
  app.name("rcrs-fire-agent");
  app.set_help_flag("--help", "Print this help and exit");
  // One option per key of the table that has flags; its text is checked by the table, like a file's.
  static constexpr const char* kValueKinds[] = {"INT", "FLOAT", "BOOL", "TEXT"};
  std::map<std::string, std::string> flag_values;
  std::vector<std::pair<const ConfigKey*, CLI::Option*>> flags;
  for (const ConfigKey& k : config_keys()) {
    if (k.flags.empty()) continue;
    CLI::Option* o = app.add_option(k.flags, flag_values[k.name],
                                    k.help + " [" + k.name + ", default '" + k.default_value + "']");
    o->type_name(kValueKinds[static_cast<int>(k.type)]);
    flags.emplace_back(&k, o);
  }
  std::string config_file = "config/agent.cfg";
  std::vector<std::string> sets;
  bool list_planners = false, print_config = false;
  CLI::Option* config_option = app.add_option("-c,--config", config_file, "Config file (key: value)");
  app.add_option("--set", sets, "Override a config key: --set key=value (repeatable)");
  app.add_flag("--list-planners", list_planners, "List the registered planners and exit");
  app.add_flag("--print-config", print_config, "Print the default config file (all keys) and exit");
  app.footer(ConfigTable::help_text());

  std::vector<std::string> rev(args.rbegin(), args.rend() - (args.empty() ? 0 : 1));
  try {
    app.parse(rev);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    out.exit_code = rc == 0 ? kExitNormal : kExitBadUsage;
    return out;
  }
  if (list_planners) {
    for (const auto& n : planner::PlannerRegistry::builtin().names()) {
      std::cout << n << "  " << planner::PlannerRegistry::builtin().description(n) << "\n";
    }
    return out;
  }
  if (print_config) {
    std::cout << ConfigTable::render_default_file();
    return out;
  }
  if (!read_settings(config_file, config_option->count() > 0, sets, flags, flag_values, out.settings, log)) {
    out.exit_code = kExitBadUsage;
    return out;
  }
  out.run = true;
  return out;
}

namespace {

/// The shared context of the process's agents from the settings: the decision log, the planning budget.
/// Null, with the error logged, when the settings cannot run.
std::shared_ptr<TeamContext> make_context(const AgentSettings& settings, spdlog::logger& log) {
  auto ctx = std::make_shared<TeamContext>();
  ctx->settings = settings;
  try {
    if (!settings.decision_log.empty()) ctx->decisions = std::make_shared<DecisionLog>(settings.decision_log);
  } catch (const std::exception& e) {
    log.error("launcher: {}", e.what());
    return nullptr;
  }
  const int brigades = settings.fire_brigades;
  const int stations = settings.fire_stations;
  if (brigades == 0 && stations == 0) {
    log.error("launcher: nothing to connect (--fire-brigades 0 --fire-stations 0)");
    return nullptr;
  }
  const bool centre = settings.mode == "centre";
  if (centre && stations == 0) {
    log.warn(
        "launcher: centre mode without a station in this process: brigades plan for themselves until a "
        "station speaks");
  }
  // The planning budget of a cycle, split over the agents of this process that plan in it: the stations in
  // centre mode, and the brigades too unless they only follow the station.
  const int planners = centre && stations != 0 && !settings.own_plan_first
                           ? std::max(1, stations) + 1
                           : std::max(1, brigades) + std::max(0, stations);
  ctx->planning_agents = planners;
  ctx->budget.configure(settings.think_share * settings.think_time_ms, planners);
  log.info("launcher: kernel {}:{}, mode {}, planner {}, brigades {}, stations {}", settings.host,
           settings.port, settings.mode, settings.planner, brigades, stations);
  return ctx;
}

/// SIGINT/SIGTERM taken on their own thread (blocked on the agents' ones) while it lives, so a stop is
/// honoured whatever the agents' threads are doing: each agent is stopped on its own strand, and if they are
/// still busy 800 ms later the process ends at once (a second signal ends it at once too).
class StopSignals {
 public:
  StopSignals(boost::asio::io_context& io, std::vector<std::unique_ptr<BaseAgent>>& agents,
              std::mutex& agents_mutex, std::shared_ptr<spdlog::logger> log, std::function<void()> before_exit)
      : log_(std::move(log)), before_exit_(std::move(before_exit)) {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGINT);
    sigaddset(&signals_, SIGTERM);
    sigaddset(&signals_, kWake);
    pthread_sigmask(SIG_BLOCK, &signals_, &old_mask_);  // inherited by the agents' threads started later
    thread_ = std::thread([this, &io, &agents, &agents_mutex] { watch(io, agents, agents_mutex); });
  }
  ~StopSignals() {
    run_done();
    thread_.join();
    pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// Marks the agents' run as over (the watcher stops waiting for it).
  void run_done() {
    if (!done_.exchange(true)) pthread_kill(thread_.native_handle(), kWake);
  }
  /// The first stop signal received, 0 for none.
  int signalled() const { return signalled_.load(); }

 private:
  void watch(boost::asio::io_context& io, std::vector<std::unique_ptr<BaseAgent>>& agents,
             std::mutex& agents_mutex) {
    // Waits for a stop signal or the wake-up of run_done() (the timeout is only a safety net: a poll every
    // 50 ms cost 2 % of the team's CPU on Sakae).
    const timespec poll{1, 0};
    while (!done_.load()) {
      const int sig = sigtimedwait(&signals_, nullptr, &poll);
      if (sig <= 0 || sig == kWake) continue;
      if (signalled_.exchange(sig) != 0) exit_now("second signal " + std::to_string(sig));
      log_->warn("launcher: signal {}: stopping every agent", sig);
      boost::asio::post(io, [&agents, &agents_mutex, sig] {
        const std::lock_guard lock(agents_mutex);
        for (auto& a : agents) {
          a->run_in_context([agent = a.get(), sig] { agent->stop("stopped by signal " + std::to_string(sig)); });
        }
      });
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(800);
      while (!done_.load() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (!done_.load()) exit_now("signal " + std::to_string(sig) + ": the agents are still busy after 800 ms");
    }
  }
  [[noreturn]] void exit_now(const std::string& why) {
    log_->error("launcher: {}; exiting now", why);
    log_->flush();
    if (before_exit_) before_exit_();
    std::_Exit(kExitAgentFailed);
  }

  static constexpr int kWake = SIGUSR2;  // run_done()'s wake-up of the watcher, blocked like the stop signals

  std::shared_ptr<spdlog::logger> log_;
  std::function<void()> before_exit_;
  sigset_t signals_{};
  sigset_t old_mask_{};
  std::atomic<bool> done_{false};
  std::atomic<int> signalled_{0};
  std::thread thread_;
};

/// This process's own peak resident set (VmHWM), kB; getrusage's ru_maxrss keeps the maximum of whatever ran
/// before exec (e.g. a big test process that started the launcher), so it is only the fallback.
long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

/// The report of a finished run: each agent's end, the team's think time per cycle, the peak memory; the
/// exit code is normal only when every agent ended normally and a brigade (if asked for) connected.
void summarise(LauncherReport& report, const std::vector<std::unique_ptr<BaseAgent>>& agents,
               const TeamContext& ctx, const LinkPool& links, bool stations_count_up, bool brigades_count_up,
               bool ok, spdlog::logger& log) {
  int connected_brigades = 0;
  for (const auto& a : agents) {
    const AgentExit& e = a->exit();
    report.exits.push_back(e);
    report.roles.push_back(a->role());
    report.ids.push_back(a->id());
    const bool counting = a->role() == "station" ? stations_count_up : brigades_count_up;
    const bool normal = e.end == AgentEnd::kShutdown || (e.end == AgentEnd::kNoMoreAgents && counting);
    if (!normal) ok = false;
    if (a->role() == "brigade" && a->id() != 0) ++connected_brigades;
  }
  if (ctx.settings.fire_brigades != 0 && connected_brigades == 0) {
    log.error("launcher: no fire brigade could connect");
    ok = false;
  }
  std::vector<double> think;
  std::vector<double> handling;
  std::vector<double> cpu;
  for (const auto& [t, times] : ctx.budget.times()) {
    think.push_back(times.busy_ms);
    handling.push_back(times.handling_ms);
    cpu.push_back(times.cpu_ms);
  }
  report.cycles = static_cast<int>(think.size());
  report.think_median_ms = median(think);
  report.think_p99_ms = p99(think);
  report.think_max_ms = think.empty() ? 0 : *std::max_element(think.begin(), think.end());
  report.handling_median_ms = median(handling);
  report.handling_max_ms = handling.empty() ? 0 : *std::max_element(handling.begin(), handling.end());
  report.cpu_median_ms = median(cpu);
  report.peak_rss_kb = peak_rss_kb();
  int shutdowns = 0;
  for (const auto& e : report.exits) shutdowns += e.end == AgentEnd::kShutdown;
  log.info(
      "launcher: {} agents, {} ended with Shutdown; team think time per cycle: median {:.1f} ms, max {:.1f} "
      "ms over {} cycles (p99 {:.1f} ms, wall time with an agent handling, on {} thread{}, the handlings "
      "summed: median {:.1f} ms, max {:.1f} ms; on CPU: median {:.1f} ms); peak memory {:.1f} MB",
      agents.size(), shutdowns, report.think_median_ms, report.think_max_ms, report.cycles,
      report.think_p99_ms, report.threads, report.threads == 1 ? "" : "s", report.handling_median_ms,
      report.handling_max_ms, report.cpu_median_ms, static_cast<double>(report.peak_rss_kb) / 1024.0);
  report.connections = links.connections();
  const SharedConnection::Stats sc = links.shared_stats();
  if (ctx.settings.agents_per_connection == 1) {
    log.info("launcher: {} connection{} to the kernel, one per agent", report.connections,
             report.connections == 1 ? "" : "s");
  } else {
    log.info(
        "launcher: {} agents on {} connection{} to the kernel: {} writes of {} commands ({} after waiting "
        "for the others' actions); {} kernel messages for no agent of theirs, {} undecodable frames skipped",
        agents.size(), report.connections, report.connections == 1 ? "" : "s", sc.writes, sc.frames,
        sc.timed_out, sc.unroutable, sc.undecodable);
  }
  const planner::ModelCacheStats m = ctx.maps.model_stats();
  if (m.hits + m.misses > 0) {
    log.info(
        "launcher: planner model memo: {} hits, {} solved ({:.1f} % hits; {} of them on a kept shape), {} "
        "evicted, {:.1f} MB held",
        m.hits, m.misses, 100.0 * static_cast<double>(m.hits) / static_cast<double>(m.hits + m.misses), m.shape_hits,
        m.evictions, static_cast<double>(m.bytes) / (1024.0 * 1024.0));
  }
  const planner::PlanMemoStats pm = ctx.maps.plan_stats();
  if (pm.hits + pm.misses > 0) {
    log.info("launcher: team plan memo: {} plans served, {} solved ({:.1f} % served), {} evicted",
             pm.hits, pm.misses, 100.0 * static_cast<double>(pm.hits) / static_cast<double>(pm.hits + pm.misses),
             pm.evictions);
  }
  report.exit_code = ok ? kExitNormal : kExitAgentFailed;
  if (!ok) log.error("launcher: the run did not end normally (exit code {})", report.exit_code);
}

}  // namespace

LauncherReport run_launcher_report(const std::vector<std::string>& args) {
  LauncherReport report;
  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto log = std::make_shared<spdlog::logger>("team", sink);
  log->set_pattern("%H:%M:%S.%e %^%l%$ %v");
  const CommandLine command = read_command_line(args, *log);
  if (!command.run) {
    report.exit_code = command.exit_code;
    return report;
  }
  const std::shared_ptr<TeamContext> ctx = make_context(command.settings, *log);
  if (!ctx) {
    report.exit_code = kExitBadUsage;
    return report;
  }
  boost::asio::io_context io;
  std::vector<std::unique_ptr<BaseAgent>> agents;
  std::mutex agents_mutex;  // agents and next_request_id: agents connect, and end, on several threads
  int next_request_id = 1;
  std::atomic<bool> all_ended{false};
  auto watchdog_strand = boost::asio::make_strand(io);
  boost::asio::steady_timer watchdog(watchdog_strand);
  auto on_end = [&] {
    bool all = true;
    {
      const std::lock_guard lock(agents_mutex);
      for (const auto& a : agents) all = all && a->finished();
    }
    if (all && !all_ended.exchange(true)) {
      boost::asio::post(watchdog_strand, [&watchdog] { watchdog.cancel(); });
    }
  };
  const int threads = agent_threads(ctx->settings.threads);
  LinkPool links(io, ctx->settings, threads, log);
  AgentChain fb("brigade", ctx->settings.fire_brigades, links, ctx, log, next_request_id, agents,
                agents_mutex, on_end);
  AgentChain fs("station", ctx->settings.fire_stations, links, ctx, log, next_request_id, agents,
                agents_mutex, on_end);
  // The no-sense watchdog: once a second, every connected agent checks (on its own strand) how long its
  // kernel has been silent.
  std::function<void()> arm_watchdog = [&] {
    watchdog.expires_after(std::chrono::seconds(1));
    watchdog.async_wait([&](const boost::system::error_code& ec) {
      if (ec || all_ended) return;
      const auto now = std::chrono::steady_clock::now();
      {
        const std::lock_guard lock(agents_mutex);
        for (auto& a : agents) a->run_in_context([agent = a.get(), now] { agent->check_sense_wait(now); });
      }
      arm_watchdog();
    });
  };
  boost::asio::post(watchdog_strand, arm_watchdog);
  report.threads = threads;
  int signalled = 0;
  {
    const auto flush_decisions = [ctx] {
      if (ctx->decisions) ctx->decisions->flush();
    };
    StopSignals stop(io, agents, agents_mutex, log, flush_decisions);
    if (ctx->settings.fire_stations != 0) fs.start();
    if (ctx->settings.fire_brigades != 0) fb.start();
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back([&io] { io.run(); });
    io.run();
    for (auto& t : pool) t.join();
    stop.run_done();
    signalled = stop.signalled();
    flush_decisions();
  }
  summarise(report, agents, *ctx, links, fs.counting_up(), fb.counting_up(), signalled == 0, *log);
  return report;
}

int run_launcher(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  return run_launcher_report(args).exit_code;
}

}  // namespace rcrs::agent
