#include "rcrs_protocol/kernel_session.h"

#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>
#include <boost/system/system_error.hpp>
#include <vector>

#include "rcrs_protocol/logging.h"

namespace rcrs {

namespace {
boost::system::error_code bad_message() {
  return boost::system::errc::make_error_code(boost::system::errc::bad_message);
}
boost::system::error_code protocol_error() {
  return boost::system::errc::make_error_code(boost::system::errc::protocol_error);
}
boost::system::error_code timed_out() {
  return boost::system::errc::make_error_code(boost::system::errc::timed_out);
}

/// A connection refused at accept: writes its KAConnectError, shuts down its sending side, and discards what
/// the peer still sends until EOF or a short linger time, so the reply is not lost to a reset caused by
/// unread input.
struct RefusedConnection : std::enable_shared_from_this<RefusedConnection> {
  RefusedConnection(boost::asio::ip::tcp::socket s, Bytes frame)
      : socket(std::move(s)), timer(socket.get_executor()), reply(std::move(frame)), scratch(4096) {}
  void start() {
    timer.expires_after(std::chrono::seconds(2));
    timer.async_wait([self = shared_from_this()](boost::system::error_code ec) {
      if (!ec) self->close();
    });
    boost::asio::async_write(socket, boost::asio::buffer(reply),
                             [self = shared_from_this()](boost::system::error_code ec, std::size_t) {
                               if (ec) {
                                 self->close();
                                 return;
                               }
                               boost::system::error_code ignored;
                               self->socket.shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
                               self->drain();
                             });
  }
  void drain() {
    socket.async_read_some(boost::asio::buffer(scratch),
                           [self = shared_from_this()](boost::system::error_code ec, std::size_t) {
                             if (ec) {
                               self->close();
                               return;
                             }
                             self->drain();
                           });
  }
  void close() {
    boost::system::error_code ignored;
    timer.cancel();
    socket.close(ignored);
  }
  boost::asio::ip::tcp::socket socket;
  boost::asio::steady_timer timer;
  Bytes reply;
  std::vector<std::uint8_t> scratch;
};
}  // namespace

// ---- KernelSession
// -------------------------------------------------------------------------------------------

/// The sessions of one socket. The first session is kept alive by the socket's pending operations; its
/// siblings by this list, which is emptied when the socket closes (or the first session goes).
struct KernelSession::Group {
  std::vector<std::shared_ptr<KernelSession>> siblings;
  std::function<void(std::shared_ptr<KernelSession>)> on_session{};  // the listener's, for each sibling
  std::uint64_t opened = 0;                                          // siblings opened so far
  KernelSession* first = nullptr;                                    // the session that reads the socket
};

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
      label_("session " + std::to_string(number)),
      handshake_timer_(socket.get_executor()),
      group_(std::make_shared<Group>()) {
  group_->first = this;
  socket_ = FramedSocket::create(std::move(socket), options_.max_frame, log_, label_);
  socket_->set_limits(FramedSocket::Limits{options_.max_queued_bytes, options_.partial_frame_timeout});
}

KernelSession::KernelSession(const KernelSession& first, std::uint64_t sibling)
    : socket_(first.socket_),
      number_(first.number_),
      sequence_(first.sequence_),
      options_(first.options_),
      log_(first.log_),
      label_(first.label_ + "." + std::to_string(sibling)),
      handshake_timer_(first.socket_->executor()),
      group_(first.group_),
      first_(false) {}

KernelSession::~KernelSession() {
  // The first session goes with its socket: so do its siblings (breaks the group's references to them).
  if (first_ && group_) {
    group_->first = nullptr;
    group_->siblings.clear();
  }
}

std::shared_ptr<KernelSession> KernelSession::open_sibling() {
  auto s = std::shared_ptr<KernelSession>(new KernelSession(*this, ++group_->opened));
  group_->siblings.push_back(s);
  log_->info("{}: another agent on the connection of session {}", s->label_, number_);
  if (group_->on_session) group_->on_session(s);
  return s;
}

KernelSession& KernelSession::route(const Message& message) {
  if (!options_.several_agents) return *this;
  std::vector<KernelSession*> all{this};
  for (const auto& s : group_->siblings) all.push_back(s.get());
  if (std::holds_alternative<AKConnect>(message)) {
    for (KernelSession* s : all) {
      if (s->state_ == State::kAwaitingConnect) return *s;
    }
    return *open_sibling();
  }
  if (const auto* a = std::get_if<AKAcknowledge>(&message)) {
    for (KernelSession* s : all) {
      if (s->state_ == State::kAwaitingAcknowledge && s->connect_ &&
          s->connect_->request_id == a->request_id) {
        return *s;
      }
    }
    return *this;
  }
  if (is_command(message)) {
    const auto from = agent_id_of(message);
    for (KernelSession* s : all) {
      if (!s->ending() && from && s->agent_id_ == *from) return *s;
    }
  }
  return *this;  // the first session's rules decide (a foreign command, a violation)
}

std::string KernelSession::who() const {
  if (agent_id_) return "agent " + std::to_string(*agent_id_);
  return "connection from " + socket_->remote() + " (no agent yet)";
}

void KernelSession::arm_handshake_deadline() {
  ++handshake_generation_;
  handshake_timer_.cancel();
  if (options_.handshake_timeout.count() <= 0) return;
  if (state_ != State::kAwaitingConnect && state_ != State::kAwaitingAcknowledge) return;
  handshake_timer_.expires_after(options_.handshake_timeout);
  handshake_timer_.async_wait(
      [weak = weak_from_this(), gen = handshake_generation_](boost::system::error_code ec) {
        auto self = weak.lock();
        if (ec || !self || gen != self->handshake_generation_) return;
        const auto ms = std::to_string(self->options_.handshake_timeout.count());
        if (self->state_ == State::kAwaitingConnect) {
          self->violation(timed_out(), "no AKConnect within " + ms + " ms (kernel.startup.connect-time)");
        } else if (self->state_ == State::kAwaitingAcknowledge) {
          self->violation(timed_out(), "no AKAcknowledge within " + ms + " ms of KAConnectOK (request " +
                                           std::to_string(self->connect_->request_id) +
                                           "; kernel.startup.connect-time): the slot is freed");
        }
      });
}

void KernelSession::start() {
  FramedSocket::Handlers h;
  // The socket's pending operations keep the session alive while the connection is open (owner below), so
  // the handlers may use `this`.
  h.on_frame = [this](std::vector<std::uint8_t>& body) { on_frame(body); };
  h.on_error = [this](boost::system::error_code ec, const std::string& what) {
    const std::string text = who() + ": " + what;  // names the agent, or the connection when none yet
    if (error_.empty()) error_ = text;
    if (handlers_.on_error) handlers_.on_error(*this, ec, text);
  };
  h.on_close = [this] { finish(); };
  log_->info("{}: connection from {}", label_, socket_->remote());
  socket_->start(std::move(h), weak_from_this());
  arm_handshake_deadline();
}

bool KernelSession::socket_ending() const {
  if (group_->first != nullptr && !group_->first->ending()) return false;
  for (const auto& sib : group_->siblings) {
    if (!sib->ending()) return false;
  }
  return true;
}

void KernelSession::on_frame(std::vector<std::uint8_t>& body) {
  // After a violation or the last agent's Shutdown nothing more is read: frames already buffered must not
  // report (and so count) a second violation for the same connection. With several agents on the socket the
  // first one's Shutdown leaves the others' frames to read.
  if (socket_ending()) return;
  auto decoded = decode_body(body, options_.decode);
  if (!decoded) {
    if (decoded.status() == DecodeStatus::kUnknownMessage && !options_.reject_unknown_messages) {
      log_->warn("{}: ignoring {}", label_, decoded.error().what);
      return;
    }
    violation(bad_message(), decoded.error().what);
    return;
  }
  Message message = std::move(decoded).value();
  route(message).on_message(std::move(message));
}

void KernelSession::on_message(Message message) {
  if (ending()) return;
  if (auto* c = std::get_if<AKConnect>(&message)) {
    if (state_ != State::kAwaitingConnect) {
      const std::string req = std::to_string(c->request_id);
      const std::string first = std::to_string(connect_->request_id);
      if (state_ == State::kConnectPending) {
        violation(protocol_error(), "a second AKConnect (request " + req + ") while request " + first +
                                        " awaits the kernel's answer (one agent per connection)");
      } else if (state_ == State::kAwaitingAcknowledge) {
        violation(protocol_error(), "a second AKConnect (request " + req + ") while KAConnectOK for request " +
                                        first + " awaits acknowledgement (one agent per connection)");
      } else {
        violation(protocol_error(), "AKConnect (request " + req +
                                        ") after the agent is connected (one agent per connection)");
      }
      return;
    }
    ++handshake_generation_;  // the owner answers now; no deadline while it decides
    handshake_timer_.cancel();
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
    ++handshake_generation_;
    handshake_timer_.cancel();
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
  arm_handshake_deadline();
}

void KernelSession::reject(std::string reason) {
  if (state_ != State::kConnectPending) {
    log_->warn("{}: reject() without a pending AKConnect ignored", label_);
    return;
  }
  state_ = State::kAwaitingConnect;
  log_->info("{}: KAConnectError request {}: {}", label_, connect_->request_id, reason);
  socket_->send_frame(encode_frame(KAConnectError{connect_->request_id, std::move(reason)}));
  arm_handshake_deadline();
}

void KernelSession::send_sense(KASense sense) {
  if (state_ != State::kRunning) {
    log_->warn("{}: KASense t {} not sent: agent not running", label_, sense.time);
    return;
  }
  socket_->send_frame(encode_frame(sense));
}

void KernelSession::send(const Message& message) {
  if (ending()) return;
  socket_->send_frame(encode_frame(message));
}

void KernelSession::send_frame(Bytes frame) {
  if (ending()) return;
  socket_->send_frame(std::move(frame));
}

void KernelSession::shutdown() {
  if (ending()) return;
  socket_->send_frame(encode_frame(Shutdown{}));
  state_ = State::kClosing;
  log_->info("{}: Shutdown sent", label_);
  if (socket_ending()) socket_->close_after_writes();  // the socket closes with its last agent's Shutdown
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
  const std::string text = who() + ": " + reason;
  log_->warn("{}: dropping connection: {}", label_, text);
  if (error_.empty()) error_ = text;
  if (handlers_.on_error) handlers_.on_error(*this, ec, text);
  close();
}

void KernelSession::finish() {
  if (state_ == State::kClosed) return;
  state_ = State::kClosed;
  ++handshake_generation_;
  handshake_timer_.cancel();
  log_->info("{}: closed", label_);
  if (auto f = std::move(on_finished_)) f();
  on_finished_ = {};
  Handlers h = std::move(handlers_);
  handlers_ = {};
  if (h.on_close) h.on_close(*this);
  if (first_) {
    // The socket is closed: every agent on it is gone.
    auto siblings = std::move(group_->siblings);
    group_->siblings.clear();
    for (const auto& sib : siblings) sib->finish();
  }
}

// ---- KernelListener
// ------------------------------------------------------------------------------------------

std::shared_ptr<KernelListener> KernelListener::create(boost::asio::io_context& io, Options options) {
  return std::shared_ptr<KernelListener>(new KernelListener(io, std::move(options)));
}

KernelListener::KernelListener(boost::asio::io_context& io, Options options)
    : options_(std::move(options)),
      log_(or_null_logger(options_.session.logger)),
      acceptor_(io),
      backoff_timer_(io) {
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
          self->on_accept_error(ec);  // retries after a back-off, never at once
          return;
        }
        if (self->backoff_.count() > 0) {
          self->log_->debug("kernel listener: accept works again ({} failure(s) so far)", self->accept_errors_);
          self->backoff_ = std::chrono::milliseconds(0);
        }
        if (self->options_.max_sessions > 0 && self->open_ >= self->options_.max_sessions) {
          self->refuse(std::move(s));
        } else {
          auto session =
              KernelSession::create(std::move(s), ++self->accepted_, self->sequence_, self->options_.session);
          if (self->options_.session.several_agents) session->group_->on_session = self->on_session_;
          ++self->open_;
          session->on_finished_ = [weak = std::weak_ptr<KernelListener>(self)] {
            if (auto l = weak.lock(); l && l->open_ > 0) --l->open_;
          };
          if (self->on_session_) self->on_session_(session);
          session->start();
        }
        self->accept_next();
      });
}

