#pragma once
/// @file The base of the team's agents (librcsc's SoccerAgent shape): it owns the kernel link and the session
/// sequence of rcrs-protocol.md §6 (AKConnect → KAConnectOK/Error → AKAcknowledge → KASense… → Shutdown) and
/// calls override points; FireBrigadeAgent and FireStationAgent are siblings below it.
///
/// Each cycle the base folds every sensor into the world model first — the kernel's change set, then the
/// radio heard on the team's channel (brigades' reports into the world model, the newest station assignment
/// kept for whoever follows it) — and only then asks the subclass: `decide()` for the cycle's one action,
/// `communicate()` for what it speaks. It subscribes to the radio channel once, writes the cycle's decision
/// record (the subclass fills it) and measures the cycle's handling time once.
///
/// The base enforces the wire rules every subclass would otherwise have to remember: nothing is sent for a
/// cycle before `kernel.agents.ignoreuntil` (§0.5), exactly one action command per cycle and sent first, then
/// Speak/Subscribe (§0.6), every command stamped with the agent id and the sensed t (§5.7), senses for other
/// agents or older cycles ignored. A kernel that refuses, disappears or sends garbage ends the agent with an
/// AgentExit naming the cycle and the reason.

#include <spdlog/logger.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/decision_log.h"
#include "agent/radio_room.h"
#include "agent/team_context.h"
#include "agent/team_planner.h"
#include "agent/world_model.h"
#include "rcrs_protocol/kernel_link.h"
#include "rcrs_protocol/messages.h"
#include "rcrs_protocol/urn.h"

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

/// What an agent sends for one cycle.
struct CycleOutput {
  std::optional<Message> action;  ///< The one action command (Rest, Move, Extinguish).
  std::vector<Message> extras;    ///< Subscribe / Speak.
};

/// What the base knows of an agent kind: its role, the one entity type it asks the kernel for and the tag of
/// its log lines.
struct AgentRole {
  std::string_view name;     ///< "brigade" or "station".
  std::int32_t entity_type;  ///< The entity URN requested in AKConnect (the agent must be one).
  std::string_view log_tag;  ///< "fb" or "fs".
};

/// The team's two roles: FireBrigadeAgent's and FireStationAgent's.
inline constexpr AgentRole kBrigadeRole{"brigade", urn::entity::kFireBrigade, "fb"};
inline constexpr AgentRole kStationRole{"station", urn::entity::kFireStation, "fs"};

/// Base agent with override points.
class BaseAgent {
 public:
  /// An agent of `role` on a link (not started); `request_id` is its AKConnect request id.
  BaseAgent(const AgentRole& role, std::shared_ptr<KernelLink> link, std::shared_ptr<TeamContext> context,
            std::shared_ptr<spdlog::logger> logger, int request_id);
  virtual ~BaseAgent() = default;
  BaseAgent(const BaseAgent&) = delete;
  BaseAgent& operator=(const BaseAgent&) = delete;

  /// Installs the link handlers and opens the link; AKConnect goes out when it is open.
  void start();
  /// Ends the agent (e.g. when the process is told to stop); closes the link.
  void stop(const std::string& reason);
  /// Runs `work` later where the agent's handlers run (its link's context); safe from any thread. The
  /// agent's other methods are called there.
  void run_in_context(std::function<void()> work) { link_->run_in_context(std::move(work)); }

