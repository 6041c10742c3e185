#pragma once
/// @file Helpers for integration tests against the mini kernel: a kernel run in a background thread on an
/// ephemeral port, and a blocking scripted client speaking raw frames (the protocol library's codec).

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "rcrs_protocol/messages.h"
#include "mini_kernel/kernel_engine.h"
#include "mini_kernel/kernel_server.h"

namespace rcrs::kernel::test {

/// The shared RCRS test map folder (skip the test when absent).
inline std::filesystem::path shared_test_map() {
  return std::filesystem::path(RCRS_SHARED_DIR) / "rcrs-maps/test/map";
}

/// A temporary map folder: a symlink to an existing map.gml plus a scenario written by the test.
class TempMap {
 public:
  /// Links `gml` and writes `scenario_xml` into a fresh folder under the temp directory.
  TempMap(const std::filesystem::path& gml, const std::string& scenario_xml) {
    static int counter = 0;
    dir_ = std::filesystem::temp_directory_path() /
           ("rcrs-kernel-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::filesystem::create_symlink(std::filesystem::absolute(gml), dir_ / "map.gml");
    std::ofstream(dir_ / "scenario.xml") << scenario_xml;
  }
  ~TempMap() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  /// The folder.
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

/// map::Scenario XML from the given entries (e.g. `<scenario:firebrigade scenario:location="256"/>`).
inline std::string scenario_xml(const std::string& entries) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<scenario:scenario "
         "xmlns:scenario=\"urn:roborescue:map:scenario\">\n" +
         entries + "</scenario:scenario>\n";
}

/// A kernel (engine + server) running in a background thread on an ephemeral loopback port.
class KernelRun {
 public:
  /// Loads `map_dir` with `config` and starts serving; `fast` and the steps come from `options`.
  KernelRun(const std::filesystem::path& map_dir, KernelConfig config, ServerOptions options)
      : engine_(load_kernel_scenario(map_dir, config), config) {
    options.port = 0;
    options.steps = static_cast<int>(config.get_int("kernel.timesteps", 10));
    options.think_time_ms = static_cast<int>(config.get_int("kernel.agents.think-time", 1000));
    options.connect_time_ms = static_cast<int>(config.get_int("kernel.startup.connect-time", 10000));
    server_ = std::make_unique<KernelServer>(engine_, options);
    thread_ = std::thread([this] { summary_ = server_->run(); });
  }
  ~KernelRun() {
    if (thread_.joinable()) thread_.join();
  }
  /// The port to connect to.
  std::uint16_t port() const { return server_->port(); }
  /// Waits for the run to end and returns its summary.
  const RunSummary& wait() {
    if (thread_.joinable()) thread_.join();
    return summary_;
  }
  /// The engine (read only after wait()).
  KernelEngine& engine() { return engine_; }

 private:
  KernelEngine engine_;
  std::unique_ptr<KernelServer> server_;
  RunSummary summary_;
  std::thread thread_;
};

/// A blocking client speaking frames over one TCP connection (with a receive timeout).
class ScriptedClient {
 public:
  /// Connects to 127.0.0.1:port.
  explicit ScriptedClient(std::uint16_t port) : socket_(io_) {
    boost::asio::ip::tcp::endpoint ep(boost::asio::ip::make_address("127.0.0.1"), port);
    socket_.connect(ep);
    socket_.set_option(boost::asio::ip::tcp::no_delay(true));
    timeval tv{10, 0};  // 10 s receive timeout: a test never hangs
    setsockopt(socket_.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  /// Sends one message.
  void send(const Message& m) { send_raw(encode_frame(m)); }
  /// Sends raw bytes.
  void send_raw(const Bytes& bytes) { boost::asio::write(socket_, boost::asio::buffer(bytes)); }
  /// Receives one message; nullopt on EOF, timeout or a decode failure.
  std::optional<Message> receive() {
    std::uint8_t hdr[4];
    boost::system::error_code ec;
    boost::asio::read(socket_, boost::asio::buffer(hdr), ec);
    if (ec) return std::nullopt;
    const std::uint32_t len = (std::uint32_t(hdr[0]) << 24) | (std::uint32_t(hdr[1]) << 16) |
                              (std::uint32_t(hdr[2]) << 8) | std::uint32_t(hdr[3]);
    Bytes body(len);
    boost::asio::read(socket_, boost::asio::buffer(body), ec);
    if (ec) return std::nullopt;
    auto r = decode_body(body);
    if (!r.ok()) return std::nullopt;
    return std::move(r).value();
  }
  /// Receives a message of type T (fails the test and returns nullopt otherwise).
  template <typename T>
  std::optional<T> expect() {
    auto m = receive();
    if (!m) {
      ADD_FAILURE() << "expected " << T::kUrn << ", got EOF/timeout";
      return std::nullopt;
    }
    if (!std::holds_alternative<T>(*m)) {
      ADD_FAILURE() << "expected " << T::kUrn << ", got " << message_name(*m);
      return std::nullopt;
    }
    return std::get<T>(std::move(*m));
  }
  /// AKConnect + KAConnectOK + AKAcknowledge; the agent id, or nullopt (KAConnectError reason in `error`).
  std::optional<EntityId> handshake(std::vector<std::int32_t> types, std::string* error = nullptr,
                                    KAConnectOK* ok_out = nullptr, int request_id = 1) {
    send(AKConnect{
        .request_id = request_id, .version = 2, .name = "scripted", .requested_entity_types = types});
    auto m = receive();
    if (!m) return std::nullopt;
    if (auto* err = std::get_if<KAConnectError>(&*m)) {
      if (error) *error = err->reason;
      return std::nullopt;
    }
    auto* ok = std::get_if<KAConnectOK>(&*m);
    if (!ok) return std::nullopt;
    id_ = ok->agent_id;
    send(AKAcknowledge{.request_id = request_id, .agent_id = ok->agent_id});
    if (ok_out) *ok_out = *ok;
    return id_;
  }
  /// True when the peer closed the connection (EOF) within the timeout.
  bool at_eof() {
    std::uint8_t b;
    boost::system::error_code ec;
    socket_.read_some(boost::asio::buffer(&b, 1), ec);
    return ec == boost::asio::error::eof || ec == boost::asio::error::connection_reset;
  }
  /// The agent id after handshake().
  EntityId id() const { return id_; }

 private:
  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;
  EntityId id_ = 0;
};

/// A property of an entity in a sense, or nullptr.
inline const Property* sensed(const KASense& s, EntityId id, std::int32_t prop) {
  for (const auto& c : s.updates.changes) {
    if (c.id != id) continue;
    for (const auto& p : c.properties) {
      if (p.urn == prop) return &p;
    }
  }
  return nullptr;
}

/// An int property of an entity in a sense, or nullopt.
inline std::optional<std::int32_t> sensed_int(const KASense& s, EntityId id, std::int32_t prop) {
  const Property* p = sensed(s, id, prop);
  if (!p || !std::holds_alternative<std::int32_t>(p->value)) return std::nullopt;
  return std::get<std::int32_t>(p->value);
}

}  // namespace rcrs::kernel::test
