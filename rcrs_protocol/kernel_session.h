#pragma once
/// @file The kernel side of RCRS agent sessions, for test kernels (rcrs-protocol.md §5, §6): a loopback
/// listener and one KernelSession per accepted connection.
///
/// A session reads AKConnect and holds it for the owner, who answers with accept() (KAConnectOK) or reject()
/// (KAConnectError; the agent may then try again). It then waits for the matching AKAcknowledge, after which
/// the owner sends KASense with send_sense() and the session collects every command received, stamped with
/// its arrival order (a sequence number over all sessions of the listener) and time. shutdown() sends
/// Shutdown and closes once it is written.
///
/// The owner may use the callbacks, or poll (state(), pending_connect(), take_commands()) between
/// io_context runs. Malformed input on one connection (a bad frame, an undecodable message, a missing
/// component, a message out of protocol order) is reported through on_error with a reason, and that session
/// alone is closed. Commands whose AgentID is not the session's agent are dropped and counted (the real
/// kernel drops them too), unless KernelSessionOptions::keep_foreign_commands. No threads: everything runs on
/// the io_context given at creation.
///
/// Limits against hostile or broken peers (KernelSessionOptions, KernelListener::Options): a handshake deadline
/// (no AKConnect within it, or no AKAcknowledge within it after KAConnectOK: the session is dropped, so the
/// owner frees the slot), a cap on the bytes queued for a client that stops reading, an idle timeout on a frame
/// that has started but does not complete, a cap on open sessions (a connection beyond it gets
/// KAConnectError(request 0, "too many connections …") and is closed), and a timer back-off with a
/// rate-limited log line when accept fails (e.g. "Too many open files"), so the listener never spins.

#include <spdlog/logger.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/system/error_code.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rcrs_protocol/framed_socket.h"
#include "rcrs_protocol/messages.h"

namespace rcrs {

/// One command received by a session.
struct ReceivedCommand {
  std::uint64_t seq = 0;                            ///< Arrival order, over all sessions of one listener.
  std::chrono::steady_clock::time_point arrival{};  ///< When the frame was decoded.
  Message command{};                                ///< The command (an AK… command).
};

/// Settings shared by a listener and its sessions.
struct KernelSessionOptions {
  std::size_t max_frame = FrameDecoder::kDefaultMaxFrame;  ///< Largest accepted frame body.
  DecodeOptions decode{};                                  ///< Message decoder options.
  std::shared_ptr<spdlog::logger> logger{};                ///< Defaults to the null logger.
  /// Treat a frame with an unknown message URN as a violation (drop the agent) instead of ignoring it.
  bool reject_unknown_messages = false;
  /// Keep commands whose AgentID is not the session's agent (still counted in foreign_commands()) instead of
  /// dropping them, so the owner can apply its own filter.
  bool keep_foreign_commands = false;
  /// Deadline for AKConnect after the connection opens (and again after each KAConnectError), and for
  /// AKAcknowledge after KAConnectOK; a session that misses it is dropped (errc::timed_out). 0 = none. Test
  /// kernels use `kernel.startup.connect-time`.
  std::chrono::milliseconds handshake_timeout{0};
  /// Most bytes queued for a client that does not read (FramedSocket::Limits); beyond it the session is dropped
  /// (errc::no_buffer_space). One frame of any size is accepted into an empty queue. 0 = unbounded.
  std::size_t max_queued_bytes = std::size_t{16} << 20;
  /// Once a frame from the client has started, the longest wait for its next byte (errc::timed_out). 0 = none.
  std::chrono::milliseconds partial_frame_timeout{10000};
  /// Several agents on one connection, as the real kernel allows (rcrs-protocol.md §1): an AKConnect that the
  /// connection's sessions cannot take (each already has an agent, or one awaiting an answer) opens a new
  /// session on the same socket, handed to the listener's on_session like a new connection. The socket's
  /// messages go to the session they name: AKAcknowledge by request id, commands by agent id. False: a
  /// second AKConnect is a protocol violation (one agent per connection).
  bool several_agents = false;
};

/// The kernel's end of one agent connection.
class KernelSession : public std::enable_shared_from_this<KernelSession> {
 public:
  /// Where the session is in §6.
  enum class State {
    kAwaitingConnect,      ///< Waiting for AKConnect.
    kConnectPending,       ///< AKConnect received; the owner must accept() or reject().
    kAwaitingAcknowledge,  ///< KAConnectOK sent; waiting for AKAcknowledge.
    kRunning,              ///< Acknowledged: senses go out, commands are collected.
    kClosing,              ///< Shutdown (or a close) is being written.
    kClosed,               ///< Closed.
  };

