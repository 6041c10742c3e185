// Limits of KernelListener/KernelSession against hostile and broken clients (issue 14), over loopback with
// blocking raw clients: the handshake deadline, the session cap, the write-queue cap, the idle timeout on a
// started frame, and the wording of a second AKConnect. Every wait is bounded (receive timeouts, run_for).
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <mutex>
#include <optional>
#include <thread>

#include "rcrs_protocol/kernel_session.h"
#include "rcrs_protocol/urn.h"

namespace rcrs {
namespace {

using namespace std::chrono_literals;
namespace asio = boost::asio;

/// A blocking client with a receive timeout (own io_context, used from one thread).
class RawClient {
 public:
  explicit RawClient(std::uint16_t port, int rcvbuf = 0) : socket_(io_) {
    socket_.open(asio::ip::tcp::v4());
    if (rcvbuf > 0) setsockopt(socket_.native_handle(), SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    socket_.connect({asio::ip::make_address("127.0.0.1"), port});
    timeval tv{3, 0};
    setsockopt(socket_.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  void send(const Message& m) { send_raw(encode_frame(m)); }
  void send_raw(const Bytes& b) { asio::write(socket_, asio::buffer(b)); }
  /// One frame body, or nullopt on EOF/timeout.
  std::optional<Bytes> receive_body() {
    std::uint8_t hdr[4];
    boost::system::error_code ec;
    asio::read(socket_, asio::buffer(hdr), ec);
    if (ec) return std::nullopt;
    Bytes body(static_cast<std::size_t>(read_be32(hdr)));
    asio::read(socket_, asio::buffer(body), ec);
    if (ec) return std::nullopt;
    return body;
  }
  std::optional<Message> receive() {
    auto b = receive_body();
    if (!b) return std::nullopt;
    auto r = decode_body(*b);
    if (!r.ok()) return std::nullopt;
    return std::move(r).value();
  }
  /// True when the peer closed (EOF or reset) within the receive timeout.
  bool at_eof() {
    std::uint8_t b[256];
    boost::system::error_code ec;
    for (;;) {
      socket_.read_some(asio::buffer(b), ec);
      if (ec) return ec == asio::error::eof || ec == asio::error::connection_reset;
    }
  }

 private:
  asio::io_context io_;
  asio::ip::tcp::socket socket_;
};

/// A listener on an io_context run by a background thread for the test's lifetime; every session is kept,
/// and its errors recorded (guarded: the clients run on the test thread).
struct Kernel {
  explicit Kernel(KernelListener::Options o, std::function<void(KernelSession&, const AKConnect&)> on_connect)
      : work(asio::make_work_guard(io)) {
    listener = KernelListener::create(io, std::move(o));
    listener->start([this, on_connect](std::shared_ptr<KernelSession> s) {
      sessions.push_back(s);
      KernelSession::Handlers h;
      h.on_connect = on_connect;
      h.on_error = [this](KernelSession&, boost::system::error_code ec, const std::string& why) {
        std::lock_guard lock(mu);
        errors.push_back({ec, why});
      };
      s->set_handlers(std::move(h));
    });
    thread = std::thread([this] { io.run_for(20s); });
  }
  ~Kernel() {
    asio::post(io, [this] {
      listener->close();
      for (auto& s : sessions) s->close();
      work.reset();
    });
    thread.join();
  }
  /// The errors so far.
  std::vector<std::pair<boost::system::error_code, std::string>> errors_now() {
    std::lock_guard lock(mu);
    return errors;
  }
  /// Runs `f` on the kernel's thread and waits for it.
  void on_kernel(std::function<void()> f) {
    std::promise<void> done;
    asio::post(io, [&] {
      f();
      done.set_value();
    });
    done.get_future().wait();
  }

  asio::io_context io;
  asio::executor_work_guard<asio::io_context::executor_type> work;
  std::shared_ptr<KernelListener> listener;
  std::vector<std::shared_ptr<KernelSession>> sessions;
  std::mutex mu;
  std::vector<std::pair<boost::system::error_code, std::string>> errors;
  std::thread thread;
};

std::vector<Entity> one_brigade(EntityId id) {
  Entity fb(id, urn::entity::kFireBrigade);
  fb.set(urn::prop::kPosition, 279);
  return {fb};
}

auto accept_as(EntityId id) {
  return [id](KernelSession& s, const AKConnect&) { s.accept(id, one_brigade(id), Config{}); };
}

TEST(KernelLimits, ConnectionWithoutAKConnectLosesItsSocketAtTheDeadline) {
  KernelListener::Options o;
  o.session.handshake_timeout = 200ms;
  Kernel k(o, accept_as(7));
  RawClient c(k.listener->port());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(c.at_eof()) << "the kernel kept a silent connection open";
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2500ms);
  auto e = k.errors_now();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].first, boost::system::errc::timed_out);
  EXPECT_NE(e[0].second.find("no AKConnect within 200 ms"), std::string::npos) << e[0].second;
  // Junk that never connected is a connection, not "agent 0" or "agent ?".
  EXPECT_NE(e[0].second.find("(no agent yet)"), std::string::npos) << e[0].second;
  EXPECT_EQ(e[0].second.find("agent 0"), std::string::npos) << e[0].second;
}

TEST(KernelLimits, UnacknowledgedConnectOKLosesTheSlotAtTheDeadline) {
  KernelListener::Options o;
  o.session.handshake_timeout = 300ms;
  Kernel k(o, accept_as(7));
  RawClient c(k.listener->port());
  c.send(AKConnect{5, 2, "no-ack", {urn::entity::kFireBrigade}});
  auto ok = c.receive();
  ASSERT_TRUE(ok && std::holds_alternative<KAConnectOK>(*ok));
  EXPECT_TRUE(c.at_eof());
  auto e = k.errors_now();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].second.find("agent 7: no AKAcknowledge within 300 ms of KAConnectOK (request 5"),
            std::string::npos)
      << e[0].second;
  // A client that acknowledges in time stays.
  RawClient d(k.listener->port());
  d.send(AKConnect{6, 2, "ack", {urn::entity::kFireBrigade}});
  ASSERT_TRUE(d.receive());
  d.send(AKAcknowledge{6, 7});
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(k.errors_now().size(), 1u);
  KernelSession::State st{};
  k.on_kernel([&] { st = k.sessions.back()->state(); });
  EXPECT_EQ(st, KernelSession::State::kRunning);
}

