#pragma once
/// @file Several agents on one TCP connection to the kernel (rcrs-protocol.md §1: the kernel accepts several
/// agents on one socket; each AKConnect carries its own request id, the replies come back on the connection
/// they came from, and each agent's proxy in the kernel keeps only the commands with its agent id).
///
/// A SharedConnection owns one rcrs::Connection and hands out KernelLinks, one per agent. It routes what the
/// kernel sends: KAConnectOK and KAConnectError by the request id the link's AKConnect carried, KASense by
/// agent id, Shutdown (and any other message) to every link. What the agents send is held and written
/// together: once every connected agent of the connection has sent its action for the step (the kernel sends
/// its senses one after another, so the agents handle them one by one), the step's commands of all of them
/// go out in one write, instead of one write and one wake-up of the kernel's reader per agent. A command
/// waits at most `Options::batch_wait` for the others; the handshake (AKConnect, AKAcknowledge) is never held.
///
/// Bad input: a frame that does not decode names no agent, so it is skipped with a warning and every agent
/// runs on (on a connection of its own, the agent it came to ends); a message for a request id or agent id
/// that no link of the connection has is dropped with a warning; a broken stream or a closed socket ends
/// every agent of the connection (each link gets on_error and on_close).
///
/// Threading: as rcrs::Connection: everything runs on the connection's strand; the links' methods are called
/// from their callbacks or through run_in_context(), which posts there. Every agent of one connection
/// therefore handles on that one strand, one at a time.

#include <spdlog/logger.h>

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rcrs_protocol/connection.h"
#include "rcrs_protocol/kernel_link.h"

namespace rcrs {

/// One TCP connection carrying several agents' links.
class SharedConnection : public std::enable_shared_from_this<SharedConnection> {
 public:
  /// Options of a shared connection.
  struct Options {
    Connection::Options connection{};  ///< The TCP connection (host, port, limits, logger, label).
    /// Longest time a queued command waits for the other agents' before it is written anyway (0: every
    /// command is written at the end of the handler that sent it, as on a connection of its own).
    std::chrono::milliseconds batch_wait{50};
  };

  /// Counters of the connection (for tests and the launcher's summary).
  struct Stats {
    std::uint64_t writes = 0;       ///< Batches handed to the socket.
    std::uint64_t frames = 0;       ///< Frames in them.
    std::uint64_t timed_out = 0;    ///< Batches written because batch_wait passed.
    std::uint64_t unroutable = 0;   ///< Kernel messages no link of this connection was waiting for.
    std::uint64_t undecodable = 0;  ///< Kernel frames skipped because they did not decode.
  };

  /// A shared connection on `io` (nothing happens until a link starts).
  static std::shared_ptr<SharedConnection> create(boost::asio::io_context& io, Options options);
  ~SharedConnection();
  SharedConnection(const SharedConnection&) = delete;
  SharedConnection& operator=(const SharedConnection&) = delete;

  /// A new agent's link on this connection; `label` prefixes its log lines. The first link's start()
  /// connects; a link added once the connection has closed reports "connection closed" when started.
  std::shared_ptr<KernelLink> add_link(std::string label);
  /// Links added so far.
  std::size_t links() const { return added_.load(); }
  /// True once the TCP connection has closed (add no more links).
  bool closed() const { return closed_.load(); }
  /// The counters so far.
  const Stats& stats() const { return stats_; }

 private:
  class Link;
  SharedConnection(boost::asio::io_context& io, Options options);
  void start_link(const std::shared_ptr<Link>& link);
  void send_from(Link& link, const Message& message);
  void close_link(Link& link);
  void on_open();
  void on_message(Message message);
  void on_error(boost::system::error_code ec, const std::string& what);
  void on_close();
  void deliver(Link& link, Message message);
  std::vector<std::shared_ptr<Link>> live_links();
  bool all_acted(std::int32_t time) const;
  void release(bool timed_out);
  void arm_batch_timer();

  Options options_;
  std::shared_ptr<spdlog::logger> log_;
  std::shared_ptr<Connection> tcp_;
  boost::asio::steady_timer batch_timer_;
  std::uint64_t batch_generation_ = 0;
  std::mutex
      links_mutex_;  // links_: add_link() may run on another connection's strand (the launcher's chains)
  std::vector<std::weak_ptr<Link>> links_;
  std::map<std::int32_t, Link*> by_request_;
  std::map<std::int32_t, Link*> by_agent_;
  std::vector<Bytes> held_;      // commands waiting for the other agents' of the step
  std::int32_t held_time_ = -1;  // the step they are for
  std::atomic<std::size_t> added_{0};
  bool started_ = false;
  bool open_ = false;
  std::atomic<bool> closed_{false};
  Stats stats_;
};

}  // namespace rcrs
