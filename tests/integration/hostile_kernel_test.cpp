// rcrs-fire-agent (a child process) against hostile or broken test kernels (issue 14): a huge
// comms.channels.count, a malformed config value, a stopping signal while the agent is busy with a big KAConnectOK, a kernel that goes
// silent after KAConnectOK, and the agent's peak memory for a big KAConnectOK. The kernel is the protocol
// library's KernelListener on a background thread, on an ephemeral loopback port.
#include <gtest/gtest.h>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <array>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <cstdio>
#include <functional>
#include <mutex>
#include <thread>

#include <spdlog/sinks/ostream_sink.h>
#include <sys/resource.h>

#include <sstream>

#include "agent/base_agent.h"
#include "fire_team_process.h"
#include "rcrs_protocol/kernel_session.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::agent::e2e {
namespace {

using namespace std::chrono_literals;
namespace asio = boost::asio;
namespace u = rcrs::urn;

constexpr EntityId kBrigade = 900000001;

/// A square area polygon (4 edges) around (x, y) with side `s`, with the given neighbour per side.
std::vector<Edge> square(int x, int y, int s, std::array<EntityId, 4> nb) {
  const int h = s / 2;
  return {{x - h, y - h, x + h, y - h, nb[0]},
          {x + h, y - h, x + h, y + h, nb[1]},
          {x + h, y + h, x - h, y + h, nb[2]},
          {x - h, y + h, x - h, y - h, nb[3]}};
}

/// A grid world of `n` × `n` cells of 20 m: even rows are roads (joined left-right and up-down), odd rows are
/// buildings (each joined to the roads above and below), and one fire brigade on the first road.
std::vector<Entity> grid_world(int n) {
  std::vector<Entity> out;
  auto id = [n](int r, int c) -> EntityId { return 1000 + r * n + c; };
  constexpr int kCell = 20000;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const bool road = r % 2 == 0;
      const int x = c * kCell + kCell / 2, y = r * kCell + kCell / 2;
      const EntityId up = r + 1 < n ? id(r + 1, c) : 0, down = r > 0 ? id(r - 1, c) : 0;
      const EntityId left = road && c > 0 ? id(r, c - 1) : 0, right = road && c + 1 < n ? id(r, c + 1) : 0;
      Entity e(id(r, c), road ? u::entity::kRoad : u::entity::kBuilding);
      e.set(u::prop::kX, x);
      e.set(u::prop::kY, y);
      e.set(u::prop::kEdges, square(x, y, kCell, {down, right, up, left}));
      if (!road) {
        e.set(u::prop::kFloors, 2);
        e.set(u::prop::kBuildingCode, 0);
        e.set(u::prop::kBuildingAreaGround, 300);
        e.set(u::prop::kBuildingAreaTotal, 600);
        e.set(u::prop::kFieryness, 0);
        e.set(u::prop::kTemperature, 0);
        e.set(u::prop::kBrokenness, 0);
        e.set(u::prop::kImportance, 1);
        e.set(u::prop::kApexes, std::vector<std::int32_t>{x - 9000, y - 9000, x + 9000, y - 9000, x + 9000,
                                                          y + 9000, x - 9000, y + 9000});
      } else {
        e.set(u::prop::kBlockades, std::vector<EntityId>{});
        e.set(u::prop::kApexes, std::vector<std::int32_t>{x - 10000, y - 10000, x + 10000, y - 10000,
                                                          x + 10000, y + 10000, x - 10000, y + 10000});
      }
      out.push_back(std::move(e));
    }
  }
  Entity fb(kBrigade, u::entity::kFireBrigade);
  fb.set(u::prop::kX, kCell / 2);
  fb.set(u::prop::kY, kCell / 2);
  fb.set(u::prop::kPosition, id(0, 0));
  fb.set(u::prop::kWaterQuantity, 15000);
  fb.set(u::prop::kHp, 10000);
  fb.set(u::prop::kDamage, 0);
  fb.set(u::prop::kBuriedness, 0);
  fb.set(u::prop::kStamina, 10000);
  out.push_back(std::move(fb));
  return out;
}

