#include "rcrs_protocol/connection.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>

#include "rcrs_protocol/logging.h"

namespace rcrs {

namespace {
/// Buffers above this size are released after use rather than kept as spare capacity.
constexpr std::size_t kKeepCapacity = std::size_t{64} << 10;
}  // namespace

std::shared_ptr<Connection> Connection::create(boost::asio::io_context& io, Options options) {
  return std::shared_ptr<Connection>(new Connection(io, std::move(options)));
}

Connection::Connection(boost::asio::io_context& io, Options options)
    : strand_(boost::asio::make_strand(io)), options_(std::move(options)), log_(or_null_logger(options_.logger)) {}

void Connection::run_in_context(std::function<void()> work) { boost::asio::post(strand_, std::move(work)); }

Connection::~Connection() {
  if (socket_) socket_->close();
  if (connecting_) {
    boost::system::error_code ignored;
    connecting_->close(ignored);
  }
}

void Connection::set_handlers(LinkHandlers handlers) {
  handlers_ = std::move(handlers);
}

void Connection::start() {
  if (started_ || closed_) return;
  started_ = true;
  resolver_ = std::make_shared<boost::asio::ip::tcp::resolver>(strand_);
  log_->debug("{}: connecting to {}:{}", options_.label, options_.host, options_.port);
  resolver_->async_resolve(
      options_.host, std::to_string(options_.port),
      [self = shared_from_this()](boost::system::error_code ec,
                                  boost::asio::ip::tcp::resolver::results_type results) {
        if (self->closed_ || ec == boost::asio::error::operation_aborted) return;
        if (ec) {
          self->report(ec, "cannot resolve " + self->options_.host + ": " + ec.message());
          self->finish();
          return;
        }
        self->connecting_ = std::make_shared<boost::asio::ip::tcp::socket>(self->strand_);
        boost::asio::async_connect(
            *self->connecting_, results,
            [self](boost::system::error_code ec2, const boost::asio::ip::tcp::endpoint&) {
              if (self->closed_ || ec2 == boost::asio::error::operation_aborted) return;
              if (ec2) {
                self->report(ec2, "cannot connect to " + self->options_.host + ":" +
                                      std::to_string(self->options_.port) + ": " + ec2.message());
                self->finish();
                return;
              }
              auto sock = std::move(*self->connecting_);
              self->connecting_.reset();
              self->on_connected(std::move(sock));
            });
      });
}

void Connection::on_connected(boost::asio::ip::tcp::socket socket) {
  socket_ = FramedSocket::create(std::move(socket), options_.max_frame, log_, options_.label);
  std::weak_ptr<Connection> weak = shared_from_this();
  FramedSocket::Handlers h;
  h.on_frame = [weak](std::vector<std::uint8_t>& body) {
    if (auto self = weak.lock()) self->on_frame(body);
  };
  h.on_error = [weak](boost::system::error_code ec, const std::string& what) {
    if (auto self = weak.lock()) self->report(ec, what);
  };
  h.on_close = [weak] {
    if (auto self = weak.lock()) self->finish();
  };
  socket_->start(std::move(h));
  log_->info("{}: connected to {}", options_.label, socket_->remote());
  for (auto& frame : pending_) socket_->send_frame(std::move(frame));
  pending_.clear();
  if (handlers_.on_open) handlers_.on_open();
}

void Connection::on_frame(std::vector<std::uint8_t>& body) {
  auto decoded = decode_body(body, options_.decode);
  const std::size_t body_size = body.size();
  // The encoded bytes are not needed once decoded: free them before the agent builds its world from the
  // message (for a big KAConnectOK they are a large share of the peak).
  if (body.capacity() > kKeepCapacity) std::vector<std::uint8_t>().swap(body);
  if (!decoded) {
    if (decoded.status() == DecodeStatus::kUnknownMessage) {
      log_->debug("{}: ignoring {}", options_.label, decoded.error().what);
      return;
    }
    log_->warn("{}: undecodable frame of {} bytes skipped: {}", options_.label, body_size,
               decoded.error().what);
    report(boost::system::errc::make_error_code(boost::system::errc::bad_message), decoded.error().what);
    return;
  }
  const bool shutdown = std::holds_alternative<Shutdown>(*decoded);
  if (handlers_.on_message) handlers_.on_message(std::move(decoded).value());
  if (shutdown && options_.close_on_shutdown) {
    log_->info("{}: Shutdown received, closing", options_.label);
    if (socket_) socket_->close_after_writes();
  }
}

void Connection::send(const Message& message) {
  send_frame(encode_frame(message));
}

void Connection::flush() {
  if (!closed_ && socket_) socket_->flush();
}

void Connection::send_frame(Bytes frame) {
  if (closed_) {
    log_->debug("{}: send after close ignored", options_.label);
    return;
  }
  if (socket_) {
    socket_->send_frame(std::move(frame));
  } else {
    pending_.push_back(std::move(frame));
  }
}

void Connection::close() {
  if (closed_) return;
  if (socket_) {
    socket_->close();  // its on_close calls finish()
    return;
  }
  finish();
}

void Connection::report(boost::system::error_code ec, const std::string& what) {
  if (handlers_.on_error) handlers_.on_error(ec, what);
}

void Connection::finish() {
  if (closed_) return;
  closed_ = true;
  boost::system::error_code ignored;
  if (resolver_) resolver_->cancel();
  if (connecting_) connecting_->close(ignored);
  if (socket_) socket_->close();
  pending_.clear();
  boost::asio::post(strand_, [self = shared_from_this()] {
    LinkHandlers h = std::move(self->handlers_);
    self->handlers_ = {};
    if (h.on_close) h.on_close();
  });
}

}  // namespace rcrs
