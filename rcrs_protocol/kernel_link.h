#pragma once
/// @file The agent's link to a kernel, as an interface (rcrs-protocol.md §1, §6), with an in-memory
/// implementation for agent unit tests (a fake kernel without sockets). The TCP one is rcrs::Connection
/// (connection.h).
///
/// Threading: every method must be called, and every callback runs, in the link's own execution context:
/// the io_context's thread for InMemoryLink; the Connection's strand (one per connection, so several threads
/// may run one io_context for many agents). Callbacks are never invoked from inside a method call: they are
/// posted. Work for the link's context from elsewhere goes through run_in_context().

#include <spdlog/logger.h>

#include <boost/asio/io_context.hpp>
#include <boost/system/error_code.hpp>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rcrs_protocol/frame_decoder.h"
#include "rcrs_protocol/messages.h"

namespace rcrs {

/// The callbacks of a KernelLink.
struct LinkHandlers {
  /// The link is up; sends made before this are queued and go out now.
  std::function<void()> on_open{};
  /// One decoded kernel message. Shutdown is delivered here too, then the link closes.
  std::function<void(Message)> on_message{};
  /// A problem. Fatal ones (socket, framing) are followed by on_close; a message that fails to decode is
  /// reported here and skipped (the stream stays in sync). Unknown message URNs are ignored (logged only).
  std::function<void(boost::system::error_code, std::string what)> on_error{};
  /// The link is closed, for whatever reason (Shutdown, EOF, error, close()); called exactly once.
  std::function<void()> on_close{};
};

/// A bidirectional message link between one agent and the kernel.
class KernelLink {
 public:
  virtual ~KernelLink() = default;
  /// Installs the callbacks (before start()).
  virtual void set_handlers(LinkHandlers handlers) = 0;
  /// Opens the link (TCP: asynchronous connect) and starts reading.
  virtual void start() = 0;
  /// Queues one message; frames are written whole and in order. Ignored once closed.
  virtual void send(const Message& message) = 0;
  /// Writes what send() queued now, as one write where it can (TCP); else it goes once the current callback
  /// has returned. No-op by default.
  virtual void flush() {}
  /// Closes the link; queued frames not yet written are dropped. on_close follows (once).
  virtual void close() = 0;
  /// True between open and close.
  virtual bool is_open() const = 0;
  /// Runs `work` later in the link's execution context (where its callbacks run); safe from any thread.
  virtual void run_in_context(std::function<void()> work) = 0;
};

/// A KernelLink without sockets: the test plays the kernel. Kernel → agent messages are `deliver()`ed, agent
/// → kernel messages are recorded (and passed to an optional hook). By default every message goes through the
/// real codec (encode to a frame, frame decoder, decode), so the link exercises the wire format.
class InMemoryLink : public KernelLink, public std::enable_shared_from_this<InMemoryLink> {
 public:
  /// Options of the in-memory link.
  struct Options {
    bool through_bytes = true;                 ///< Encode and decode every message, as on a socket.
    bool close_on_shutdown = true;             ///< Close after delivering a Shutdown, as the kernel does.
    std::shared_ptr<spdlog::logger> logger{};  ///< Defaults to the null logger.
  };

  /// A link posting its callbacks on `io`.
  static std::shared_ptr<InMemoryLink> create(boost::asio::io_context& io, Options options);
  /// A link with default options.
  static std::shared_ptr<InMemoryLink> create(boost::asio::io_context& io) { return create(io, Options{}); }

  void set_handlers(LinkHandlers handlers) override;
  void start() override;
  void send(const Message& message) override;
  void close() override;
  bool is_open() const override { return open_; }
  void run_in_context(std::function<void()> work) override;

  // ---- the kernel's side ----
  /// Delivers a kernel → agent message (posted).
  void deliver(const Message& message);
  /// Delivers raw stream bytes (any chunking, e.g. a recorded capture stream) through a FrameDecoder.
  void deliver_bytes(std::span<const std::uint8_t> bytes);
  /// Simulates the kernel closing the socket (EOF).
  void deliver_eof();
  /// Called for every message the agent sends (after it is recorded), on the io_context thread.
  void set_kernel_hook(std::function<void(const Message&)> hook) { hook_ = std::move(hook); }
  /// Every message the agent sent so far.
  const std::vector<Message>& sent() const { return sent_; }
  /// Takes (and clears) the messages the agent sent.
  std::vector<Message> take_sent();

 private:
  InMemoryLink(boost::asio::io_context& io, Options options);
  void deliver_now(Message message);
  void close_now();

  boost::asio::io_context& io_;
  Options options_;
  std::shared_ptr<spdlog::logger> log_;
  LinkHandlers handlers_;
  std::function<void(const Message&)> hook_;
  std::vector<Message> sent_;
  FrameDecoder decoder_;
  bool open_ = false;
  bool closed_ = false;
};

}  // namespace rcrs