  /// Optional callbacks (each gets the session).
  struct Handlers {
    std::function<void(KernelSession&, const AKConnect&)> on_connect{};  ///< Answer with accept()/reject().
    std::function<void(KernelSession&)> on_acknowledge{};                ///< The agent is now running.
    std::function<void(KernelSession&, const ReceivedCommand&)> on_command{};  ///< Also kept in commands().
    /// Malformed input or a protocol violation; the session is closed after this.
    std::function<void(KernelSession&, boost::system::error_code, const std::string& reason)> on_error{};
    std::function<void(KernelSession&)> on_close{};  ///< Closed, once.
  };

  /// Installs the callbacks (call from the listener's on_session, before any input is read).
  void set_handlers(Handlers handlers) { handlers_ = std::move(handlers); }

  /// The current state.
  State state() const { return state_; }
  /// The AKConnect awaiting an answer (kConnectPending), or the last one answered.
  const std::optional<AKConnect>& pending_connect() const { return connect_; }
  /// Accepts the pending AKConnect: sends KAConnectOK(request id, agent id, entities, config).
  void accept(EntityId agent_id, std::vector<Entity> entities, Config config);
  /// Rejects the pending AKConnect: sends KAConnectError(request id, reason); back to kAwaitingConnect.
  void reject(std::string reason);
  /// Sends one KASense (kRunning only; ignored otherwise, with a log line).
  void send_sense(KASense sense);
  /// Sends any message as is (for tests of odd kernels).
  void send(const Message& message);
  /// Sends pre-encoded bytes as one write (fault injection: split or corrupt frames).
  void send_frame(Bytes frame);
  /// Sends Shutdown; closes once it is written (with several agents on the socket: once every session of
  /// the socket has been shut down).
  void shutdown();
  /// Closes now (the connection: every agent on its socket).
  void close();

  /// Commands received so far and not yet taken, in arrival order.
  const std::vector<ReceivedCommand>& commands() const { return commands_; }
  /// Takes (and clears) the collected commands.
  std::vector<ReceivedCommand> take_commands();
  /// Takes the collected commands stamped `time`; others stay (use to collect "the commands of a step").
  std::vector<ReceivedCommand> take_commands(std::int32_t time);
  /// Commands dropped because their AgentID was not this session's agent.
  std::uint64_t foreign_commands() const { return foreign_commands_; }
  /// The accepted agent id (after accept()).
  std::optional<EntityId> agent_id() const { return agent_id_; }
  /// The session number within its listener (1, 2, … in accept order).
  std::uint64_t number() const { return number_; }
  /// "address:port" of the agent.
  const std::string& remote() const { return socket_->remote(); }
  /// Why the session was closed by the session itself ("" if closed normally or still open).
  const std::string& error() const { return error_; }

  /// Wraps an accepted socket (normally done by KernelListener).
  static std::shared_ptr<KernelSession> create(boost::asio::ip::tcp::socket socket, std::uint64_t number,
                                               std::shared_ptr<std::uint64_t> sequence,
                                               const KernelSessionOptions& options);
  /// Starts reading (normally done by KernelListener after its on_session callback).
  void start();

 private:
  KernelSession(boost::asio::ip::tcp::socket socket, std::uint64_t number,
                std::shared_ptr<std::uint64_t> sequence, const KernelSessionOptions& options);
  /// Another agent's session on `first`'s socket (KernelSessionOptions::several_agents).
  KernelSession(const KernelSession& first, std::uint64_t sibling);
  /// The sessions of one socket: the first reads it and routes each message to the session it names.
  struct Group;
  KernelSession& route(const Message& message);
  /// Shut down or closed (kClosing, kClosed).
  bool ending() const { return state_ == State::kClosing || state_ == State::kClosed; }
  /// Every session of the socket is ending: nothing more is read or written for any agent on it.
  bool socket_ending() const;
  std::shared_ptr<KernelSession> open_sibling();
  void on_frame(std::vector<std::uint8_t>& body);
  void on_message(Message message);
  void violation(boost::system::error_code ec, const std::string& reason);
  void finish();
  void arm_handshake_deadline();
  std::string who() const;

