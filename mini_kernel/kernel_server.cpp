#include "mini_kernel/kernel_server.h"

#include <time.h>

#include <algorithm>
#include <array>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "rcrs_protocol/kernel_session.h"
#include "rcrs_protocol/logging.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
namespace asio = boost::asio;

namespace {

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

bool is_action(const Message& m) {
  const std::int32_t urn = std::visit([](const auto& c) { return std::decay_t<decltype(c)>::kUrn; }, m);
  return urn == urn::cmd::kRest || urn == urn::cmd::kMove || urn == urn::cmd::kLoad ||
         urn == urn::cmd::kUnload || urn == urn::cmd::kRescue || urn == urn::cmd::kClear ||
         urn == urn::cmd::kClearArea || urn == urn::cmd::kExtinguish;
}

std::int32_t time_of_command(const Message& m) {
  return std::visit(
      [](const auto& c) -> std::int32_t {
        if constexpr (requires { c.time; }) {
          return c.time;
        } else {
          return -1;
        }
      },
      m);
}

}  // namespace

bool is_loopback_address(const std::string& address) {
  if (address == "localhost") return true;
  boost::system::error_code ec;
  auto a = asio::ip::make_address(address, ec);
  return !ec && a.is_loopback();
}

std::string RunSummary::to_json(const RejectCounters& counters) const {
  nlohmann::json j;
  j["steps_run"] = steps_run;
  j["final_score"] = final_score;
  j["scores"] = scores;
  j["agents_acknowledged"] = agents_acknowledged;
  j["connect_errors"] = connect_errors;
  j["dropped"] = nlohmann::json::array();
  for (const auto& d : dropped)
    j["dropped"].push_back({{"agent", d.agent}, {"time", d.time}, {"reason", d.reason}, {"remote", d.remote}});
  j["rejected"] = nlohmann::json::object();
  for (const auto& [k, v] : counters.by_reason()) j["rejected"][k] = v;
  j["rejected_by_agent"] = nlohmann::json::object();
  for (const auto& [agent, m] : counters.by_agent()) {
    auto& o = j["rejected_by_agent"][std::to_string(agent)];
    for (const auto& [k, v] : m) o[k] = v;
  }
  j["timing"] = {{"cpu_ms_per_step_mean", timing.cpu_ms_mean},
                 {"cpu_ms_per_step_max", timing.cpu_ms_max},
                 {"wall_ms_per_step_mean", timing.wall_ms_mean},
                 {"connect_cpu_ms", timing.connect_cpu_ms}};
  return j.dump(2);
}

namespace {

/// Writes the game for rcrs-replay (format in kernel_server.h).
class GameRecorder {
 public:
  GameRecorder(const std::filesystem::path& file, const std::filesystem::path& map_dir, const EntityTable& world,
               int steps)
      : out_(file, std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write the game record " + file.string());
    nlohmann::json h;
    h["format"] = "rcrs-mini-kernel-record";
    h["version"] = 1;
    h["map"] = map_dir.string();
    h["steps"] = steps;
    h["types"] = nlohmann::json::array();
    const std::vector<EntityId> ids = sorted_ids(world);
    for (EntityId id : ids) {
      const Entity& e = *world.find(id);
      if (urn::is_area_type(e.urn()) && e.urn() != urn::entity::kBuilding && e.urn() != urn::entity::kRoad)
        h["types"].push_back({id, e.urn()});
    }
    h["buildings"] = changed_buildings(world, ids);
    h["humans"] = changed_humans(world, ids);
    out_ << h.dump() << '\n';
    out_.flush();
  }

