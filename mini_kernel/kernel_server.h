#pragma once
/// @file The TCP side of the mini kernel: a loopback listener (the protocol library's KernelListener), the
/// start-up of §6.1 (AKConnect in scenario order, "No more agents", start when all acknowledged or the
/// connect time passed), the timed or fast step loop of §6.2, Shutdown, per-step score CSV, and the run
/// summary.

#include <spdlog/logger.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mini_kernel/kernel_engine.h"

namespace rcrs::kernel {

/// How the server runs.
struct ServerOptions {
  std::string bind = "127.0.0.1";   ///< Listen address.
  bool allow_remote = false;        ///< Allow a non-loopback bind address.
  std::uint16_t port = 27931;       ///< Port; 0 = ephemeral.
  int steps = 300;                  ///< kernel.timesteps.
  int think_time_ms = 1000;         ///< kernel.agents.think-time.
  int connect_time_ms = 300000;     ///< kernel.startup.connect-time.
  bool fast = false;                ///< End a step once every running agent has sent an action.
  int fast_grace_ms = 20;           ///< Fast mode: wait this long after the last action (trailing speaks).
  /// Most connections open at once; beyond it a client gets KAConnectError "too many connections". 0 = twice
  /// the agent slots plus 16. Connections that send no AKConnect, or no AKAcknowledge after KAConnectOK,
  /// within connect_time_ms are dropped and free their slot.
  int max_connections = 0;
  std::filesystem::path score_csv;  ///< Per-step score CSV ("" = none).
  std::filesystem::path summary;    ///< JSON summary ("" = none).
  std::filesystem::path record;     ///< The game as JSON lines for rcrs-replay ("" = none; format below).
  std::filesystem::path record_map; ///< The map folder named in the record's header.
};

/// Timing of the run (the kernel's own thread CPU time, so agents in other threads do not count).
struct ServerTiming {
  double cpu_ms_mean = 0;     ///< Mean kernel CPU per step (senses, decoding, filters, simulation), ms.
  double cpu_ms_max = 0;      ///< Worst step, ms.
  double wall_ms_mean = 0;    ///< Mean wall time per step, ms (includes think time).
  double connect_cpu_ms = 0;  ///< CPU spent on the handshakes (KAConnectOK encoding), ms.
};

/// A connection that was dropped, with its reason.
struct DroppedAgent {
  EntityId agent = 0;  ///< The agent (0 for a connection that never got one).
  int time = 0;        ///< The step.
  std::string reason;  ///< Why.
  std::string remote;  ///< "address:port" of the connection.
};

/// The result of a run.
struct RunSummary {
  int steps_run = 0;                                          ///< Steps simulated.
  double final_score = 1;                                     ///< Score after the last step.
  std::vector<double> scores;                                 ///< Score after each step.
  int agents_acknowledged = 0;                                ///< Agents that completed the handshake.
  int connect_errors = 0;                                     ///< KAConnectError replies.
  std::vector<DroppedAgent> dropped;                          ///< Dropped connections.
  ServerTiming timing;                                        ///< Timing.
  std::map<std::string, std::int64_t, std::less<>> rejected;  ///< Rejected commands by reason.
  /// Writes the summary as JSON.
  std::string to_json(const RejectCounters& counters) const;
};

/// The record (`--record FILE`, read by rcrs-replay; replay/mini_record_reader.h): JSON lines, a header
/// `{"format":"rcrs-mini-kernel-record","version":1,"map":DIR,"steps":T,"types":[[area,urn]...],
/// "buildings":[[id,fieryness,temperature]...],"humans":[[id,urn,position,x,y,water,hp]...]}` (frame 0;
/// `types` only for areas that are not a plain Building or Road), one line per step
/// `{"t":t,"score":s,"buildings":[...],"humans":[...],"actions":[[agent,"extinguish",target,water]...]}`
/// holding only what changed in step t and the extinguish commands received for it, and `{"end":true,
/// "steps":T}` when the run ends.
/// The mini kernel's server: owns the io_context; run() blocks until the run is over.
class KernelServer {
 public:
  /// Binds now (throws std::runtime_error naming the address when it is not loopback and remote is not
  /// allowed, or when binding fails).
  KernelServer(KernelEngine& engine, ServerOptions options, std::shared_ptr<spdlog::logger> logger = {});
  ~KernelServer();
  KernelServer(const KernelServer&) = delete;
  KernelServer& operator=(const KernelServer&) = delete;

  /// The bound port.
  std::uint16_t port() const;
  /// Runs start-up, every step and Shutdown; returns the summary (also written to the files of the options).
  RunSummary run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// True for 127.0.0.0/8, ::1 and "localhost".
bool is_loopback_address(const std::string& address);

}  // namespace rcrs::kernel