  /// True once the session has ended (safe to ask from another thread).
  bool finished() const { return finished_.load(std::memory_order_acquire); }
  /// How the session ended (read it on the agent's own thread, or once every thread is done).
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
  /// After KAConnectOK, once the world model, the planning data and the radio are set up: build what else
  /// is static (optional). Throwing ends the agent (garbage).
  virtual void handle_start(const KAConnectOK& ok) {}
  /// The cycle's one action (t ≥ ignore-until only): the world model already holds the sense and the radio
  /// heard; fill record() with the decision. Throwing makes the cycle's command a Rest.
  virtual Message decide() = 0;
  /// What to speak this cycle (Speak messages; called after decide()). Subscribing is the base's.
  virtual std::vector<Message> communicate() = 0;
  /// True when the agent subscribes to the team's radio channel (once, in its first cycle that counts).
  virtual bool listens() const { return true; }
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
  /// True when the settings ask for centre mode (the station plans for the brigades and speaks assignments).
  bool centre_mode_asked() const { return context_->settings.mode == "centre"; }
  /// The logger; every line should carry id and cycle (use the prefix()).
  spdlog::logger& log() { return *log_; }
  /// The logger, to hand to the agent's parts.
  const std::shared_ptr<spdlog::logger>& logger() const { return log_; }
  /// "fb 123 c45" for log lines.
  std::string prefix() const;

  /// The shared map data: planning graph, router and radio codec (valid after KAConnectOK).
  const MapData& map() const { return *setup_.map; }
  /// The kernel's extinguish and tank rules (fire.extinguish.*, fire.tank.maximum).
  const FireRules& rules() const { return setup_.rules; }
  /// This agent's team planner over map().graph.
  TeamPlanner& planner() { return *setup_.planner; }
  /// The radio set-up of the kernel config.
  const RadioSetup& radio() const { return reporter_.radio(); }
  /// The radio heard so far (the newest station assignment, reports counted).
  const RadioHearing& hearing() const { return hearing_; }
  /// Encodes what this agent speaks within a byte budget.
  const RadioReporter& reporter() const { return reporter_; }
  /// The decision record of the cycle being decided (cycle, agent and role filled; written by the base).
  DecisionRecord& record() { return record_; }
  /// The Speak to send, if any, as communicate()'s answer; its size goes into the record.
  std::vector<Message> say(std::optional<AKSpeak> speak);

 private:
  /// What brigades and the station both build at start-up: the shared map data, the kernel's fire rules
  /// and a team planner configured from the settings.
  struct PlanningSetup {
    std::shared_ptr<const MapData> map;    ///< Planning graph, router and codec of this map.
    FireRules rules;                       ///< The kernel's extinguish and tank rules.
    std::unique_ptr<TeamPlanner> planner;  ///< The team planner over `map->graph`.
  };
  PlanningSetup make_planning_setup();
  void connected(KAConnectOK& ok);
  void set_up(KAConnectOK& ok);
  void refused(const KAConnectError& err);
  void sensed(const KASense& s);
  void on_open();
  void on_message(Message message);
  void on_error(boost::system::error_code ec, const std::string& what);
  void on_close();
  void finish(AgentEnd end, std::string reason);
  void sense(const KASense& s);
  CycleOutput run_cycle(int t, std::chrono::steady_clock::time_point start);
  void send_cycle(CycleOutput out, int t);
  void stamp_and_send(Message m, int t);

  std::string role_;
  std::int32_t entity_type_;
  std::string_view log_tag_;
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
  bool subscribed_ = false;
  std::chrono::steady_clock::time_point last_sense_{};  // KAConnectOK, then each KASense
  std::chrono::steady_clock::time_point last_wait_warning_{};
  Config kernel_config_;
  WorldModel world_;
  PlanningSetup setup_;
  RadioHearing hearing_;
  RadioReporter reporter_;
  DecisionRecord record_;
  AgentExit exit_;
  std::atomic<bool> finished_{false};  // exit_.end != kRunning, for other threads
  std::string last_error_;
};

/// A BaseAgent of the role `kRole`: the constructor every agent kind has (a subclass inherits it).
template <const AgentRole& kRole>
class RoleAgent : public BaseAgent {
 public:
  /// An agent of role kRole on a link (not started); `request_id` is its AKConnect request id.
  RoleAgent(std::shared_ptr<KernelLink> link, std::shared_ptr<TeamContext> context,
            std::shared_ptr<spdlog::logger> logger, int request_id)
      : BaseAgent(kRole, std::move(link), std::move(context), std::move(logger), request_id) {}
};

}  // namespace rcrs::agent
