#pragma once
/// @file The base of the team's agents (librcsc's SoccerAgent shape): it owns the kernel link and the session
/// sequence of rcrs-protocol.md §6 (AKConnect → KAConnectOK/Error → AKAcknowledge → KASense… → Shutdown) and
/// calls override points; FireBrigadeAgent and FireStationAgent are siblings below it.
///
/// The base enforces the wire rules every subclass would otherwise have to remember: nothing is sent for a
/// cycle before `kernel.agents.ignoreuntil` (§0.5), exactly one action command per cycle and sent first, then
/// Speak/Subscribe (§0.6), every command stamped with the agent id and the sensed t (§5.7), senses for other
/// agents or older cycles ignored. A kernel that refuses, disappears or sends garbage ends the agent with an
/// AgentExit naming the cycle and the reason.

#include <spdlog/logger.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/team_context.h"
#include "agent/team_planner.h"
#include "agent/world_model.h"
#include "rcrs_protocol/kernel_link.h"
#include "rcrs_protocol/messages.h"

namespace rcrs::agent {

/// How an agent's session ended.
enum class AgentEnd {
  kRunning,       ///< Not ended yet.
  kShutdown,      ///< Shutdown received: the normal end of a run.
  kNoMoreAgents,  ///< KAConnectError "No more agents" (normal when connecting "until no more").
  kRefused,       ///< KAConnectError with another reason, or "No more agents" when an agent was required.
  kKernelGone,    ///< The connection failed or closed before Shutdown.
  kGarbage,       ///< The kernel sent something undecodable or out of protocol order.
};

/// "shutdown", "no more agents", "refused", "kernel gone", "garbage".
const char* to_string(AgentEnd end);

/// The end of an agent's session.
struct AgentExit {
  AgentEnd end = AgentEnd::kRunning;  ///< How it ended.
  int cycle = 0;                      ///< Last cycle sensed (0 before the first sense).
  std::string reason;                 ///< Human-readable reason.
};

/// The radio set-up read from the kernel config (§9, §11).
struct RadioSetup {
  int channel = 0;      ///< Radio channel used (≥ 1), 0 = no radio.
  int bandwidth = 0;    ///< Bytes per step on that channel for the whole team.
  int max_platoon = 1;  ///< comms.channels.max.platoon.
  int max_centre = 2;   ///< comms.channels.max.centre.
};

/// Reads the radio set-up; `wanted` > 0 picks that channel if it is a radio channel. Counts are clamped to
/// the limits of clamp_kernel_config() (so a huge comms.channels.count costs nothing).
RadioSetup read_radio_setup(const Config& config, int wanted);

/// The largest channel count the agent reads (rcrs-server configs use 2–4).
inline constexpr int kMaxChannels = 256;

/// Clamps every count or size the agent reads from the kernel's config to what the protocol allows (think
/// time, ignore-until, channel counts and bandwidths, extinguish and tank sizes), in place. Each change is
/// logged as a warning naming the key; returns how many keys were changed. A malformed value (not an integer)
/// throws rcrs::ConfigError naming the key and the value: the agent refuses such a config.
int clamp_kernel_config(Config& config, spdlog::logger& log, const std::string& prefix);

/// What a subclass answers for one cycle.
struct CycleOutput {
  std::optional<Message> action;  ///< The one action command (Rest, Move, Extinguish), sent first.
  std::vector<Message> extras;    ///< Speak / Subscribe, sent after the action.
};

/// Base agent with override points.
class BaseAgent {
 public:
  /// An agent on a link (not started); `request_id` is its AKConnect request id.
  BaseAgent(std::string role, std::shared_ptr<KernelLink> link, std::shared_ptr<TeamContext> context,
            std::shared_ptr<spdlog::logger> logger, int request_id);
  virtual ~BaseAgent() = default;
  BaseAgent(const BaseAgent&) = delete;
  BaseAgent& operator=(const BaseAgent&) = delete;

  /// Installs the link handlers and opens the link; AKConnect goes out when it is open.
  void start();
  /// Ends the agent (e.g. when the process is told to stop); closes the link.
  void stop(const std::string& reason);

