#include "rcrs_protocol/kernel_session.h"

#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <boost/system/system_error.hpp>

#include "rcrs_protocol/logging.h"

namespace rcrs {

namespace {
boost::system::error_code bad_message() {
  return boost::system::errc::make_error_code(boost::system::errc::bad_message);
}
boost::system::error_code protocol_error() {
  return boost::system::errc::make_error_code(boost::system::errc::protocol_error);
}
}  // namespace

// ---- KernelSession
// -------------------------------------------------------------------------------------------

std::shared_ptr<KernelSession> KernelSession::create(boost::asio::ip::tcp::socket socket,
                                                     std::uint64_t number,
                                                     std::shared_ptr<std::uint64_t> sequence,
                                                     const KernelSessionOptions& options) {
  return std::shared_ptr<KernelSession>(
      new KernelSession(std::move(socket), number, std::move(sequence), options));
}

KernelSession::KernelSession(boost::asio::ip::tcp::socket socket, std::uint64_t number,
                             std::shared_ptr<std::uint64_t> sequence, const KernelSessionOptions& options)
    : number_(number),
      sequence_(sequence ? std::move(sequence) : std::make_shared<std::uint64_t>(0)),
      options_(options),
      log_(or_null_logger(options.logger)),
      label_("session " + std::to_string(number)) {
  socket_ = FramedSocket::create(std::move(socket), options_.max_frame, log_, label_);
}

void KernelSession::start() {
  FramedSocket::Handlers h;
  // The socket's pending operations keep the session alive while the connection is open (owner below), so
  // the handlers may use `this`.
  h.on_frame = [this](std::vector<std::uint8_t>& body) { on_frame(body); };
  h.on_error = [this](boost::system::error_code ec, const std::string& what) {
    if (error_.empty()) error_ = what;
    if (handlers_.on_error) handlers_.on_error(*this, ec, what);
  };
  h.on_close = [this] { finish(); };
  log_->info("{}: agent connected from {}", label_, socket_->remote());
  socket_->start(std::move(h), weak_from_this());
}

void KernelSession::on_frame(std::vector<std::uint8_t>& body) {
  // After a violation or Shutdown nothing more is read: frames already buffered must not report (and so
  // count) a second violation for the same connection.
  if (state_ == State::kClosing || state_ == State::kClosed) return;
  auto decoded = decode_body(body, options_.decode);
  if (!decoded) {
    if (decoded.status() == DecodeStatus::kUnknownMessage && !options_.reject_unknown_messages) {
      log_->warn("{}: ignoring {}", label_, decoded.error().what);
      return;
    }
    violation(bad_message(), decoded.error().what);
    return;
  }
  on_message(std::move(decoded).value());
}

void KernelSession::on_message(Message message) {
  if (state_ == State::kClosing || state_ == State::kClosed) return;
  if (auto* c = std::get_if<AKConnect>(&message)) {
    if (state_ != State::kAwaitingConnect) {
      violation(protocol_error(), "AKConnect received while " +
                                      std::string(state_ == State::kConnectPending ? "another is pending"
                                                                                   : "already connected") +
                                      " (one agent per connection)");
      return;
    }
    log_->info("{}: AKConnect request {} name '{}' ({} types)", label_, c->request_id, c->name,
               c->requested_entity_types.size());
    connect_ = *c;
    state_ = State::kConnectPending;
    if (handlers_.on_connect) handlers_.on_connect(*this, *connect_);
    return;
  }
  if (auto* a = std::get_if<AKAcknowledge>(&message)) {
    if (state_ != State::kAwaitingAcknowledge) {
      violation(protocol_error(), "AKAcknowledge received without a KAConnectOK");
      return;
    }
    if (a->request_id != connect_->request_id || a->agent_id != *agent_id_) {
      violation(protocol_error(), "AKAcknowledge(request " + std::to_string(a->request_id) + ", agent " +
                                      std::to_string(a->agent_id) + ") does not match KAConnectOK(request " +
                                      std::to_string(connect_->request_id) + ", agent " +
                                      std::to_string(*agent_id_) + ")");
      return;
    }
    state_ = State::kRunning;
    log_->info("{}: agent {} acknowledged", label_, *agent_id_);
    if (handlers_.on_acknowledge) handlers_.on_acknowledge(*this);
    return;
  }
  if (is_command(message)) {
    if (state_ != State::kRunning) {
      violation(protocol_error(),
                std::string(message_name(message)) + " received before the agent acknowledged");
      return;
    }
    const auto from = agent_id_of(message);
    if (!from || *from != *agent_id_) {
      ++foreign_commands_;
      log_->warn("{}: agent {}: {} with AgentID {} {}", label_, *agent_id_, message_name(message),
                 from ? *from : 0, options_.keep_foreign_commands ? "kept" : "dropped");
      if (!options_.keep_foreign_commands) return;
    }
    ReceivedCommand rc{(*sequence_)++, std::chrono::steady_clock::now(), std::move(message)};
    log_->debug("{}: agent {} t {}: {}", label_, *agent_id_, time_of(rc.command).value_or(0),
                message_name(rc.command));
    commands_.push_back(std::move(rc));
    if (handlers_.on_command) handlers_.on_command(*this, commands_.back());
    return;
  }
  violation(protocol_error(), std::string(message_name(message)) + " is not an agent → kernel message");
}

void KernelSession::accept(EntityId agent_id, std::vector<Entity> entities, Config config) {
  if (state_ != State::kConnectPending) {
    log_->warn("{}: accept() without a pending AKConnect ignored", label_);
    return;
  }
  agent_id_ = agent_id;
  state_ = State::kAwaitingAcknowledge;
  log_->info("{}: KAConnectOK request {} agent {} ({} entities, {} config keys)", label_,
             connect_->request_id, agent_id, entities.size(), config.size());
  socket_->send_frame(
      encode_frame(KAConnectOK{connect_->request_id, agent_id, std::move(entities), std::move(config)}));
}

void KernelSession::reject(std::string reason) {
  if (state_ != State::kConnectPending) {
    log_->warn("{}: reject() without a pending AKConnect ignored", label_);
    return;
  }
  state_ = State::kAwaitingConnect;
  log_->info("{}: KAConnectError request {}: {}", label_, connect_->request_id, reason);
  socket_->send_frame(encode_frame(KAConnectError{connect_->request_id, std::move(reason)}));
}

void KernelSession::send_sense(KASense sense) {
  if (state_ != State::kRunning) {
    log_->warn("{}: KASense t {} not sent: agent not running", label_, sense.time);
    return;
  }
  socket_->send_frame(encode_frame(sense));
}

void KernelSession::send(const Message& message) {
  if (state_ == State::kClosing || state_ == State::kClosed) return;
  socket_->send_frame(encode_frame(message));
}

void KernelSession::send_frame(Bytes frame) {
  if (state_ == State::kClosing || state_ == State::kClosed) return;
  socket_->send_frame(std::move(frame));
}

void KernelSession::shutdown() {
  if (state_ == State::kClosing || state_ == State::kClosed) return;
  socket_->send_frame(encode_frame(Shutdown{}));
  state_ = State::kClosing;
  log_->info("{}: Shutdown sent", label_);
  socket_->close_after_writes();
}

void KernelSession::close() {
  if (state_ == State::kClosed) return;
  state_ = State::kClosing;
  socket_->close();
}

std::vector<ReceivedCommand> KernelSession::take_commands() {
  std::vector<ReceivedCommand> out;
  out.swap(commands_);
  return out;
}

std::vector<ReceivedCommand> KernelSession::take_commands(std::int32_t time) {
  std::vector<ReceivedCommand> out;
  std::vector<ReceivedCommand> keep;
  for (auto& c : commands_) (time_of(c.command) == time ? out : keep).push_back(std::move(c));
  commands_.swap(keep);
  return out;
}

void KernelSession::violation(boost::system::error_code ec, const std::string& reason) {
  const std::string text =
      "agent " + (agent_id_ ? std::to_string(*agent_id_) : std::string("?")) + ": " + reason;
  log_->warn("{}: dropping connection: {}", label_, text);
  if (error_.empty()) error_ = text;
  if (handlers_.on_error) handlers_.on_error(*this, ec, text);
  close();
}

void KernelSession::finish() {
  if (state_ == State::kClosed) return;
  state_ = State::kClosed;
  log_->info("{}: closed", label_);
  Handlers h = std::move(handlers_);
  handlers_ = {};
  if (h.on_close) h.on_close(*this);
}

// ---- KernelListener
// ------------------------------------------------------------------------------------------

std::shared_ptr<KernelListener> KernelListener::create(boost::asio::io_context& io, Options options) {
  return std::shared_ptr<KernelListener>(new KernelListener(io, std::move(options)));
}

KernelListener::KernelListener(boost::asio::io_context& io, Options options)
    : options_(std::move(options)), log_(or_null_logger(options_.session.logger)), acceptor_(io) {
  const std::string where = options_.address + ":" + std::to_string(options_.port);
  try {
    const auto address = boost::asio::ip::make_address(options_.address);
    const boost::asio::ip::tcp::endpoint ep(address, options_.port);
    acceptor_.open(ep.protocol());
    acceptor_.set_option(boost::asio::ip::tcp::acceptor::reuse_address(true));
    acceptor_.bind(ep);
    acceptor_.listen();
    port_ = acceptor_.local_endpoint().port();
  } catch (const boost::system::system_error& e) {
    throw boost::system::system_error(e.code(), "kernel listener on " + where);
  }
  log_->info("kernel listener on {}:{}", options_.address, port_);
}

void KernelListener::start(std::function<void(std::shared_ptr<KernelSession>)> on_session) {
  on_session_ = std::move(on_session);
  accept_next();
}

void KernelListener::accept_next() {
  if (!acceptor_.is_open()) return;
  acceptor_.async_accept(
      [self = shared_from_this()](boost::system::error_code ec, boost::asio::ip::tcp::socket s) {
        if (ec == boost::asio::error::operation_aborted || !self->acceptor_.is_open()) return;
        if (ec) {
          self->log_->warn("kernel listener: accept failed: {}", ec.message());
        } else {
          auto session =
              KernelSession::create(std::move(s), ++self->accepted_, self->sequence_, self->options_.session);
          if (self->on_session_) self->on_session_(session);
          session->start();
        }
        self->accept_next();
      });
}

void KernelListener::close() {
  boost::system::error_code ignored;
  acceptor_.close(ignored);
}

}  // namespace rcrs
