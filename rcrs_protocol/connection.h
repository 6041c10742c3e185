#pragma once
/// @file The agent side's TCP connection to an RCRS kernel (rcrs-protocol.md §1, §6): async connect to
/// host:port, an async read loop through the frame decoder, one write queue (one async_write in flight, each
/// frame written whole: the kernel drops a frame that stalls for 1 s), TCP_NODELAY, errors as error_code, and
/// a clean close on Shutdown or EOF. One Connection per agent; many Connections may share one io_context.
///
/// Threading: each Connection runs on its own strand of the io_context (its resolver, socket, timers and
/// callbacks), so the io_context may be run by several threads, the handlers of one connection never running
/// at once. Call its methods from its callbacks or through run_in_context() (before start(), from anywhere).

#include <spdlog/logger.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "rcrs_protocol/framed_socket.h"
#include "rcrs_protocol/kernel_link.h"

namespace rcrs {

/// A TCP KernelLink. The owner keeps the shared_ptr for as long as it wants the connection: dropping the last
/// reference closes the socket without further callbacks.
class Connection : public KernelLink, public std::enable_shared_from_this<Connection> {
 public:
  /// Connection options.
  struct Options {
    std::string host = "127.0.0.1";                          ///< Kernel host (name or address).
    std::uint16_t port = 27931;                              ///< Kernel port (§1).
    std::size_t max_frame = FrameDecoder::kDefaultMaxFrame;  ///< Largest accepted frame body.
    bool close_on_shutdown = true;                           ///< Close after delivering Shutdown.
    DecodeOptions decode{};                                  ///< Message decoder options.
    std::shared_ptr<spdlog::logger> logger{};                ///< Defaults to the null logger.
    std::string label = "agent";                             ///< Prefix of log lines (e.g. "fb 1102153632").
  };

  /// A connection on `io` (nothing happens until start()).
  static std::shared_ptr<Connection> create(boost::asio::io_context& io, Options options);
  /// Closes the socket (without callbacks: the owner is gone).
  ~Connection() override;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  void set_handlers(LinkHandlers handlers) override;
  /// Resolves and connects asynchronously; on_open on success, on_error + on_close on failure.
  void start() override;
  void send(const Message& message) override;
  void flush() override;
  /// Queues a pre-encoded frame as is (fault-injection tests).
  void send_frame(Bytes frame);
  void close() override;
  bool is_open() const override { return !closed_ && socket_ != nullptr && socket_->is_open(); }
  void run_in_context(std::function<void()> work) override;

  /// Changes the log label (e.g. once the agent id is known).
  void set_label(std::string label) { options_.label = std::move(label); }
  /// Frames received so far.
  std::uint64_t frames_received() const { return socket_ ? socket_->frames_received() : 0; }
  /// Frames written so far.
  std::uint64_t frames_sent() const { return socket_ ? socket_->frames_sent() : 0; }
  /// Writes started so far (the frames queued in one handler, or up to one flush(), go out in one).
  std::uint64_t writes() const { return socket_ ? socket_->writes() : 0; }
  /// The connection's strand: timers of an owner whose handlers must run where the connection's do.
  boost::asio::strand<boost::asio::io_context::executor_type> executor() const { return strand_; }

 private:
  Connection(boost::asio::io_context& io, Options options);
  void on_connected(boost::asio::ip::tcp::socket socket);
  void on_frame(std::vector<std::uint8_t>& body);
  void report(boost::system::error_code ec, const std::string& what);
  void finish();

  boost::asio::strand<boost::asio::io_context::executor_type> strand_;
  Options options_;
  std::shared_ptr<spdlog::logger> log_;
  LinkHandlers handlers_;
  std::shared_ptr<boost::asio::ip::tcp::resolver> resolver_;
  std::shared_ptr<boost::asio::ip::tcp::socket> connecting_;
  std::shared_ptr<FramedSocket> socket_;
  std::vector<Bytes> pending_;  // frames sent before the socket was up
  bool started_ = false;
  bool closed_ = false;
};

}  // namespace rcrs
