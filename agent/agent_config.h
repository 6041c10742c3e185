#pragma once
/// @file The fire team's configuration: one table of keys (type, default, range, help, command-line flag)
/// that drives the `key: value` config file (config/agent.cfg), `--set key=value` and the launcher's flags;
/// ConfigTable is a typed view over the one parser (rcrs::Config), and a typed `AgentSettings` struct goes
/// down to the agents.

#include <map>
#include <string>
#include <vector>

#include "agent/fire_growth.h"
#include "rcrs_protocol/config.h"

namespace rcrs::agent {

/// The value kind of one config key.
enum class ConfigType { kInt, kDouble, kBool, kString };

/// One row of the config table.
struct ConfigKey {
  std::string name;                  ///< Key, e.g. "team.think-share".
  ConfigType type;                   ///< Value kind.
  std::string default_value;         ///< Default, as text.
  double min = 0;                    ///< Smallest allowed value (numbers only).
  double max = 0;                    ///< Largest allowed value (numbers only).
  std::vector<std::string> choices;  ///< Allowed values (strings only; empty = any).
  std::string help;                  ///< One line of help.
  std::string flags;                 ///< The launcher's flag names in CLI11 form ("-p,--port"); empty = none.
};

/// The one table of every key the team understands.
const std::vector<ConfigKey>& config_keys();

/// The typed settings the agents use (filled from a ConfigTable).
struct AgentSettings {
  std::string host = "localhost";        ///< kernel.host.
  int port = 27931;                      ///< kernel.port.
  int timesteps = 300;                   ///< kernel.timesteps (not sent by the kernel, §9).
  int fire_brigades = -1;                ///< launcher.fire-brigades: brigades to connect; -1 = until refused.
  int fire_stations = -1;                ///< launcher.fire-stations: stations to connect; -1 = until refused.
  std::string log_level = "info";        ///< launcher.log-level.
  std::string decision_log;              ///< launcher.decision-log: JSON-lines file; empty = none.
  int threads = 1;                       ///< launcher.threads: threads for the agents (0: by the machine).
  /// launcher.agents-per-connection: agents sharing one TCP connection (0: one connection per thread; 1: a
  /// connection each).
  int agents_per_connection = 0;
  std::string mode = "centre";           ///< team.mode: centre | decentralised.
  std::string planner = "spatap_ext";    ///< team.planner: a registered planner name.
  std::string planner_params;            ///< team.planner-params: "name=value,name=value".
  int horizon_cap = 50;                   ///< team.horizon-cap: the planner's horizon_cap (0: its own).
  int start_time = 0;                    ///< team.start-time: brigades stay idle before this step.
  double think_share = 0.5;              ///< team.think-share: share of think-time given to the planner.
  int think_time_ms = 1000;              ///< team.think-time: used when the kernel sends no think-time.
  int assignment_timeout = 5;            ///< centre.assignment-timeout: cycles before a brigade falls back.
  int radio_channel = 0;                 ///< radio.channel: 0 = first radio channel in the kernel config.
  double station_bandwidth_share = 0.4;  ///< radio.station-share: bandwidth reserved for the station.
  double station_relay_share = 0;        ///< radio.station-relay: the stations' relay of the team's fires.
  int turn_fires = 1;                    ///< radio.turn-fires: fires a report must have room for.
  bool speak_first = true;               ///< radio.speak-first: Speak/Subscribe written before the action.
  int report_max_age = 40;               ///< world.report-max-age: older fire information is dropped.
  double confidence_half_life = 12.0;    ///< world.confidence-half-life: cycles for confidence to halve.
  double confidence_min = 0.15;          ///< world.confidence-min: fires below it are not planned.
  double refill_low = 0.25;              ///< water.refill-low: go refill below this share of the tank.
  double refill_full = 0.95;             ///< water.refill-full: rest in the refuge until this share.
  bool own_plan_first = true;            ///< centre.own-plan-first: own plan before the station's assignment.
  int centre_plan_interval = 0;          ///< centre.own-plan-interval: own plans' clock (0: by team size).
  bool centre_plan_stagger = false;      ///< centre.own-plan-stagger: the brigades' turns shifted by id.
  bool station_between_turns = true;     ///< centre.station-between-turns: the station between turns.
  bool follow_known = true;  ///< centre.follow-known: follow the station to a fire the own plan left out.
  bool keep_plan = true;                 ///< team.keep-plan: keep the last own plan while nothing that matters changed.
  bool plan_memo = true;                 ///< team.plan-memo: equal team states of a process are planned once.
  bool common_knowledge = false;         ///< team.common-knowledge: plan from what the team knows alike.
  bool heard_commitment = false;         ///< team.heard-commitment: commitment from the heard sprays.
  int keep_plan_max_age = 10;            ///< team.keep-plan-max-age: plan again at least this often (0: never).
  int keep_plan_interval = 0;            ///< team.keep-plan-interval: other brigades' changes wait for this clock
                                         ///< (0: by team size, plan_interval()).
  double keep_plan_slack_mm = 20000;     ///< team.keep-plan-slack: mm a brigade may move away from its target.
  double water_per_m2_degree = 0.18;     ///< water.per-m2-degree: need per m² of total area and degree.
  double water_heat_rate = 25;           ///< water.heat-rate: degrees a fire gains per cycle (estimates).
  WaterModel water_model = WaterModel::kAuto;  ///< water.model: how a fire's need is estimated.
  double out_temperature = 47;  ///< water.out-temperature: resq model: the need cools a fire to this.
  double water_reserve = 0.1;            ///< water.reserve: share kept for later fires (finite water).
  double water_max_rounds = 2;           ///< water.max-rounds: deliverable within this many cycles.
  double doomed_within_m = 0;            ///< water.doomed-within: metres from a fire the team cannot put out.
  double doomed_share = 0.25;            ///< water.doomed-share: the value such a neighbour keeps.
  bool concentrate = false;              ///< water.concentrate: fund fires free brigades can put out in time.
  FireReward fire_reward = FireReward::kArea;  ///< fire.reward: what putting a fire out is worth.
  bool presume_out = true;               ///< water.presume-out: water sent since a sighting counts.
  bool drop_empty = false;               ///< water.drop-empty: finite water, plan without empty tanks.
  bool size_shots = true;                ///< water.shot need: a spray carries its share of the fire's need.
  double shot_target = 0;                ///< water.shot-target: degrees a sized spray cools a fire to.
  double shot_margin = 0.8;              ///< water.shot-margin: factor on the sized need.
  double shot_min = 500;                 ///< water.shot-min: the least water of a sized spray.
  double shot_isolation_m = 0;           ///< water.shot-isolation: a fire this near another gets a full shot.
  bool book_shots = true;                ///< water.book-shots: the plan books the sized shots it sends.
  bool hold_thin = false;                ///< water.hold-thin: wait for the crew instead of thin water.
  int scouts = 0;                        ///< search.scouts: early-game brigades that look where nobody has.
  int scout_until = 15;                  ///< search.scout-until: the last cycle with scouts.
  double scout_unseen_share = 0.2;       ///< search.scout-unseen-share: scouts while this much is unseen.
  double los_range_mm = 30000;           ///< search.view-range: assumed line-of-sight range (mm).
  double search_spread_mm = 60000;       ///< search.spread: brigades' search goals at least this apart.
  double range_margin = 0.9;             ///< move.range-margin: approach to this share of max-distance.
  double building_path_penalty = 3.0;    ///< move.building-penalty: path cost factor inside buildings.
  int seed = 1;                          ///< team.seed: tie-breaking seed.
};

/// Config values by key, validated against the table: a typed view over rcrs::Config, loaded from files,
/// `--set` overrides and flags. Every error is a rcrs::ConfigError naming the key, the value and its origin
/// (`file:line`, `--set`, the flag).
class ConfigTable {
 public:
  /// A table holding every key's default (origin "default").
  ConfigTable();