  /// One line for step `t`: what changed, the extinguish commands received, the score.
  void step(int t, double score, const EntityTable& world, const std::vector<KernelCommand>& commands) {
    const std::vector<EntityId> ids = sorted_ids(world);
    nlohmann::json j;
    j["t"] = t;
    j["score"] = score;
    j["buildings"] = changed_buildings(world, ids);
    j["humans"] = changed_humans(world, ids);
    j["actions"] = nlohmann::json::array();
    for (const KernelCommand& c : commands)
      if (const auto* x = std::get_if<AKExtinguish>(&c.command))
        j["actions"].push_back({c.from, "extinguish", x->target, x->water});
    out_ << j.dump() << '\n';
    out_.flush();
  }

  /// The end line.
  void end(int steps) {
    out_ << nlohmann::json{{"end", true}, {"steps", steps}}.dump() << '\n';
    out_.flush();
  }

 private:
  static std::vector<EntityId> sorted_ids(const EntityTable& world) {
    std::vector<EntityId> ids;
    ids.reserve(world.size());
    for (const auto& [id, e] : world.entities()) ids.push_back(id);
    std::sort(ids.begin(), ids.end());
    return ids;
  }
  nlohmann::json changed_buildings(const EntityTable& world, const std::vector<EntityId>& ids) {
    return changed(world, ids, urn::is_building_type, buildings_, [](const Entity& e) {
      return std::array<int, 2>{e.fieryness().value_or(0), e.get_int(urn::prop::kTemperature).value_or(0)};
    }, [](EntityId id, const std::array<int, 2>& s) { return nlohmann::json{id, s[0], s[1]}; });
  }
  nlohmann::json changed_humans(const EntityTable& world, const std::vector<EntityId>& ids) {
    return changed(world, ids, urn::is_human_type, humans_, [](const Entity& e) {
      return std::array<int, 7>{e.id(),
                                e.urn(),
                                e.position().value_or(0),
                                e.x().value_or(0),
                                e.y().value_or(0),
                                e.water().value_or(-1),
                                e.get_int(urn::prop::kHp).value_or(-1)};
    }, [](EntityId, const std::array<int, 7>& s) { return nlohmann::json(s); });
  }
  /// The entities of `ids` of a kind (`of_kind`) whose state (`state_of`) differs from the one in `last` (or
  /// that are new there), as JSON rows (`row`); `last` is updated.
  template <std::size_t N, typename StateOf, typename Row>
  static nlohmann::json changed(const EntityTable& world, const std::vector<EntityId>& ids,
                                bool (*of_kind)(std::int32_t),
                                std::unordered_map<EntityId, std::array<int, N>>& last, StateOf state_of,
                                Row row) {
    nlohmann::json list = nlohmann::json::array();
    for (EntityId id : ids) {
      const Entity& e = *world.find(id);
      if (!of_kind(e.urn())) continue;
      const std::array<int, N> s = state_of(e);
      auto [it, fresh] = last.try_emplace(id, s);
      if (!fresh && it->second == s) continue;
      it->second = s;
      list.push_back(row(id, s));
    }
    return list;
  }

  std::ofstream out_;
  std::unordered_map<EntityId, std::array<int, 2>> buildings_;
  std::unordered_map<EntityId, std::array<int, 7>> humans_;
};

}  // namespace

struct KernelServer::Impl {
  struct Conn {
    std::shared_ptr<KernelSession> session;
    EntityId agent = 0;
    bool running = false;
    bool closed = false;
  };