  /// True once the session has ended.
  bool finished() const { return exit_.end != AgentEnd::kRunning; }
  /// How the session ended.
  const AgentExit& exit() const { return exit_; }
  /// The agent's entity id (0 before KAConnectOK).
  EntityId id() const { return id_; }
  /// "brigade" or "station".
  const std::string& role() const { return role_; }
  /// Last cycle sensed.
  int cycle() const { return cycle_; }
  /// Cycles in which an action was sent.
  int actions_sent() const { return actions_sent_; }
  /// Called once when the session ends.
  std::function<void(BaseAgent&)> on_finished;
  /// Called once when KAConnectOK has been acknowledged.
  std::function<void(BaseAgent&)> on_connected;

  /// The no-sense watchdog: call it periodically (the launcher does, every second). When no KASense has come
  /// for `kernel.agents.think-time` × 10 after the last one (or after KAConnectOK), it logs a warning naming
  /// the agent and the last cycle, then again every 10 s while the silence lasts; the agent keeps waiting.
  /// Returns true when it logged.
  bool check_sense_wait(std::chrono::steady_clock::time_point now);

 protected:
  // ---- override points ----
  /// Entity types requested in AKConnect, in order of preference.
  virtual std::vector<std::int32_t> requested_types() const = 0;
  /// After KAConnectOK: build the world model and everything static. Throwing ends the agent (garbage).
  virtual void handle_start(const KAConnectOK& ok) = 0;
  /// One cycle (t ≥ ignore-until only): the world model is already merged with the sense.
  virtual CycleOutput handle_sense(const KASense& sense) = 0;
  /// The session ended (optional).
  virtual void handle_exit() {}

  // ---- for subclasses ----
  /// The kernel's config of KAConnectOK.
  const Config& kernel_config() const { return kernel_config_; }
  /// kernel.agents.ignoreuntil (3 when absent).
  int ignore_until() const { return ignore_until_; }
  /// kernel.agents.think-time, ms.
  int think_time_ms() const { return think_time_ms_; }
  /// The world model (valid after KAConnectOK).
  WorldModel& world() { return world_; }
  /// The world model.
  const WorldModel& world() const { return world_; }
  /// The shared context.
  TeamContext& context() { return *context_; }
  /// The logger; every line should carry id and cycle (use the prefix()).
  spdlog::logger& log() { return *log_; }
  /// "fb 123 c45" for log lines.
  std::string prefix() const;

  /// What brigades and the station both build at start-up: the shared map data, the kernel's fire rules
  /// (fire.extinguish.*, fire.tank.maximum) and a team planner configured from the settings.
  struct PlanningSetup {
    std::shared_ptr<const MapData> map;    ///< Planning graph, router and codec of this map.
    FireRules rules;                       ///< The kernel's extinguish and tank rules.
    std::unique_ptr<TeamPlanner> planner;  ///< The team planner over `map->graph`.
  };
  /// Builds the PlanningSetup from the world model, the kernel config and the settings (after KAConnectOK).
  PlanningSetup make_planning_setup();

 private:
  void on_open();
  void on_message(Message message);
  void on_error(boost::system::error_code ec, const std::string& what);
  void on_close();
  void finish(AgentEnd end, std::string reason);
  void sense(const KASense& s);
  void stamp_and_send(Message m, int t);

  std::string role_;
  std::shared_ptr<KernelLink> link_;
  std::shared_ptr<TeamContext> context_;
  std::shared_ptr<spdlog::logger> log_;
  int request_id_;
  EntityId id_ = 0;
  int cycle_ = 0;
  int ignore_until_ = 3;
  int think_time_ms_ = 1000;
  int actions_sent_ = 0;
  bool connected_ = false;
  std::chrono::steady_clock::time_point last_sense_{};  // KAConnectOK, then each KASense
  std::chrono::steady_clock::time_point last_wait_warning_{};
  Config kernel_config_;
  WorldModel world_;
  AgentExit exit_;
  std::string last_error_;
};

}  // namespace rcrs::agent
