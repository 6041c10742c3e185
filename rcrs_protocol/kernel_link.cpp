#include "rcrs_protocol/kernel_link.h"

#include <boost/asio/post.hpp>

#include "rcrs_protocol/logging.h"

namespace rcrs {

std::shared_ptr<InMemoryLink> InMemoryLink::create(boost::asio::io_context& io, Options options) {
  return std::shared_ptr<InMemoryLink>(new InMemoryLink(io, std::move(options)));
}

InMemoryLink::InMemoryLink(boost::asio::io_context& io, Options options)
    : io_(io), options_(std::move(options)), log_(or_null_logger(options_.logger)) {}

void InMemoryLink::set_handlers(LinkHandlers handlers) {
  handlers_ = std::move(handlers);
}

void InMemoryLink::run_in_context(std::function<void()> work) { boost::asio::post(io_, std::move(work)); }

void InMemoryLink::start() {
  if (open_ || closed_) return;
  open_ = true;
  boost::asio::post(io_, [self = shared_from_this()] {
    if (!self->closed_ && self->handlers_.on_open) self->handlers_.on_open();
  });
}

void InMemoryLink::send(const Message& message) {
  if (closed_) return;
  Message recorded = message;
  if (options_.through_bytes) {
    const Bytes frame = encode_frame(message);
    auto decoded = decode_frame(frame);
    if (!decoded) {
      log_->error("in-memory link: own message does not decode: {}", decoded.error().what);
      return;
    }
    recorded = std::move(decoded).value();
  }
  sent_.push_back(recorded);
  if (hook_) {
    boost::asio::post(io_, [self = shared_from_this(), m = std::move(recorded)] {
      if (self->hook_) self->hook_(m);
    });
  }
}

void InMemoryLink::close() {
  if (closed_) return;
  close_now();
}

std::vector<Message> InMemoryLink::take_sent() {
  std::vector<Message> out;
  out.swap(sent_);
  return out;
}

void InMemoryLink::deliver(const Message& message) {
  if (options_.through_bytes) {
    deliver_bytes(encode_frame(message));
    return;
  }
  boost::asio::post(io_,
                    [self = shared_from_this(), m = message]() mutable { self->deliver_now(std::move(m)); });
}

void InMemoryLink::deliver_bytes(std::span<const std::uint8_t> bytes) {
  boost::asio::post(io_, [self = shared_from_this(), data = Bytes(bytes.begin(), bytes.end())] {
    if (self->closed_) return;
    self->decoder_.feed(data);
    Bytes body;
    while (!self->closed_) {
      const auto st = self->decoder_.next(body);
      if (st == FrameDecoder::Status::kNeedMore) break;
      if (st == FrameDecoder::Status::kError) {
        if (self->handlers_.on_error) {
          self->handlers_.on_error(boost::system::errc::make_error_code(boost::system::errc::protocol_error),
                                   "bad frame: " + self->decoder_.error());
        }
        self->close_now();
        return;
      }
      auto decoded = decode_body(body);
      if (!decoded) {
        if (decoded.status() == DecodeStatus::kUnknownMessage) continue;
        if (self->handlers_.on_error) {
          self->handlers_.on_error(boost::system::errc::make_error_code(boost::system::errc::bad_message),
                                   decoded.error().what);
        }
        continue;
      }
      self->deliver_now(std::move(decoded).value());
    }
  });
}

void InMemoryLink::deliver_eof() {
  boost::asio::post(io_, [self = shared_from_this()] {
    if (!self->closed_) self->close_now();
  });
}

void InMemoryLink::deliver_now(Message message) {
  if (closed_) return;
  const bool shutdown = std::holds_alternative<Shutdown>(message);
  if (handlers_.on_message) handlers_.on_message(std::move(message));
  if (shutdown && options_.close_on_shutdown) close_now();
}

void InMemoryLink::close_now() {
  if (closed_) return;
  closed_ = true;
  open_ = false;
  boost::asio::post(io_, [self = shared_from_this()] {
    LinkHandlers h = std::move(self->handlers_);
    self->handlers_ = {};
    if (h.on_close) h.on_close();
  });
}

}  // namespace rcrs