TEST(KernelLimits, SessionsBeyondTheCapAreRefusedClearly) {
  KernelListener::Options o;
  o.max_sessions = 2;
  Kernel k(o, [](KernelSession& s, const AKConnect&) { s.reject("served"); });
  RawClient a(k.listener->port()), b(k.listener->port());
  a.send(AKConnect{1, 2, "a", {}});
  b.send(AKConnect{1, 2, "b", {}});
  ASSERT_TRUE(a.receive());
  ASSERT_TRUE(b.receive());
  RawClient c(k.listener->port());
  c.send(AKConnect{1, 2, "c", {}});  // sent before the refusal is read: the reply must still arrive
  auto m = c.receive();
  ASSERT_TRUE(m && std::holds_alternative<KAConnectError>(*m));
  EXPECT_EQ(std::get<KAConnectError>(*m).request_id, 0);
  EXPECT_EQ(std::get<KAConnectError>(*m).reason, "too many connections: 2 open (limit 2)");
  EXPECT_TRUE(c.at_eof());
  std::uint64_t refused = 0;
  k.on_kernel([&] { refused = k.listener->refused(); });
  EXPECT_EQ(refused, 1u);
}

TEST(KernelLimits, ClientThatStopsReadingIsDroppedAtTheQueueCapAReaderIsNot) {
  KernelListener::Options o;
  o.session.max_queued_bytes = 512 << 10;
  std::atomic<int> next_id{100};
  Kernel k(o, [&](KernelSession& s, const AKConnect&) {
    const EntityId id = next_id++;
    s.accept(id, one_brigade(id), Config{});
  });
  auto handshake = [](RawClient& c, int req) {
    c.send(AKConnect{req, 2, "x", {urn::entity::kFireBrigade}});
    auto m = c.receive();
    if (!m || !std::holds_alternative<KAConnectOK>(*m)) return false;
    c.send(AKAcknowledge{req, std::get<KAConnectOK>(*m).agent_id});
    return true;
  };
  RawClient reader(k.listener->port());
  RawClient stalled(k.listener->port(), 4096);
  ASSERT_TRUE(handshake(reader, 1));
  ASSERT_TRUE(handshake(stalled, 2));
  std::this_thread::sleep_for(100ms);  // both acknowledged
  // 300 senses of ~64 KiB each (about 19 MB per client), one every 4 ms.
  constexpr int kFrames = 300;
  std::atomic<int> read_frames{0};
  std::thread reading([&] {
    while (read_frames < kFrames && reader.receive_body()) ++read_frames;
  });
  asio::steady_timer timer(k.io);
  int sent = 0;
  std::promise<void> done;
  std::function<void()> tick = [&] {
    KASense s{0, sent + 1, {}, {}};
    s.hearing.push_back(AKSpeak{.agent_id = 1, .time = sent, .channel = 1, .message = Bytes(64 << 10, 'x')});
    for (auto& ss : k.sessions) {
      if (ss->state() != KernelSession::State::kRunning) continue;
      s.agent_id = *ss->agent_id();
      ss->send_sense(s);
    }
    if (++sent >= kFrames) {
      done.set_value();
      return;
    }
    timer.expires_after(4ms);
    timer.async_wait([&](boost::system::error_code ec) {
      if (!ec) tick();
    });
  };
  asio::post(k.io, tick);
  done.get_future().wait();
  reading.join();
  EXPECT_EQ(read_frames.load(), kFrames) << "the reading client lost senses";
  auto e = k.errors_now();
  ASSERT_EQ(e.size(), 1u) << "exactly the stalled client is dropped";
  EXPECT_EQ(e[0].first, boost::system::errc::no_buffer_space);
  EXPECT_NE(e[0].second.find("peer is not reading"), std::string::npos) << e[0].second;
  EXPECT_NE(e[0].second.find("limit of 524288"), std::string::npos) << e[0].second;
  EXPECT_TRUE(stalled.at_eof());
}

