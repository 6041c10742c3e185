#pragma once
/// @file The mini kernel's end of one agent connection, over the protocol library's FramedSocket: AKConnect →
/// (owner answers) KAConnectOK / KAConnectError → AKAcknowledge → senses out, commands in (§5, §6). Unlike
/// the library's KernelSession it treats an unknown message URN as a violation too (the issue asks the mini
/// kernel to drop such an agent), and it hands every command to the owner unfiltered, so the engine counts
/// commands carrying a foreign AgentID. Any violation closes this connection alone, with a reason.

#include <spdlog/logger.h>

#include <boost/asio/ip/tcp.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rcrs_protocol/framed_socket.h"
#include "rcrs_protocol/messages.h"

namespace rcrs::kernel {

/// One command as received, with its arrival number over all connections of a server.
struct ArrivedCommand {
  std::uint64_t seq = 0;  ///< Arrival order.
  Message command;        ///< The decoded command.
};

/// One agent connection on the kernel side.
class KernelConnection : public std::enable_shared_from_this<KernelConnection> {
 public:
  /// Where the connection is in §6.
  enum class State { kAwaitingConnect, kConnectPending, kAwaitingAcknowledge, kRunning, kClosed };

  /// The owner's callbacks.
  struct Handlers {
    std::function<void(KernelConnection&, const AKConnect&)> on_connect;  ///< Answer with accept()/reject().
    std::function<void(KernelConnection&)> on_acknowledge;                ///< Now running.
    std::function<void(KernelConnection&, const ArrivedCommand&)> on_command;  ///< Also kept for take().
    std::function<void(KernelConnection&, const std::string& reason)> on_violation;  ///< Then closed.
    std::function<void(KernelConnection&)> on_close;                                 ///< Closed, once.
  };

  /// Wraps an accepted socket; `sequence` numbers commands over all connections.
  static std::shared_ptr<KernelConnection> create(boost::asio::ip::tcp::socket socket,
                                                  std::shared_ptr<std::uint64_t> sequence,
                                                  std::shared_ptr<spdlog::logger> logger);
  /// Installs the handlers and starts reading.
  void start(Handlers handlers);
  /// Sends KAConnectOK for the pending AKConnect.
  void accept(KAConnectOK ok);
  /// Sends KAConnectError for the pending AKConnect; the agent may try again.
  void reject(const std::string& reason);
  /// Sends one message (KASense) when running.
  void send(const Message& m);
  /// Sends Shutdown and closes after writing.
  void shutdown();
  /// Closes now.
  void close();
  /// Takes the commands received so far.
  std::vector<ArrivedCommand> take_commands();
  /// The state.
  State state() const { return state_; }
  /// The accepted agent id, 0 before accept().
  EntityId agent() const { return agent_; }
  /// The peer's address.
  const std::string& remote() const { return socket_->remote(); }

 private:
  KernelConnection(boost::asio::ip::tcp::socket socket, std::shared_ptr<std::uint64_t> sequence,
                   std::shared_ptr<spdlog::logger> logger);
  void on_frame(std::vector<std::uint8_t>& body);
  void violation(const std::string& reason);

  std::shared_ptr<FramedSocket> socket_;
  std::shared_ptr<std::uint64_t> sequence_;
  std::shared_ptr<spdlog::logger> log_;
  Handlers handlers_;
  State state_ = State::kAwaitingConnect;
  std::int32_t request_id_ = 0;
  EntityId agent_ = 0;
  std::vector<ArrivedCommand> commands_;
  bool violated_ = false;
};

}  // namespace rcrs::kernel
