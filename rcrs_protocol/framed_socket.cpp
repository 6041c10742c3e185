#include "rcrs_protocol/framed_socket.h"

#include <algorithm>

#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

#include "rcrs_protocol/logging.h"

namespace rcrs {

namespace {
/// Buffers above this size are released after use rather than kept as spare capacity.
constexpr std::size_t kKeepCapacity = std::size_t{64} << 10;
constexpr std::size_t kReadChunk = std::size_t{64} << 10;
/// Most frames gathered into one write (well under the system's IOV_MAX of 1024).
constexpr std::size_t kMaxGather = 64;

boost::system::error_code frame_error(const FrameDecoder& d) {
  return d.oversized() ? boost::system::errc::make_error_code(boost::system::errc::message_size)
                       : boost::system::errc::make_error_code(boost::system::errc::protocol_error);
}
}  // namespace

std::shared_ptr<FramedSocket> FramedSocket::create(boost::asio::ip::tcp::socket socket, std::size_t max_frame,
                                                   std::shared_ptr<spdlog::logger> logger,
                                                   std::string label) {
  return std::shared_ptr<FramedSocket>(
      new FramedSocket(std::move(socket), max_frame, std::move(logger), std::move(label)));
}

FramedSocket::FramedSocket(boost::asio::ip::tcp::socket socket, std::size_t max_frame,
                           std::shared_ptr<spdlog::logger> logger, std::string label)
    : socket_(std::move(socket)),
      decoder_(max_frame),
      log_(or_null_logger(std::move(logger))),
      label_(std::move(label)),
      read_buf_(kReadChunk),
      frame_timer_(socket_.get_executor()) {
  boost::system::error_code ec;
  const auto ep = socket_.remote_endpoint(ec);
  if (!ec) remote_ = ep.address().to_string() + ":" + std::to_string(ep.port());
}

void FramedSocket::start(Handlers handlers, std::weak_ptr<void> owner) {
  handlers_ = std::move(handlers);
  owner_ = std::move(owner);
  boost::system::error_code ec;
  socket_.set_option(boost::asio::ip::tcp::no_delay(true), ec);
  if (ec) log_->warn("{}: cannot set TCP_NODELAY: {}", label_, ec.message());
  read_some();
}

void FramedSocket::read_some() {
  if (closing_ || closed_) return;
  socket_.async_read_some(boost::asio::buffer(read_buf_), [self = shared_from_this(), keep = owner_.lock()](
                                                              boost::system::error_code ec, std::size_t n) {
    if (self->closed_) return;
    if (ec) {
      if (ec == boost::asio::error::operation_aborted) return;
      if (ec == boost::asio::error::eof) {
        if (!self->decoder_.idle()) {
          self->fail(boost::system::errc::make_error_code(boost::system::errc::protocol_error),
                     "connection closed inside a frame (" + std::to_string(self->decoder_.buffered()) +
                         " bytes pending)");
          return;
        }
        self->log_->debug("{}: end of stream", self->label_);
        self->finish();
        return;
      }
      self->fail(ec, "read failed: " + ec.message());
      return;
    }
    self->decoder_.feed(std::span<const std::uint8_t>(self->read_buf_.data(), n));
    while (!self->closed_) {
      const auto st = self->decoder_.next(self->body_);
      if (st == FrameDecoder::Status::kNeedMore) break;
      if (st == FrameDecoder::Status::kError) {
        self->fail(frame_error(self->decoder_), "bad frame: " + self->decoder_.error());
        return;
      }
      if (self->handlers_.on_frame) self->handlers_.on_frame(self->body_);
      // A big body (e.g. KAConnectOK) is not kept as spare capacity for the rest of the session.
      if (self->body_.capacity() > kKeepCapacity) std::vector<std::uint8_t>().swap(self->body_);
      if (self->closing_) break;  // a handler asked to close: stop delivering
    }
    if (self->closed_) return;
    self->arm_frame_timer();
    self->read_some();
  });
}

void FramedSocket::arm_frame_timer() {
  // Restarted by every read that leaves a partial frame; a read that ends on a frame boundary disarms it.
  ++frame_timer_generation_;
  if (limits_.partial_frame_timeout.count() <= 0 || decoder_.idle()) {
    frame_timer_.cancel();
    return;
  }
  frame_timer_.expires_after(limits_.partial_frame_timeout);
  frame_timer_.async_wait([self = shared_from_this(), keep = owner_.lock(),
                           gen = frame_timer_generation_](boost::system::error_code ec) {
    if (ec || self->closed_ || gen != self->frame_timer_generation_ || self->decoder_.idle()) return;
    self->fail(boost::system::errc::make_error_code(boost::system::errc::timed_out),
               "frame started but not completed: " + std::to_string(self->decoder_.buffered()) +
                   " bytes pending and nothing more for " +
                   std::to_string(self->limits_.partial_frame_timeout.count()) + " ms");
  });
}

void FramedSocket::send_frame(std::vector<std::uint8_t> frame) {
  if (closing_ || closed_) {
    log_->debug("{}: frame of {} bytes dropped, socket closing", label_, frame.size());
    return;
  }
  if (limits_.max_queued_bytes > 0 && !queue_.empty() &&
      queued_bytes_ + frame.size() > limits_.max_queued_bytes) {
    // The peer does not read: drop it (posted, so the caller's loop is not re-entered by the handlers).
    const std::string what = "peer is not reading: " + std::to_string(queued_bytes_) + " bytes in " +
                             std::to_string(queue_.size()) + " frame(s) queued, a frame of " +
                             std::to_string(frame.size()) + " bytes would pass the limit of " +
                             std::to_string(limits_.max_queued_bytes);
    closing_ = true;  // nothing more is queued or read
    boost::asio::post(socket_.get_executor(), [self = shared_from_this(), keep = owner_.lock(), what] {
      self->fail(boost::system::errc::make_error_code(boost::system::errc::no_buffer_space), what);
    });
    return;
  }
  queued_bytes_ += frame.size();
  queue_.push_back(std::move(frame));
  if (writing_ || write_posted_) return;
  // The first frame of a burst waits for flush() or the end of the caller's handler, so the frames that
  // handler queues (an agent's Speak and its action) go out in one write: one system call, not one per frame.
  write_posted_ = true;
  boost::asio::post(socket_.get_executor(), [self = shared_from_this(), keep = owner_.lock()] {
    self->write_posted_ = false;
    if (!self->closed_ && !self->writing_) self->write_next();
  });
}

void FramedSocket::flush() {
  if (closed_ || writing_ || queue_.empty()) return;
  write_next();  // the posted start then finds the write under way
}

void FramedSocket::write_next() {
  if (queue_.empty()) {
    writing_ = false;
    if (closing_ && !closed_) {
      boost::system::error_code ignored;
      socket_.shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
      finish();
    }
    return;
  }
  writing_ = true;
  // Every queued frame in one gathered write, each frame (header and body) whole and in order (§1: the
  // kernel drops a frame that stalls).
  const std::size_t count = std::min(queue_.size(), kMaxGather);
  std::vector<boost::asio::const_buffer> buffers;
  buffers.reserve(count);
  for (std::size_t i = 0; i < count; ++i) buffers.emplace_back(boost::asio::buffer(queue_[i]));
  ++writes_;
  boost::asio::async_write(
      socket_, buffers,
      [self = shared_from_this(), keep = owner_.lock(), count](boost::system::error_code ec, std::size_t) {
        if (self->closed_) return;
        if (ec) {
          if (ec == boost::asio::error::operation_aborted) return;
          self->fail(ec, "write failed: " + ec.message());
          return;
        }
        for (std::size_t i = 0; i < count; ++i) {
          self->queued_bytes_ -= self->queue_.front().size();
          self->queue_.pop_front();
        }
        self->frames_sent_ += count;
        self->write_next();
      });
}

void FramedSocket::close_after_writes() {
  if (closing_ || closed_) return;
  closing_ = true;
  if (!writing_) write_next();
}

void FramedSocket::close() {
  if (closed_) return;
  finish();
}

void FramedSocket::fail(boost::system::error_code ec, const std::string& what) {
  if (closed_) return;
  log_->warn("{}: {}", label_, what);
  if (handlers_.on_error) handlers_.on_error(ec, what);
  finish();
}

void FramedSocket::finish() {
  if (closed_) return;
  closed_ = true;
  closing_ = true;
  // The queue stays alive: a write in flight still references its front buffer until its handler runs.
  frame_timer_.cancel();
  boost::system::error_code ignored;
  socket_.close(ignored);
  boost::asio::post(socket_.get_executor(), [self = shared_from_this(), keep = owner_.lock()] {
    Handlers h = std::move(self->handlers_);  // drop the owner's captures: no reference cycles remain
    self->handlers_ = {};
    if (h.on_close) h.on_close();
  });
}

}  // namespace rcrs