TEST(KernelLimits, FrameThatStartsButNeverCompletesTimesOut) {
  KernelListener::Options o;
  o.session.partial_frame_timeout = 200ms;
  Kernel k(o, [](KernelSession&, const AKConnect&) {});  // never answers: idle between frames is fine
  RawClient whole(k.listener->port());
  whole.send(AKConnect{1, 2, "whole", {}});
  RawClient partial(k.listener->port());
  partial.send_raw(Bytes{0, 0, 0, 100, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});  // 10 of 100 body bytes
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(partial.at_eof());
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2500ms);
  std::this_thread::sleep_for(300ms);
  auto e = k.errors_now();
  ASSERT_EQ(e.size(), 1u) << "only the stalled frame is dropped";
  EXPECT_EQ(e[0].first, boost::system::errc::timed_out);
  EXPECT_NE(e[0].second.find("frame started but not completed: 14 bytes pending"), std::string::npos)
      << e[0].second;
}

TEST(KernelLimits, SecondAKConnectAwaitingAcknowledgementIsNamedAsSuch) {
  Kernel k({}, accept_as(9));
  RawClient c(k.listener->port());
  c.send(AKConnect{1, 2, "twice", {urn::entity::kFireBrigade}});
  ASSERT_TRUE(c.receive());
  c.send(AKConnect{2, 2, "twice", {urn::entity::kFireBrigade}});
  EXPECT_TRUE(c.at_eof());
  auto e = k.errors_now();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].second.find(
                "agent 9: a second AKConnect (request 2) while KAConnectOK for request 1 awaits acknowledgement"),
            std::string::npos)
      << e[0].second;
}

}  // namespace
}  // namespace rcrs