  /// Reads a `key: value` file (rcrs_protocol/config.h rules); throws naming file, line and key.
  void load_file(const std::string& path);
  /// Reads `key: value` text; `source` names it in errors.
  void load_text(const std::string& text, const std::string& source);
  /// Sets one key from text; throws naming the key, the value and `origin` when unknown, malformed or out
  /// of range (the table is unchanged then).
  void set(const std::string& key, const std::string& value, const std::string& origin = "--set");
  /// Applies a `key=value` override (the --set flag).
  void apply_override(const std::string& key_equals_value);

  /// The raw text of a key (throws for unknown keys).
  const std::string& get(const std::string& key) const;
  /// An int key.
  int get_int(const std::string& key) const;
  /// A double key.
  double get_double(const std::string& key) const;
  /// A bool key.
  bool get_bool(const std::string& key) const;
  /// Every value with its origin.
  const Config& config() const { return values_; }

  /// The typed settings.
  AgentSettings settings() const;
  /// The default config file text, generated from the table (help as comments).
  static std::string render_default_file();
  /// A help text listing every key with its type, default, range, flag and help.
  static std::string help_text();

 private:
  Config values_;
};

/// The row of a key, or nullptr when the table has none.
const ConfigKey* find_config_key(const std::string& name);

/// Splits "a=1,b=2" into pairs; throws rcrs::ConfigError naming `key` on an entry without '='.
std::map<std::string, std::string> parse_param_list(const std::string& text, const std::string& key);

}  // namespace rcrs::agent
