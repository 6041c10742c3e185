#include "simulator/kernel_connection.h"

#include "rcrs_protocol/logging.h"

namespace rcrs::kernel {

std::shared_ptr<KernelConnection> KernelConnection::create(boost::asio::ip::tcp::socket socket,
                                                           std::shared_ptr<std::uint64_t> sequence,
                                                           std::shared_ptr<spdlog::logger> logger) {
  return std::shared_ptr<KernelConnection>(
      new KernelConnection(std::move(socket), std::move(sequence), std::move(logger)));
}

KernelConnection::KernelConnection(boost::asio::ip::tcp::socket socket,
                                   std::shared_ptr<std::uint64_t> sequence,
                                   std::shared_ptr<spdlog::logger> logger)
    : sequence_(std::move(sequence)), log_(or_null_logger(std::move(logger))) {
  socket_ = FramedSocket::create(std::move(socket), FrameDecoder::kDefaultMaxFrame, log_, "kernel");
}

void KernelConnection::start(Handlers handlers) {
  handlers_ = std::move(handlers);
  FramedSocket::Handlers h;
  h.on_frame = [this](std::vector<std::uint8_t>& body) { on_frame(body); };
  h.on_error = [this](boost::system::error_code, const std::string& what) { violation(what); };
  h.on_close = [this] {
    state_ = State::kClosed;
    if (handlers_.on_close) handlers_.on_close(*this);
  };
  socket_->start(std::move(h), weak_from_this());
}

void KernelConnection::violation(const std::string& reason) {
  if (violated_ || state_ == State::kClosed) return;
  violated_ = true;
  if (handlers_.on_violation) handlers_.on_violation(*this, reason);
  socket_->close();
}

void KernelConnection::on_frame(std::vector<std::uint8_t>& body) {
  if (violated_ || state_ == State::kClosed) return;
  auto decoded = decode_body(body);
  if (!decoded) {
    violation(std::string(decode_status_name(decoded.status())) + ": " + decoded.error().what);
    return;
  }
  Message m = std::move(decoded).value();
  if (auto* c = std::get_if<AKConnect>(&m)) {
    if (state_ != State::kAwaitingConnect) {
      violation("AKConnect while already connected (one agent per connection)");
      return;
    }
    request_id_ = c->request_id;
    state_ = State::kConnectPending;
    if (handlers_.on_connect) handlers_.on_connect(*this, *c);
    return;
  }
  if (auto* a = std::get_if<AKAcknowledge>(&m)) {
    if (state_ != State::kAwaitingAcknowledge || a->request_id != request_id_ || a->agent_id != agent_) {
      violation("AKAcknowledge(request " + std::to_string(a->request_id) + ", agent " +
                std::to_string(a->agent_id) + ") does not match a KAConnectOK");
      return;
    }
    state_ = State::kRunning;
    if (handlers_.on_acknowledge) handlers_.on_acknowledge(*this);
    return;
  }
  if (!is_command(m)) {
    violation(std::string(message_name(m)) + " is not an agent → kernel message");
    return;
  }
  if (state_ != State::kRunning) {
    violation(std::string(message_name(m)) + " before the agent acknowledged");
    return;
  }
  commands_.push_back({(*sequence_)++, std::move(m)});
  if (handlers_.on_command) handlers_.on_command(*this, commands_.back());
}

void KernelConnection::accept(KAConnectOK ok) {
  if (state_ != State::kConnectPending) return;
  ok.request_id = request_id_;
  agent_ = ok.agent_id;
  state_ = State::kAwaitingAcknowledge;
  socket_->send_frame(encode_frame(ok));
}

void KernelConnection::reject(const std::string& reason) {
  if (state_ != State::kConnectPending) return;
  state_ = State::kAwaitingConnect;
  socket_->send_frame(encode_frame(KAConnectError{.request_id = request_id_, .reason = reason}));
}

void KernelConnection::send(const Message& m) {
  if (state_ == State::kRunning) socket_->send_frame(encode_frame(m));
}

void KernelConnection::shutdown() {
  if (state_ == State::kClosed) return;
  socket_->send_frame(encode_frame(Shutdown{}));
  socket_->close_after_writes();
}

void KernelConnection::close() {
  socket_->close();
}

std::vector<ArrivedCommand> KernelConnection::take_commands() {
  std::vector<ArrivedCommand> out;
  out.swap(commands_);
  return out;
}

}  // namespace rcrs::kernel
