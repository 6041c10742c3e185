#pragma once
/// @file A TCP socket carrying RCRS frames (rcrs-protocol.md §1): an async read loop through a FrameDecoder
/// and one write queue with one async_write in flight, each frame (header and body) a single buffer; the
/// frames queued in one handler go out in one gathered write. The building block of rcrs::Connection (agent
/// side) and rcrs::KernelSession (kernel side).
///
/// Threading: use from the io_context's thread only. Handlers run on it; on_close is posted, never called
/// from inside a method (nor is on_error for an overflowing write queue).
///
/// Limits against a hostile or broken peer (Limits, off by default): a cap on the bytes waiting in the write
/// queue (a peer that stops reading is dropped with a reason instead of growing the queue without bound; a
/// single frame larger than the cap is still accepted when the queue is empty, e.g. a big KAConnectOK), and an
/// idle timeout on a frame that has started but does not complete (no byte for that long while inside a
/// frame).

#include <spdlog/logger.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/system/error_code.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rcrs_protocol/frame_decoder.h"

namespace rcrs {

/// An open TCP socket speaking length-prefixed frames.
class FramedSocket : public std::enable_shared_from_this<FramedSocket> {
 public:
  /// The callbacks.
  struct Handlers {
    /// One complete frame body; the callee may move from it.
    std::function<void(std::vector<std::uint8_t>& body)> on_frame{};
    /// A fatal error (socket error, bad frame length); the socket is closed and on_close follows. EOF and
    /// operation_aborted are not errors.
    std::function<void(boost::system::error_code, const std::string& what)> on_error{};
    /// Closed (EOF, error, close() or close_after_writes()); exactly once.
    std::function<void()> on_close{};
  };

  /// Limits against a peer that stops reading or stalls inside a frame (0 = no limit).
  struct Limits {
    /// Most bytes queued for writing (frames waiting plus the one in flight) before the peer is dropped with
    /// errc::no_buffer_space. A frame is always accepted into an empty queue, whatever its size.
    std::size_t max_queued_bytes = 0;
    /// Once a frame has started, the longest wait for its next byte before the peer is dropped with
    /// errc::timed_out.
    std::chrono::milliseconds partial_frame_timeout{0};
  };

  /// Wraps a connected socket; `label` prefixes log lines.
  static std::shared_ptr<FramedSocket> create(boost::asio::ip::tcp::socket socket, std::size_t max_frame,
                                              std::shared_ptr<spdlog::logger> logger, std::string label);

  /// Sets TCP_NODELAY and starts the read loop. `owner` (optional) is kept alive by the pending operations
  /// only (never by the socket itself), so an owner whose handlers capture a raw `this` lives exactly as long
  /// as the connection has work, and destroying the io_context frees everything without reference cycles.
  void start(Handlers handlers, std::weak_ptr<void> owner = {});
  /// Sets the limits (before start(); they apply from then on).
  void set_limits(Limits limits) { limits_ = limits; }
  /// The limits.
  const Limits& limits() const { return limits_; }
  /// Queues one whole frame (header + body); ignored once closing. The write starts at flush() or once the
  /// calling handler has returned, with every frame queued by then.
  void send_frame(std::vector<std::uint8_t> frame);
  /// Starts writing the queued frames now (one gathered write), unless a write is under way.
  void flush();
  /// Stops reading and closes once every queued frame is written (graceful end, e.g. after Shutdown).
  void close_after_writes();
  /// Closes now, dropping queued frames.
  void close();
  /// True until closed (or closing).
  bool is_open() const { return !closing_ && !closed_; }
  /// Frames queued or in flight.
  std::size_t queued() const { return queue_.size(); }
  /// Bytes of the frames queued or in flight.
  std::size_t queued_bytes() const { return queued_bytes_; }
  /// The socket's executor (for timers of the owner).
  boost::asio::any_io_executor executor() { return socket_.get_executor(); }
  /// "address:port" of the peer, or "?" when unknown.
  const std::string& remote() const { return remote_; }
  /// Frames received so far.
  std::uint64_t frames_received() const { return decoder_.frames(); }
  /// Frames fully written so far.
  std::uint64_t frames_sent() const { return frames_sent_; }
  /// Writes started so far: the frames queued in one handler go out in one gathered write.
  std::uint64_t writes() const { return writes_; }

 private:
  FramedSocket(boost::asio::ip::tcp::socket socket, std::size_t max_frame,
               std::shared_ptr<spdlog::logger> logger, std::string label);
  void read_some();
  void write_next();
  void arm_frame_timer();
  void fail(boost::system::error_code ec, const std::string& what);
  void finish();

  boost::asio::ip::tcp::socket socket_;
  FrameDecoder decoder_;
  std::shared_ptr<spdlog::logger> log_;
  std::string label_;
  std::string remote_ = "?";
  Handlers handlers_;
  std::weak_ptr<void> owner_;
  std::vector<std::uint8_t> read_buf_;
  std::vector<std::uint8_t> body_;
  std::deque<std::vector<std::uint8_t>> queue_;
  Limits limits_;
  boost::asio::steady_timer frame_timer_;
  std::uint64_t frame_timer_generation_ = 0;
  std::size_t queued_bytes_ = 0;
  bool writing_ = false;
  bool write_posted_ = false;  // a start of the write is posted (send_frame)
  bool closing_ = false;
  bool closed_ = false;
  std::uint64_t frames_sent_ = 0;
  std::uint64_t writes_ = 0;
};

}  // namespace rcrs