void KernelListener::on_accept_error(boost::system::error_code ec) {
  ++accept_errors_;
  backoff_ = backoff_.count() == 0 ? options_.accept_backoff_min
                                   : std::min(2 * backoff_, options_.accept_backoff_max);
  if (backoff_.count() <= 0) backoff_ = std::chrono::milliseconds(1);
  const auto now = std::chrono::steady_clock::now();
  if (last_error_log_ == std::chrono::steady_clock::time_point{} ||
      now - last_error_log_ >= options_.accept_log_period) {
    log_->warn(
        "kernel listener: accept failed: {} ({} session(s) open; {} more failure(s) since the last such line); "
        "retrying in {} ms, backing off up to {} ms",
        ec.message(), open_, errors_since_log_, backoff_.count(), options_.accept_backoff_max.count());
    last_error_log_ = now;
    errors_since_log_ = 0;
  } else {
    ++errors_since_log_;
  }
  backoff_timer_.expires_after(backoff_);
  backoff_timer_.async_wait([weak = weak_from_this()](boost::system::error_code tec) {
    auto self = weak.lock();
    if (tec || !self) return;
    self->accept_next();
  });
}

void KernelListener::refuse(boost::asio::ip::tcp::socket socket) {
  ++refused_;
  boost::system::error_code ec;
  const auto ep = socket.remote_endpoint(ec);
  const std::string from = ec ? std::string("?") : ep.address().to_string() + ":" + std::to_string(ep.port());
  const std::string reason = "too many connections: " + std::to_string(open_) + " open (limit " +
                             std::to_string(options_.max_sessions) + ")";
  const auto now = std::chrono::steady_clock::now();
  if (last_refusal_log_ == std::chrono::steady_clock::time_point{} ||
      now - last_refusal_log_ >= options_.accept_log_period) {
    log_->warn("kernel listener: refused {}: {} ({} refused in all)", from, reason, refused_);
    last_refusal_log_ = now;
  }
  std::make_shared<RefusedConnection>(std::move(socket), encode_frame(KAConnectError{0, reason}))->start();
}

void KernelListener::close() {
  boost::system::error_code ignored;
  backoff_timer_.cancel();
  acceptor_.close(ignored);
}

}  // namespace rcrs