Config kernel_config(int think_ms) {
  Config c;
  c.load_text("kernel.agents.think-time: " + std::to_string(think_ms) + R"(
kernel.agents.ignoreuntil: 3
comms.channels.count: 2
comms.channels.0.type: voice
comms.channels.1.type: radio
comms.channels.1.bandwidth: 1024
)",
              "KAConnectOK");
  return c;
}

/// A one-agent test kernel: answers the first AKConnect with `entities` and `config`, records when the
/// acknowledgement came, and lets the test run code on its thread.
class TestKernel {
 public:
  TestKernel(std::vector<Entity> entities, Config config)
      : work_(asio::make_work_guard(io_)), entities_(std::move(entities)), config_(std::move(config)) {
    listener_ = KernelListener::create(io_, {});
    listener_->start([this](std::shared_ptr<KernelSession> s) {
      sessions_.push_back(s);
      KernelSession::Handlers h;
      h.on_connect = [this](KernelSession& ss, const AKConnect&) {
        if (offered_) {
          ss.reject("No more agents");
          return;
        }
        offered_ = true;
        ss.accept(kBrigade, std::move(entities_), config_);
        std::lock_guard lock(mu_);
        ok_sent_ = std::chrono::steady_clock::now();
      };
      h.on_acknowledge = [this](KernelSession&) {
        std::lock_guard lock(mu_);
        acked_ = std::chrono::steady_clock::now();
      };
      s->set_handlers(std::move(h));
    });
    thread_ = std::thread([this] { io_.run(); });
  }
  ~TestKernel() {
    asio::post(io_, [this] {
      listener_->close();
      for (auto& s : sessions_) s->close();
      work_.reset();
    });
    thread_.join();
  }
  std::uint16_t port() const { return listener_->port(); }
  /// Waits up to `timeout` for the acknowledgement.
  bool wait_ack(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (acked()) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
  bool acked() {
    std::lock_guard lock(mu_);
    return acked_.has_value();
  }
  bool ok_sent() {
    std::lock_guard lock(mu_);
    return ok_sent_.has_value();
  }
  /// Sends the KASense of step `time` (nothing seen, nothing heard) to every session.
  void sense_all(int time) {
    asio::post(io_, [this, time] {
      for (auto& s : sessions_) {
        KASense k;
        k.agent_id = kBrigade;
        k.time = time;
        s->send_sense(std::move(k));
      }
    });
  }
  /// Closes every session without a Shutdown.
  void close_all() {
    asio::post(io_, [this] {
      for (auto& s : sessions_) s->close();
    });
  }
  /// Sends Shutdown to every session.
  void shutdown_all() {
    asio::post(io_, [this] {
      for (auto& s : sessions_) s->shutdown();
    });
  }

 private:
  asio::io_context io_;
  asio::executor_work_guard<asio::io_context::executor_type> work_;
  std::vector<Entity> entities_;
  Config config_;
  std::shared_ptr<KernelListener> listener_;
  std::vector<std::shared_ptr<KernelSession>> sessions_;
  bool offered_ = false;
  std::mutex mu_;
  std::optional<std::chrono::steady_clock::time_point> ok_sent_, acked_;
  std::thread thread_;
};

std::vector<std::string> agent_args(std::uint16_t port) {
  // RCRS_FIRE_AGENT_UNDER_TEST runs another build of the agent (e.g. an older one, for a before/after figure).
  const char* other = std::getenv("RCRS_FIRE_AGENT_UNDER_TEST");
  return {other ? other : RCRS_FIRE_AGENT_BIN, "-h",           "127.0.0.1", "-p", std::to_string(port), "--fire-brigades", "1",
          "--fire-stations",   "0",            "--mode",    "decentralised", "-c", "/dev/null"};
}

double cpu_ms_self() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 + (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
}

// Defect 2 at the unit level: read_radio_setup over a huge channel count costs nothing, and
// clamp_kernel_config names every key it changes.
TEST(HostileKernelConfig, HugeCountsAreClampedNamingTheKeyAndCostNothing) {
  Config c = kernel_config(1000);
  c.set("comms.channels.count", "2147483647");
  c.set("comms.channels.1.bandwidth", "2000000000");
  c.set("fire.tank.maximum", "-1");
  const double cpu0 = cpu_ms_self();
  const RadioSetup raw = read_radio_setup(c, 0);  // unclamped config: bounded by read_radio_setup itself
  EXPECT_LT(cpu_ms_self() - cpu0, 200.0) << "read_radio_setup loops over the announced channel count";
  EXPECT_EQ(raw.channel, 1);
  EXPECT_EQ(raw.bandwidth, 1 << 20);
  std::ostringstream out;
  auto log = std::make_shared<spdlog::logger>("t", std::make_shared<spdlog::sinks::ostream_sink_mt>(out));
  EXPECT_EQ(clamp_kernel_config(c, *log, "fb 1 c0"), 3);
  EXPECT_EQ(c.get_string("comms.channels.count"), "256");
  EXPECT_EQ(c.get_string("comms.channels.1.bandwidth"), "1048576");
  EXPECT_EQ(c.get_string("fire.tank.maximum"), "0");
  const std::string text = out.str();
  for (const char* key : {"comms.channels.count", "comms.channels.1.bandwidth", "fire.tank.maximum"})
    EXPECT_NE(text.find(std::string("fb 1 c0: kernel config key '") + key + "'"), std::string::npos) << text;
  EXPECT_EQ(clamp_kernel_config(c, *log, "fb 1 c0"), 0) << "clamping is idempotent";
}

TEST(HostileKernel, HugeChannelCountIsClampedAndTheAgentAcknowledges) {
  Config c = kernel_config(1000);
  c.set("comms.channels.count", "2147483647");
  c.set("comms.channels.max.platoon", "-5");
  TestKernel k(grid_world(6), c);
  TempDir dir("channels");
  Child agent(agent_args(k.port()), dir.dir() / "out", dir.dir() / "err");
  ASSERT_TRUE(agent.started());
  EXPECT_TRUE(k.wait_ack(10s)) << "the agent never acknowledged:\n" << agent.err();
  k.shutdown_all();
  const auto rc = agent.wait(10s);
  ASSERT_TRUE(rc) << "the agent did not end after Shutdown";
  EXPECT_EQ(*rc, 0) << agent.err();
  const std::string err = agent.err();
  EXPECT_NE(err.find("kernel config key 'comms.channels.count': 2147483647 is outside [0, 256]; using 256"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("'comms.channels.max.platoon': -5 is outside"), std::string::npos) << err;
}

// A malformed kernel value is not replaced by a default: clamp_kernel_config throws naming the key, the value
// and where it came from, and leaves the config as it was.
TEST(HostileKernelConfig, MalformedValueThrowsNamingKeyAndValue) {
  Config c = kernel_config(1000);
  c.set("fire.tank.maximum", "lots", "KAConnectOK");
  std::ostringstream out;
  auto log = std::make_shared<spdlog::logger>("t", std::make_shared<spdlog::sinks::ostream_sink_mt>(out));
  try {
    clamp_kernel_config(c, *log, "fb 1 c0");
    FAIL() << "a malformed value was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "fire.tank.maximum");
    EXPECT_EQ(std::string(e.what()), "KAConnectOK: config key 'fire.tank.maximum': value 'lots' is not an integer");
  }
  EXPECT_EQ(c.get_string("fire.tank.maximum"), "lots") << "the value is not silently removed";
}

// The agent refuses a KAConnectOK whose think-time is not a number: no acknowledgement, an error naming the
// key and the value, and a non-zero exit (no silent default think-time).
TEST(HostileKernel, MalformedThinkTimeIsRefusedNamingTheKey) {
  Config c = kernel_config(1000);
  c.set("kernel.agents.think-time", "not-a-number");
  TestKernel k(grid_world(6), c);
  TempDir dir("malformed");
  Child agent(agent_args(k.port()), dir.dir() / "out", dir.dir() / "err");
  ASSERT_TRUE(agent.started());
  const auto rc = agent.wait(20s);
  ASSERT_TRUE(rc) << "the agent did not end after refusing the config:\n" << agent.err();
  EXPECT_EQ(*rc, 1) << agent.err();
  EXPECT_TRUE(k.ok_sent());
  EXPECT_FALSE(k.acked()) << "the agent acknowledged a config it cannot use";
  const std::string err = agent.err();
  EXPECT_NE(err.find("refusing the kernel's config: KAConnectOK: config key 'kernel.agents.think-time': value "
                     "'not-a-number' is not an integer"),
            std::string::npos)
      << err;
}

TEST(HostileKernel, SilentKernelAfterConnectOKGetsAWarningEveryTenSecondsAndTheAgentWaits) {
  TestKernel k(grid_world(6), kernel_config(100));  // think-time 100 ms: the warning comes after 1 s
  TempDir dir("silent");
  Child agent(agent_args(k.port()), dir.dir() / "out", dir.dir() / "err");
  ASSERT_TRUE(k.wait_ack(10s));
  std::string err;
  const auto end = std::chrono::steady_clock::now() + 6s;
  while (std::chrono::steady_clock::now() < end) {
    err = agent.err();
    if (err.find("no KASense for") != std::string::npos) break;
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_NE(err.find("fb " + std::to_string(kBrigade) + " c0: no KASense for"), std::string::npos) << err;
  EXPECT_NE(err.find("since KAConnectOK (think-time 100 ms); still waiting"), std::string::npos) << err;
  EXPECT_FALSE(agent.wait(1500ms)) << "the agent must keep waiting";
  // Rate: one line per 10 s at most (this test saw about 1-3 s of silence).
  std::size_t lines = 0;
  for (std::size_t at = 0; (at = err.find("no KASense for", at)) != std::string::npos; ++at) ++lines;
  EXPECT_EQ(lines, 1u);
  k.shutdown_all();
  const auto rc = agent.wait(10s);
  ASSERT_TRUE(rc);
  EXPECT_EQ(*rc, 0) << agent.err();
}

// The real kernel, with many agents, sometimes closes a connection at the end of the game before its Shutdown
// reached the agent: after the last step's sense that is the game's normal end (exit 0); before it, the
// kernel is gone (exit non-zero).
TEST(HostileKernel, AConnectionClosedAfterTheLastStepIsANormalEnd) {
  for (const int last_sensed : {3, 2}) {
    SCOPED_TRACE("closed after step " + std::to_string(last_sensed) + " of 3");
    Config cfg = kernel_config(200);
    cfg.load_text("kernel.timesteps: 3\n", "KAConnectOK");
    TestKernel k(grid_world(6), cfg);
    TempDir dir("closed-at-end");
    Child agent(agent_args(k.port()), dir.dir() / "out", dir.dir() / "err");
    ASSERT_TRUE(k.wait_ack(10s));
    for (int t = 1; t <= last_sensed; ++t) {
      k.sense_all(t);
      std::this_thread::sleep_for(250ms);
    }
    k.close_all();
    const auto rc = agent.wait(10s);
    ASSERT_TRUE(rc) << "the agent did not exit when the kernel closed";
    if (last_sensed == 3) {
      EXPECT_EQ(*rc, 0) << agent.err();
      EXPECT_NE(agent.err().find("closed the connection after the last step (3) without a Shutdown"),
                std::string::npos)
          << agent.err();
    } else {
      EXPECT_NE(*rc, 0) << agent.err();
      EXPECT_NE(agent.err().find("kernel gone"), std::string::npos) << agent.err();
    }
  }
}

TEST(HostileKernel, StopSignalIsHonouredWithinOneSecondWhileWaitingAndWhileBusy) {
  {  // waiting for a KASense
    TestKernel k(grid_world(6), kernel_config(1000));
    TempDir dir("sigidle");
    Child agent(agent_args(k.port()), dir.dir() / "out", dir.dir() / "err");
    ASSERT_TRUE(k.wait_ack(10s));
    const auto t0 = std::chrono::steady_clock::now();
    agent.kill(SIGTERM);
    const auto rc = agent.wait(5s);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(rc) << "SIGTERM ignored";
    std::printf("SIGTERM while waiting: exit %d after %.0f ms\n", *rc, ms);
    EXPECT_EQ(*rc, 1);
    EXPECT_LT(ms, 1500);  // the requirement is 1 s; generous margin for a busy machine
  }
  {  // busy with a big KAConnectOK (a 385 × 385 grid, 31 MB: seconds of decoding and world building)
    TestKernel k(grid_world(385), kernel_config(1000));
    TempDir dir("sigbusy");
    Child agent(agent_args(k.port()), dir.dir() / "out", dir.dir() / "err");
    const auto sent_by = std::chrono::steady_clock::now() + 20s;
    while (!k.ok_sent() && std::chrono::steady_clock::now() < sent_by) std::this_thread::sleep_for(5ms);
    ASSERT_TRUE(k.ok_sent());
    std::this_thread::sleep_for(1500ms);  // inside decoding / building the world (it takes several seconds)
    const bool acked_before = k.acked();
    const auto t0 = std::chrono::steady_clock::now();
    agent.kill(SIGTERM);
    const auto rc = agent.wait(5s);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(rc) << "SIGTERM ignored while busy";
    std::printf("SIGTERM while busy (acknowledged before the signal: %s): exit %d after %.0f ms\n",
                acked_before ? "yes" : "no", *rc, ms);
    EXPECT_EQ(*rc, 1);
    EXPECT_LT(ms, 1500);
  }
}

TEST(HostileKernel, PeakMemoryStaysUnderTenTimesTheConnectOK) {
#ifdef RCRS_SANITIZED
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine make the peak meaningless; normal build only";
#endif
  // RCRS_BIG_CONNECT_N=385 gives the ~31 MB message of issue 14; CI uses 150 (~4.7 MB).
  const char* env = std::getenv("RCRS_BIG_CONNECT_N");
  const int n = env ? std::atoi(env) : 150;
  // The agent's peak resident set (VmHWM) once it has acknowledged, i.e. after decoding the message and
  // building its world; read from /proc, since getrusage's maximum survives exec from this (big) process.
  auto peak_after_ack = [](std::vector<Entity> world, const std::string& tag) -> double {
    TestKernel k(std::move(world), kernel_config(1000));
    TempDir dir(tag);
    Child agent(agent_args(k.port()), dir.dir() / "out", dir.dir() / "err");
    if (!k.wait_ack(120s)) {
      ADD_FAILURE() << "no acknowledgement:\n" << agent.err();
      return -1;
    }
    const double mb = static_cast<double>(agent.peak_rss_kb()) / 1024.0;
    k.shutdown_all();
    EXPECT_TRUE(agent.wait(20s));
    return mb;
  };
  const double floor_mb = peak_after_ack(grid_world(6), "memfloor");  // code, libraries, a tiny world
  std::vector<Entity> world = grid_world(n);
  const double msg_mb =
      static_cast<double>(encode_frame(KAConnectOK{1, kBrigade, world, kernel_config(1000)}).size()) / (1 << 20);
  const double peak = peak_after_ack(std::move(world), "membig");
  std::printf("KAConnectOK %.1f MB (%d x %d grid): agent peak %.1f MB, floor %.1f MB: %.1f x the message\n",
              msg_mb, n, n, peak, floor_mb, (peak - floor_mb) / msg_mb);
  ASSERT_GT(floor_mb, 0);
  ASSERT_GT(peak, 0);
  EXPECT_LT(peak - floor_mb, 10 * msg_mb);
}

}  // namespace
}  // namespace rcrs::agent::e2e