  Impl(KernelEngine& e, ServerOptions o, std::shared_ptr<spdlog::logger> l)
      : engine(e),
        opt(std::move(o)),
        log(or_null_logger(std::move(l))),
        connect_timer(io),
        think_timer(io),
        grace_timer(io),
        exit_timer(io) {
    if (!opt.allow_remote && !is_loopback_address(opt.bind)) {
      throw std::runtime_error("--bind " + opt.bind +
                               " is not a loopback address (use --allow-remote to allow it)");
    }
    KernelListener::Options lo;
    lo.address = opt.bind == "localhost" ? "127.0.0.1" : opt.bind;
    lo.port = static_cast<std::uint16_t>(opt.port);
    lo.session.logger = log;
    // The mini kernel drops an agent that sends an unknown message, and filters foreign AgentIDs itself so
    // that the engine counts them (KernelSession would drop them silently).
    lo.session.reject_unknown_messages = true;
    lo.session.keep_foreign_commands = true;
    // Several agents may share a connection, as with the real kernel (launcher.agents-per-connection).
    lo.session.several_agents = true;
    // Hostile or broken clients: a silent or unacknowledging connection loses its slot after the connect time;
    // the number of open connections is capped.
    lo.session.handshake_timeout = std::chrono::milliseconds(std::max(0, opt.connect_time_ms));
    lo.max_sessions = opt.max_connections > 0 ? static_cast<std::size_t>(opt.max_connections)
                                              : 2 * engine.agents().size() + 16;
    try {
      listener = KernelListener::create(io, std::move(lo));
    } catch (const std::exception& ex) {
      throw std::runtime_error("cannot listen on " + opt.bind + ":" + std::to_string(opt.port) + ": " +
                               ex.what());
    }
  }

  void on_session(std::shared_ptr<KernelSession> s) {
    // Connections that closed without ever running are forgotten (junk must not grow this list).
    std::erase_if(conns, [](const std::shared_ptr<Conn>& c) { return c->closed && !c->running; });
    auto c = std::make_shared<Conn>();
    c->session = s;
    conns.push_back(c);
    KernelSession::Handlers h;
    Conn* cp = c.get();
    h.on_connect = [this, cp](KernelSession& ss, const AKConnect& req) {
      if (finished) {
        ss.reject("Kernel is shutting down");
        return;
      }
      auto id = engine.claim(req.requested_entity_types);
      if (!id) {
        ++summary.connect_errors;
        log->info("connect '{}' (request {}) from {}: No more agents", req.name, req.request_id, ss.remote());
        ss.reject("No more agents");
        return;
      }
      const double c0 = thread_cpu_ms();
      KAConnectOK ok = engine.connect_ok(*id, req.request_id);
      cp->agent = *id;
      ss.accept(ok.agent_id, std::move(ok.entities), std::move(ok.config));
      summary.timing.connect_cpu_ms += thread_cpu_ms() - c0;
      log->info("agent {}: connected as '{}' ({})", *id, req.name, ss.remote());
    };
    h.on_acknowledge = [this, cp](KernelSession&) {
      cp->running = true;
      ++summary.agents_acknowledged;
      log->info("agent {}: acknowledged{}", cp->agent, started ? " (joins at the next step)" : "");
      maybe_start();
    };
    h.on_command = [this, cp](KernelSession&, const ReceivedCommand& rc) {
      if (!opt.fast || !step_open || !cp->running) return;
      if (is_action(rc.command) && time_of_command(rc.command) == engine.time()) {
        acted.insert(cp->agent);
        if (all_acted()) end_step_after_grace();
      }
    };
    h.on_error = [this, cp](KernelSession& ss, boost::system::error_code, const std::string& reason) {
      if (cp->agent != 0) {
        log->warn("agent {}: dropped at t={}: {}", cp->agent, engine.time(), reason);
      } else {  // never connected: not an agent
        log->warn("connection {} from {}: closed at t={}: {}", ss.number(), ss.remote(), engine.time(), reason);
      }
      engine.counters().add(reason::kDroppedAgent, cp->agent);
      summary.dropped.push_back({cp->agent, engine.time(), reason, ss.remote()});
    };
    h.on_close = [this, cp](KernelSession&) {
      cp->closed = true;
      if (!cp->running && cp->agent != 0) {
        engine.release(cp->agent);  // never acknowledged: the entity is free again
        cp->agent = 0;
      }
      if (opt.fast && step_open && all_acted()) end_step_after_grace();
      if (finished) maybe_exit();
    };
    s->set_handlers(std::move(h));
  }

  bool all_acknowledged() const {
    int running = 0;
    for (const auto& c : conns) running += (c->running && !c->closed) ? 1 : 0;
    return running >= static_cast<int>(engine.agents().size());
  }

