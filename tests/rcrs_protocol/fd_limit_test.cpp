// KernelListener under file-descriptor exhaustion (issue 14, defect 1). Its own executable: the kernel runs
// in a forked child whose RLIMIT_NOFILE is lowered with setrlimit, so nothing else in any test process sees
// the low limit. The parent (normal limit) opens more idle connections than the child has descriptors,
// waits, then closes the first ones; the child must neither spin nor flood its log while accept fails, and
// must serve the connections that were behind the limit once descriptors are free again.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <spdlog/sinks/base_sink.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <arpa/inet.h>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cstring>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "rcrs_protocol/kernel_session.h"
#include "rcrs_protocol/messages.h"

namespace rcrs {
namespace {

using namespace std::chrono_literals;

/// Counts warning (and worse) log lines, and keeps nothing.
class CountingSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  std::atomic<long> lines{0};

 protected:
  void sink_it_(const spdlog::details::log_msg& m) override {
    if (m.level >= spdlog::level::warn) ++lines;
  }
  void flush_() override {}
};

/// What the child reports through the pipe.
struct ChildReport {
  double cpu_ms = 0;   ///< CPU over the first phase, while every descriptor is taken.
  double wall_ms = 0;  ///< Wall time of that phase.
  long log_lines = 0;
  long accepted = 0;
};

double cpu_ms_self() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 + (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
}

bool read_all(int fd, void* p, std::size_t n) {
  auto* c = static_cast<char*>(p);
  while (n > 0) {
    const ssize_t r = ::read(fd, c, n);
    if (r <= 0) return false;
    c += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

/// The child: a listener under a 40-descriptor limit, rejecting every AKConnect with "served"; it measures
/// its CPU over `exhausted` (the parent holds every descriptor then), then runs `rest` more.
[[noreturn]] void run_kernel_child(int out_fd, std::chrono::milliseconds exhausted,
                                   std::chrono::milliseconds rest) {
  rlimit rl{40, 40};
  if (setrlimit(RLIMIT_NOFILE, &rl) != 0) _exit(3);
  auto sink = std::make_shared<CountingSink>();
  auto log = std::make_shared<spdlog::logger>("kernel", sink);
  log->set_level(spdlog::level::info);
  boost::asio::io_context io;
  KernelListener::Options o;
  o.session.logger = log;
  std::shared_ptr<KernelListener> listener;
  try {
    listener = KernelListener::create(io, o);
  } catch (...) {
    _exit(4);
  }
  const std::uint16_t port = listener->port();
  if (::write(out_fd, &port, sizeof port) != sizeof port) _exit(5);
  listener->start([](std::shared_ptr<KernelSession> s) {
    KernelSession::Handlers h;
    h.on_connect = [](KernelSession& ss, const AKConnect&) { ss.reject("served"); };
    s->set_handlers(std::move(h));
  });
  const double cpu0 = cpu_ms_self();
  const auto wall0 = std::chrono::steady_clock::now();
  io.run_for(exhausted);
  ChildReport r;
  r.cpu_ms = cpu_ms_self() - cpu0;
  r.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();
  io.run_for(rest);
  r.log_lines = sink->lines.load();
  r.accepted = static_cast<long>(listener->accepted());
  if (::write(out_fd, &r, sizeof r) != sizeof r) _exit(6);
  _exit(0);
}

/// A blocking client socket connected to 127.0.0.1:port with a receive timeout; -1 on failure.
int connect_client(std::uint16_t port, int timeout_ms) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  timeval tv{timeout_ms / 1000, (timeout_ms % 1000) * 1000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return fd;
}

/// Reads one frame and decodes it; nullopt on EOF, timeout or garbage.
std::optional<Message> read_message(int fd) {
  std::uint8_t hdr[4];
  if (!read_all(fd, hdr, 4)) return std::nullopt;
  const std::uint32_t len = (std::uint32_t(hdr[0]) << 24) | (std::uint32_t(hdr[1]) << 16) |
                            (std::uint32_t(hdr[2]) << 8) | std::uint32_t(hdr[3]);
  if (len > (1u << 20)) return std::nullopt;
  Bytes body(len);
  if (len > 0 && !read_all(fd, body.data(), len)) return std::nullopt;
  auto r = decode_body(body);
  if (!r.ok()) return std::nullopt;
  return std::move(r).value();
}

TEST(KernelListenerFdLimit, BacksOffQuietlyAndServesTheConnectionsBehindTheLimit) {
#ifdef RCRS_SANITIZED
  // UBSan's vptr check probes memory through a pipe, which fails with EMFILE when every descriptor is taken,
  // and then reports a false "invalid vptr" (on boost::system::error_category). The normal build runs this.
  GTEST_SKIP() << "descriptor exhaustion starves the sanitizer runtime itself; run in the normal build";
#endif
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(p[0]);
    run_kernel_child(p[1], 2000ms, 2500ms);
  }
  ::close(p[1]);
  std::uint16_t port = 0;
  ASSERT_TRUE(read_all(p[0], &port, sizeof port)) << "child did not start its listener";

  // 45 idle connections against 40 descriptors (the child already uses ~8: stdio, epoll, the listener, …).
  constexpr int kConnections = 45;
  constexpr int kFirst = 20;  // closed after a while, freeing descriptors in the child
  std::vector<int> fds;
  for (int i = 0; i < kConnections; ++i) {
    const int fd = connect_client(port, 2500);
    ASSERT_GE(fd, 0) << "connection " << i;
    fds.push_back(fd);
  }
  std::this_thread::sleep_for(2300ms);  // the child is out of descriptors for its first phase (2 s)
  for (int i = 0; i < kFirst; ++i) ::close(fds[i]);
  // The ones behind the limit now send AKConnect and must each get their reply.
  int served = 0;
  const Bytes connect = encode_frame(AKConnect{7, 2, "fd-limit", {}});
  for (int i = kFirst; i < kConnections; ++i) {
    if (::write(fds[i], connect.data(), connect.size()) != static_cast<ssize_t>(connect.size())) continue;
  }
  for (int i = kFirst; i < kConnections; ++i) {
    auto m = read_message(fds[i]);
    if (m && std::holds_alternative<KAConnectError>(*m) && std::get<KAConnectError>(*m).reason == "served")
      ++served;
    ::close(fds[i]);
  }
  ChildReport r;
  const bool got = read_all(p[0], &r, sizeof r);
  ::close(p[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(got) << "child ended without a report (status " << status << ")";
  std::printf("fd exhaustion: kernel CPU %.0f ms over %.0f ms out of descriptors (%.1f %%); %ld warnings "
              "in all, %ld accepted\n",
              r.cpu_ms, r.wall_ms, 100.0 * r.cpu_ms / r.wall_ms, r.log_lines, r.accepted);
  EXPECT_EQ(served, kConnections - kFirst) << "connections behind the descriptor limit were not served";
  // Generous bounds: a spinning accept loop burns ~90 % of a core and logs millions of lines.
  EXPECT_LT(r.cpu_ms, 0.2 * r.wall_ms) << "the listener spins while accept fails";
  EXPECT_LT(r.log_lines, 20) << "the accept error is not rate-limited";
  EXPECT_GE(r.accepted, kConnections);
}

}  // namespace
}  // namespace rcrs