  std::shared_ptr<FramedSocket> socket_;
  std::uint64_t number_;
  std::shared_ptr<std::uint64_t> sequence_;
  KernelSessionOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  std::string label_;
  Handlers handlers_;
  State state_ = State::kAwaitingConnect;
  std::optional<AKConnect> connect_;
  std::optional<EntityId> agent_id_;
  std::vector<ReceivedCommand> commands_;
  std::uint64_t foreign_commands_ = 0;
  std::string error_;
  boost::asio::steady_timer handshake_timer_;
  std::uint64_t handshake_generation_ = 0;
  std::function<void()> on_finished_{};  // the listener's count of open sessions
  std::shared_ptr<Group> group_;         // the socket's sessions (this one first)
  bool first_ = true;                    // the session that reads the socket (the others are its siblings)
  friend class KernelListener;

 public:
  ~KernelSession();
  KernelSession(const KernelSession&) = delete;
  KernelSession& operator=(const KernelSession&) = delete;
};

/// Accepts agent connections on a (loopback) address.
class KernelListener : public std::enable_shared_from_this<KernelListener> {
 public:
  /// Listener options.
  struct Options {
    std::string address = "127.0.0.1";  ///< Address to bind.
    std::uint16_t port = 0;             ///< Port; 0 = an ephemeral port (see port()).
    KernelSessionOptions session{};     ///< Options of every session.
    /// Most sessions open at once; a connection beyond it gets KAConnectError(request 0, "too many
    /// connections …") and is closed. 0 = unlimited.
    std::size_t max_sessions = 0;
    /// When accept fails (e.g. out of file descriptors), the first retry waits this long, doubling up to
    /// accept_backoff_max; a success resets it.
    std::chrono::milliseconds accept_backoff_min{10};
    std::chrono::milliseconds accept_backoff_max{1000};  ///< Longest wait between failing accepts.
    /// At most one "accept failed" log line per this period (the others are counted in the next line).
    std::chrono::milliseconds accept_log_period{10000};
  };

  /// Binds and listens now; throws boost::system::system_error (naming address and port) on failure.
  static std::shared_ptr<KernelListener> create(boost::asio::io_context& io, Options options);
  /// The bound port.
  std::uint16_t port() const { return port_; }
  /// Starts accepting; `on_session` gets each new session before it reads anything (set its handlers there).
  void start(std::function<void(std::shared_ptr<KernelSession>)> on_session);
  /// Stops accepting (open sessions stay open).
  void close();
  /// Sessions accepted so far (refused connections not included).
  std::uint64_t accepted() const { return accepted_; }
  /// Sessions open now.
  std::size_t open_sessions() const { return open_; }
  /// Connections refused because max_sessions were open.
  std::uint64_t refused() const { return refused_; }
  /// Failed accepts so far.
  std::uint64_t accept_errors() const { return accept_errors_; }

 private:
  KernelListener(boost::asio::io_context& io, Options options);
  void accept_next();
  void on_accept_error(boost::system::error_code ec);
  void refuse(boost::asio::ip::tcp::socket socket);

  Options options_;
  std::shared_ptr<spdlog::logger> log_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::uint16_t port_ = 0;
  std::function<void(std::shared_ptr<KernelSession>)> on_session_{};
  std::shared_ptr<std::uint64_t> sequence_ = std::make_shared<std::uint64_t>(0);
  std::uint64_t accepted_ = 0;
  std::size_t open_ = 0;
  std::uint64_t refused_ = 0;
  std::uint64_t accept_errors_ = 0;
  boost::asio::steady_timer backoff_timer_;
  std::chrono::milliseconds backoff_{0};
  std::uint64_t errors_since_log_ = 0;
  std::chrono::steady_clock::time_point last_error_log_{};
  std::chrono::steady_clock::time_point last_refusal_log_{};
};

}  // namespace rcrs