  bool all_acted() const {
    for (const auto& c : conns) {
      if (c->running && !c->closed && !acted.count(c->agent)) return false;
    }
    return true;
  }

  void maybe_start() {
    if (!started && all_acknowledged()) start_run();
  }

  void start_run() {
    if (started) return;
    started = true;
    connect_timer.cancel();
    log->info("run starts: {} agent(s) acknowledged of {}", summary.agents_acknowledged,
              engine.agents().size());
    asio::post(io, [this] { begin_step(); });
  }

  void begin_step() {
    if (engine.time() >= opt.steps) {
      finish();
      return;
    }
    step_cpu0 = thread_cpu_ms();
    step_wall0 = std::chrono::steady_clock::now();
    engine.begin_step();
    acted.clear();
    step_open = true;
    ++generation;
    std::vector<Conn*> order;
    for (auto& c : conns) {
      if (c->running && !c->closed) order.push_back(c.get());
    }
    std::sort(order.begin(), order.end(), [](const Conn* a, const Conn* b) { return a->agent < b->agent; });
    for (Conn* c : order) c->session->send_sense(engine.sense(c->agent));
    const std::uint64_t gen = generation;
    think_timer.expires_after(std::chrono::milliseconds(opt.think_time_ms));
    think_timer.async_wait([this, gen](boost::system::error_code ec) {
      if (!ec && gen == generation) end_step();
    });
    if (opt.fast && all_acted()) post_end_step();
  }

  /// Fast mode: every agent has acted; Speak/Subscribe sent right after an action may still be in flight, so
  /// the step ends after a short grace period (ServerOptions::fast_grace_ms).
  void end_step_after_grace() {
    const std::uint64_t gen = generation;
    grace_timer.expires_after(std::chrono::milliseconds(opt.fast_grace_ms));
    grace_timer.async_wait([this, gen](boost::system::error_code ec) {
      if (!ec && gen == generation) end_step();
    });
  }

  void post_end_step() {
    const std::uint64_t gen = generation;
    asio::post(io, [this, gen] {
      if (gen == generation) end_step();
    });
  }

  void end_step() {
    if (!step_open) return;
    step_open = false;
    ++generation;
    think_timer.cancel();
    struct Item {
      std::uint64_t seq;
      EntityId from;
      Message cmd;
    };
    std::vector<Item> items;
    for (auto& c : conns) {
      if (!c->running) continue;
      for (auto& rc : c->session->take_commands()) items.push_back({rc.seq, c->agent, std::move(rc.command)});
    }
    std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.seq < b.seq; });
    std::vector<KernelCommand> cmds;
    cmds.reserve(items.size());
    for (auto& it : items) cmds.push_back({it.from, std::move(it.cmd)});
    StepReport r = engine.end_step(cmds);
    if (recorder) recorder->step(r.time, r.score, engine.world(), cmds);
    const double cpu = thread_cpu_ms() - step_cpu0;
    const double wall =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - step_wall0).count();
    cpu_per_step.push_back(cpu);
    wall_per_step.push_back(wall);
    if (csv) {
      csv << r.time << ',' << r.score << ',' << r.burning << ',' << r.commands << ',' << r.accepted_actions
          << ',' << r.extinguishes_accepted << ',' << r.moves << ',' << cpu << '\n';
    }
    log->debug("t={} score {:.6f} burning {} commands {} cpu {:.2f} ms", r.time, r.score, r.burning,
               r.commands, cpu);
    asio::post(io, [this] { begin_step(); });
  }

  void finish() {
    if (finished) return;
    finished = true;
    listener->close();
    for (auto& c : conns) {
      if (!c->closed) c->session->shutdown();
    }
    exit_timer.expires_after(std::chrono::seconds(3));
    exit_timer.async_wait([this](boost::system::error_code ec) {
      if (!ec) {
        for (auto& c : conns) {
          if (!c->closed) c->session->close();
        }
        io.stop();
      }
    });
    maybe_exit();
  }

  void maybe_exit() {
    for (auto& c : conns) {
      if (!c->closed) return;
    }
    exit_timer.cancel();
    io.stop();
  }

  RunSummary run() {
    if (!opt.record.empty())
      recorder = std::make_unique<GameRecorder>(opt.record, opt.record_map, engine.world(), opt.steps);
    if (opt.score_csv.empty() == false) {
      csv.open(opt.score_csv);
      if (!csv) throw std::runtime_error("cannot write score CSV " + opt.score_csv.string());
      csv << "time,score,burning,commands,accepted_actions,extinguishes_accepted,moves,kernel_cpu_ms\n";
    }
    listener->start([this](std::shared_ptr<KernelSession> s) { on_session(std::move(s)); });
    log->info("listening on {}:{} for {} agent(s), {} steps, think {} ms{}", opt.bind, listener->port(),
              engine.agents().size(), opt.steps, opt.think_time_ms, opt.fast ? ", fast" : "");
    connect_timer.expires_after(std::chrono::milliseconds(opt.connect_time_ms));
    connect_timer.async_wait([this](boost::system::error_code ec) {
      if (!ec && !started) {
        log->info("connect time passed: starting with {} of {} agent(s)", summary.agents_acknowledged,
                  engine.agents().size());
        start_run();
      }
    });
    if (engine.agents().empty()) start_run();
    io.run();
    for (auto& c : conns) {
      if (!c->closed) c->session->close();
    }
    io.restart();
    io.poll();
    summary.steps_run = engine.time();
    if (recorder) recorder->end(engine.time());
    summary.scores = engine.scores();
    summary.final_score = engine.scores().empty() ? engine.score() : engine.scores().back();
    summary.rejected.clear();
    for (const auto& [k, v] : engine.counters().by_reason()) summary.rejected[k] = v;
    if (!cpu_per_step.empty()) {
      double s = 0, w = 0, mx = 0;
      for (double v : cpu_per_step) {
        s += v;
        mx = std::max(mx, v);
      }
      for (double v : wall_per_step) w += v;
      summary.timing.cpu_ms_mean = s / cpu_per_step.size();
      summary.timing.cpu_ms_max = mx;
      summary.timing.wall_ms_mean = w / wall_per_step.size();
    }
    if (!opt.summary.empty()) {
      std::ofstream out(opt.summary);
      if (!out) throw std::runtime_error("cannot write summary " + opt.summary.string());
      out << summary.to_json(engine.counters()) << '\n';
    }
    return summary;
  }

  KernelEngine& engine;
  ServerOptions opt;
  std::shared_ptr<spdlog::logger> log;
  asio::io_context io;
  std::shared_ptr<KernelListener> listener;
  std::vector<std::shared_ptr<Conn>> conns;
  asio::steady_timer connect_timer;
  asio::steady_timer think_timer;
  asio::steady_timer grace_timer;
  asio::steady_timer exit_timer;
  bool started = false;
  bool step_open = false;
  bool finished = false;
  std::uint64_t generation = 0;
  std::set<EntityId> acted;
  RunSummary summary;
  std::ofstream csv;
  std::unique_ptr<GameRecorder> recorder;
  double step_cpu0 = 0;
  std::chrono::steady_clock::time_point step_wall0;
  std::vector<double> cpu_per_step;
  std::vector<double> wall_per_step;
};

KernelServer::KernelServer(KernelEngine& engine, ServerOptions options,
                           std::shared_ptr<spdlog::logger> logger)
    : impl_(std::make_unique<Impl>(engine, std::move(options), std::move(logger))) {}

KernelServer::~KernelServer() = default;

std::uint16_t KernelServer::port() const {
  return impl_->listener->port();
}

RunSummary KernelServer::run() {
  return impl_->run();
}

}  // namespace rcrs::kernel
