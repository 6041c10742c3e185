#include "agent/agent_config.h"

#include <algorithm>
#include <sstream>

#include "common/value_parse.h"

namespace rcrs::agent {

namespace {

using T = ConfigType;

constexpr const char* kTypeNames[] = {"int", "double", "bool", "string"};
const char* type_name(ConfigType t) { return kTypeNames[static_cast<int>(t)]; }

/// An int or double key with its inclusive range.
ConfigKey number(std::string name, T type, std::string def, double min, double max, std::string help,
                 std::string flags = {}) {
  return {std::move(name), type, std::move(def), min, max, {}, std::move(help), std::move(flags)};
}
/// A string key; `choices` empty = any value.
ConfigKey text(std::string name, std::string def, std::vector<std::string> choices, std::string help,
               std::string flags = {}) {
  return {std::move(name), T::kString, std::move(def), 0, 0, std::move(choices), std::move(help), std::move(flags)};
}
/// A bool key.
ConfigKey boolean(std::string name, std::string def, std::string help) {
  return {std::move(name), T::kBool, std::move(def), 0, 1, {}, std::move(help), {}};
}

/// "int, 1..65535" / "string: a b" / "bool": the kind and range of a key, for help and the rendered file.
std::string describe(const ConfigKey& k) {
  std::string d = type_name(k.type);
  if (k.type == T::kInt || k.type == T::kDouble)
    d += ", " + values::format_number(k.min) + ".." + values::format_number(k.max);
  if (!k.choices.empty()) {
    d += ":";
    for (const auto& c : k.choices) d += " " + c;
  }
  return d;
}

/// Throws (through `c.bad_value`) unless the key's value in `c` is of its type and within its range.
void check(const ConfigKey& k, const Config& c) {
  switch (k.type) {
    case T::kInt:
      (void)c.get_int(k.name, 0, static_cast<int>(k.min), static_cast<int>(k.max));
      return;
    case T::kDouble:
      (void)c.get_double(k.name, 0, k.min, k.max);
      return;
    case T::kBool:
      (void)c.get_bool(k.name, false);
      return;
    case T::kString:
      if (!k.choices.empty() &&
          std::find(k.choices.begin(), k.choices.end(), c.get_string(k.name)) == k.choices.end()) {
        std::string list;
        for (const auto& choice : k.choices) list += (list.empty() ? "" : "|") + choice;
        c.bad_value(k.name, "is not one of " + list);
      }
      return;
  }
}

}  // namespace

const std::vector<ConfigKey>& config_keys() {
  // The one table. Ranges are inclusive. Defaults marked (ours) are this project's choices (paper.md).
  static const std::vector<ConfigKey> keys = {
      text("kernel.host", "localhost", {}, "kernel host name or address", "-h,--host"),
      number("kernel.port", T::kInt, "27931", 1, 65535, "kernel TCP port", "-p,--port"),
      number("kernel.timesteps", T::kInt, "300", 1, 100000,
             "run length in steps; the kernel does not send it (rcrs-protocol.md §9)"),
      number("launcher.fire-brigades", T::kInt, "-1", -1, 100000,
             "fire brigades to connect; -1: until the kernel has no more", "--fire-brigades"),
      number("launcher.fire-stations", T::kInt, "-1", -1, 100000,
             "fire stations to connect; -1: until the kernel has no more", "--fire-stations"),
      text("launcher.log-level", "info", {"trace", "debug", "info", "warn", "error", "critical", "off"},
           "log level of the team's stderr log", "--log-level"),
      text("launcher.decision-log", "", {},
           "write the per-cycle decision log (JSON lines) to this file; empty: none", "--decision-log"),
      number("launcher.threads", T::kInt, "1", 0, 64,
             "threads the process's agents handle their senses on (each agent on one at a time; the team's "
             "memos are shared and exact, so the decisions do not depend on it); 0: the machine's cores, at "
             "most 4. Default 1: the real kernel sends the senses one after another, so a second thread "
             "seldom has a second handling to run and competes with the kernel for the second core (Sakae "
             "with the station: think median 31.1 against 24.5 ms, CPU 4.27 against 3.53 s)",
             "--threads"),
      number(
          "launcher.agents-per-connection", T::kInt, "0", 0, 100000,
          "agents that share one TCP connection to the kernel (the kernel routes each agent's senses and "
          "commands by its id); the commands of a step of all agents on a connection go out in one write "
          "once each has sent its action. 0: the process's agents spread over one connection per thread "
          "(launcher.threads; one connection with one thread); 1: a connection each, as the Java and Python "
          "launchers do. The agents of one connection handle on one thread at a time",
          "--agents-per-connection"),
      text("team.mode", "centre", {"centre", "decentralised"},
           "centre: the fire station plans for all; decentralised: every brigade plans", "--mode"),
      text("team.planner", "spatap_ext", {}, "registered planner name (see --list-planners)", "--planner"),
      text("team.planner-params", "", {}, "planner parameters as name=value,name=value"),
      number("team.horizon-cap", T::kInt, "50", 0, 10000,
             "moves a planner's local models look ahead at most (its horizon_cap, unless team.planner-params "
             "sets it); 0: the planner's own. A fire 50 moves away scores 0.5^50 of a near one, so a brigade "
             "beyond it takes the nearest fire (ours)"),
      number("team.start-time", T::kInt, "0", 0, 100000, "brigades stay idle (Rest) before this step",
             "--start-time"),
      number("team.think-share", T::kDouble, "0.5", 0.01, 0.9,
             "share of kernel.agents.think-time given to the planner (ours: 0.5)"),
      number("team.think-time", T::kInt, "1000", 10, 60000,
             "think time in ms when the kernel config has no kernel.agents.think-time"),
      number("team.seed", T::kInt, "1", 0, 2147483647, "seed for tie-breaking and search"),
      boolean("team.keep-plan", "true",
              "a brigade keeps its last own team plan while its known world has not changed in a way that "
              "matters (the same fires in the same fieryness and water-need bands, brigades where the plan "
              "left them or on their way; ours)"),
      boolean("team.plan-memo", "true",
              "the brigades of one process that plan the same team state in a cycle solve it once (a pure "
              "planner's plan for an exactly equal state; changes no decision; ours)"),
      boolean(
          "team.common-knowledge", "false",
          "plan from what the team knows alike: every brigade where its last radio report puts it (its "
          "own too), fire confidences and water needs in coarse steps, so brigades plan the same team plan "
          "when they differ only in their own fresher sights (ours)"),
      boolean(
          "team.heard-commitment", "false",
          "a brigade stays on the fire the team heard it spray last cycle (while planned and needed), "
          "instead of the last target in this agent's own plans; the rest from the agent's own knowledge"),
      number("team.keep-plan-max-age", T::kInt, "10", 0, 100000,
             "with team.keep-plan: plan again at least every this many cycles; 0: only on a change"),
      number(
          "team.keep-plan-interval", T::kInt, "0", 0, 1000,
          "with team.keep-plan: a change that does not concern the brigade itself (its target, its tank, a "
          "new fire while it has none) waits for the next cycle that is a multiple of this; 1: plan again "
          "on every change; 0: by team size, 1 up to 16 brigades and 2 above (ours)"),
      number("team.keep-plan-slack", T::kDouble, "20000", 0, 1e8,
             "with team.keep-plan: mm a brigade may move away from its planned target before the team plans "
             "again"),
      boolean(
          "centre.own-plan-first", "true",
          "centre mode: a brigade whose own plan gives it a fire follows that (fresher) plan; the station's "
          "assignment serves brigades the own plan leaves idle"),
      number("centre.own-plan-interval", T::kInt, "0", 0, 1000,
             "centre mode with centre.own-plan-first: a change that does not concern the brigade itself "
             "waits for the next cycle that is a multiple of this (its turn, with centre.own-plan-stagger), "
             "the station's assignment and the kept plan covering it in between; 0: 4 above 16 brigades, "
             "else team.keep-plan-interval's (ours)"),
      boolean(
          "centre.station-between-turns", "true",
          "with centre.own-plan-interval's clock above 1: a change that concerns the brigade itself (its "
          "target gone, its tank, a new fire while it has none) between its turns is met by the station's "
          "fresh assignment when that gives it a fire it knows burning, instead of an own plan out of "
          "turn"),
      boolean("centre.follow-known", "true",
              "with centre.own-plan-first: a brigade whose own plan leaves it without a fire follows the "
              "station's assignment to a fire it knows burning; false: only to a fire it does not know "
              "burning (its own, fresher plan weighed the ones it knows)"),
      boolean("centre.own-plan-stagger", "false",
              "with centre.own-plan-interval's clock: each brigade's turn shifted by its place in the team, "
              "so that every cycle holds a share of the own plans (false: all brigades on the same cycles, "
              "where the model memo serves them together: on the 2,000-building city 18.1 s of CPU against "
              "29.7 s)"),
      number("centre.assignment-timeout", T::kInt, "5", 1, 1000,
             "cycles without an assignment after which a brigade plans for itself"),
      number("radio.channel", T::kInt, "0", 0, 64,
             "radio channel to use; 0 = the first radio channel offered"),
      boolean(
          "radio.speak-first", "true",
          "write Speak/Subscribe before the cycle's one action: a fast command collector may close the step "
          "at the last action and drop what follows (false: action first)"),
      number(
          "radio.turn-fires", T::kInt, "1", 1, 50,
          "fires a brigade's report must have room for; on a channel too narrow for every brigade to have it "
          "each cycle, the brigades take turns (ours)"),
      number(
          "radio.station-share", T::kDouble, "0.4", 0.05, 0.95,
          "centre mode: the most of the channel bandwidth the stations keep for their assignments (each "
          "keeps only what its assignments to every brigade can take; the brigades' reports get the rest)"),
      number("radio.station-relay", T::kDouble, "0", 0, 0.5,
             "centre mode: the share of the channel the stations relay the fires the team reported in (the "
             "newest of each, whoever saw it), taken only when every brigade keeps room for a report of 8 "
             "fires beside it and the assignments; 0: no relay"),
      number("world.report-max-age", T::kInt, "40", 1, 10000,
             "fire information older than this (cycles) is dropped"),
      number("world.confidence-half-life", T::kDouble, "12", 0.5, 10000,
             "cycles after which the confidence in an unconfirmed fire halves (ours)"),
      number("world.confidence-min", T::kDouble, "0.15", 0, 1,
             "fires with a lower confidence are not planned"),
      number("water.refill-low", T::kDouble, "0.25", 0, 1, "go refilling when the tank is below this share"),
      number("water.refill-full", T::kDouble, "0.95", 0, 1, "rest at the refuge or hydrant until this share"),
      number("water.per-m2-degree", T::kDouble, "0.18", 0, 1000,
             "water a fire needs per m² of total area and degree of temperature (resq-fire calibration: 500 "
             "m² at 100 degrees takes 9000 in one step)"),
      number(
          "water.heat-rate", T::kDouble, "25", 0, 1000,
          "degrees a fire gains per cycle, to estimate the temperature of a fire seen earlier or not seen at "
          "all"),
      text("water.model", "auto", {"auto", "resq", "linear"},
           "how a fire's water need is estimated: resq (resq-fire's physics: the temperature grows by a "
           "measured share of itself a cycle by material and fieryness, the water sent since is applied "
           "cycle by cycle, the need is what takes it below 47 degrees next step), linear "
           "(water.per-m2-degree x total area x temperature, water.heat-rate degrees a cycle since it was "
           "seen, less the water sent since), auto (resq where the water is finite, no refuge or hydrant; "
           "linear where brigades refill)"),
      number(
          "water.out-temperature", T::kDouble, "47", 0, 47,
          "water.model resq: the temperature a fire's need cools it to in one step (47, resq-fire's ignition "
          "point: just out; lower: out with a margin, as a building left warm heats its neighbours)"),
      text("water.shot", "need", {"full", "need"},
           "how much water a spray carries: full (min(fire.extinguish.max-sum, tank)), need (the brigade's "
           "even share, among the planned crew in range, of the water that cools the fire to "
           "water.shot-target degrees in the coming step by the resq model, times water.shot-margin; at "
           "least water.shot-min, at most a full shot)"),
      number("water.shot-target", T::kDouble, "0", 0, 47,
             "water.shot need: the temperature a sized spray cools the fire to (0: all its energy)"),
      number("water.shot-margin", T::kDouble, "0.8", 0.5, 10,
             "water.shot need: factor on the sized need (0.8: four fifths of a fire's energy, which leaves a "
             "young fire near 15 degrees, far below resq-fire's 47 of ignition; measured better than 1, 1.25 "
             "and 1.5)"),
      number("water.shot-min", T::kDouble, "500", 0, 3000,
             "water.shot need: the least water a sized spray carries"),
      number("water.shot-isolation", T::kDouble, "0", 0, 1000,
             "water.shot need: a fire with another known fire within this many metres gets a full shot (the "
             "neighbour's radiation relights a building cooled only to its need; 0: off)"),
      boolean("water.book-shots", "true",
              "water.shot need: the team's own account of the water its plan sends books each crew member's "
              "sized share (false: a full shot each, as if sizing were off)"),
      number("water.reserve", T::kDouble, "0.1", 0, 1,
             "with no refuge or hydrant: share of the team's water kept for fires that start later"),
      number(
          "water.max-rounds", T::kDouble, "2", 0.5, 100,
          "a fire is fought only when the team can deliver its need within this many cycles (else the water "
          "is wasted: the fire gains energy faster)"),
      number("water.doomed-within", T::kDouble, "0", 0, 1000,
             "with no refuge or hydrant: a fire within this many metres of a fire the team cannot put out in "
             "time (water.max-rounds) or at all (its need above the team's water) keeps only "
             "water.doomed-share of its value, since it would light again from it (0: off)"),
      number("water.doomed-share", T::kDouble, "0.25", 0, 1,
             "the share of its value a fire next to one the team cannot put out keeps (water.doomed-within)"),
      boolean(
          "water.concentrate", "false",
          "with no refuge or hydrant: fund a fire only when brigades not yet spoken for can deliver its need "
          "within water.max-rounds cycles (false: as far as the water goes)"),
      text("fire.reward", "area", {"area", "threat", "saved"},
           "what putting a fire out is worth to the planner: area (its own area; the funding of finite water "
           "ranks by its area and half its unburnt neighbours'), threat (its area and half its unburnt "
           "neighbours' within 20 m, for both), saved (as threat, its own area counted by the score factor "
           "of the state it is put out into: heating 0.75, burning 0.5, inferno 0.25)"),
      number(
          "search.scouts", T::kInt, "0", 0, 1000,
          "early game: brigades that search the parts of the map nobody has seen instead of fighting a known "
          "fire (fires out of sight grow while unseen)"),
      number("search.scout-until", T::kInt, "15", 0, 100000, "the last cycle with scouts"),
      number("search.scout-unseen-share", T::kDouble, "0.2", 0, 1,
             "scouts go only while at least this share of the buildings has never been seen"),
      boolean(
          "water.hold-thin", "false",
          "a brigade in range of its fire waits while the crew in range this cycle delivers less than both "
          "the fire's need and 1.5 times what it gains in a cycle (such water only slows the fire)"),
      boolean("water.drop-empty", "false",
              "with finite water (no refuge or hydrant) the team plans without brigades whose tank is empty "
              "(they can put nothing out again; they search instead)"),
      boolean(
          "water.presume-out", "true",
          "a fire the water sent since it was last seen covers is not planned for until seen burning again"),
      number("search.view-range", T::kDouble, "30000", 1000, 1e7, "assumed line-of-sight range, mm (§7.3)"),
      number("search.spread", T::kDouble, "60000", 0, 1e8,
             "brigades' search goals are kept this far apart, mm"),
      number("move.range-margin", T::kDouble, "0.9", 0.1, 1,
             "approach a target to this share of max-distance"),
      number("move.building-penalty", T::kDouble, "3", 1, 1000, "path cost factor for crossing buildings"),
  };
  return keys;
}

const ConfigKey* find_config_key(const std::string& name) {
  for (const auto& k : config_keys()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

ConfigTable::ConfigTable() {
  for (const auto& k : config_keys()) values_.set(k.name, k.default_value, "default");
}

void ConfigTable::set(const std::string& key, const std::string& value, const std::string& origin) {
  const ConfigKey* k = find_config_key(key);
  if (k == nullptr) throw ConfigError(key, origin + ": unknown config key '" + key + "' (see --help)");
  Config next = values_;
  next.set(key, std::string(values::trim(value)), origin);
  check(*k, next);
  values_ = std::move(next);
}

void ConfigTable::apply_override(const std::string& kv) {
  const ConfigLine l = parse_config_override(kv, "--set");
  set(l.key, l.value, l.origin);
}

void ConfigTable::load_text(const std::string& text, const std::string& source) {
  for (const ConfigLine& l : parse_config_text(text, source)) set(l.key, l.value, l.origin);
}

void ConfigTable::load_file(const std::string& path) { load_text(read_config_file(path), path); }

const std::string& ConfigTable::get(const std::string& key) const {
  const std::string* v = values_.find(key);
  if (v == nullptr) throw ConfigError(key, "unknown config key '" + key + "'");
  return *v;
}

// The values were checked when set: the typed views cannot fail on a known key, and an unknown one is an error
// (get() throws), never a silent 0.
int ConfigTable::get_int(const std::string& key) const {
  return (void)get(key), values_.get_int(key, 0);
}
double ConfigTable::get_double(const std::string& key) const {
  return (void)get(key), values_.get_double(key, 0);
}
bool ConfigTable::get_bool(const std::string& key) const {
  return (void)get(key), values_.get_bool(key, false);
}

AgentSettings ConfigTable::settings() const {
  AgentSettings s;
  s.host = get("kernel.host");
  s.port = get_int("kernel.port");
  s.timesteps = get_int("kernel.timesteps");
  s.fire_brigades = get_int("launcher.fire-brigades");
  s.fire_stations = get_int("launcher.fire-stations");
  s.log_level = get("launcher.log-level");
  s.decision_log = get("launcher.decision-log");
  s.mode = get("team.mode");
  s.planner = get("team.planner");
  s.planner_params = get("team.planner-params");
  s.horizon_cap = get_int("team.horizon-cap");
  s.threads = get_int("launcher.threads");
  s.agents_per_connection = get_int("launcher.agents-per-connection");
  s.start_time = get_int("team.start-time");
  s.think_share = get_double("team.think-share");
  s.think_time_ms = get_int("team.think-time");
  s.seed = get_int("team.seed");
  s.assignment_timeout = get_int("centre.assignment-timeout");
  s.radio_channel = get_int("radio.channel");
  s.station_bandwidth_share = get_double("radio.station-share");
  s.station_relay_share = get_double("radio.station-relay");
  s.turn_fires = get_int("radio.turn-fires");
  s.speak_first = get_bool("radio.speak-first");
  s.report_max_age = get_int("world.report-max-age");
  s.confidence_half_life = get_double("world.confidence-half-life");
  s.confidence_min = get_double("world.confidence-min");
  s.refill_low = get_double("water.refill-low");
  s.refill_full = get_double("water.refill-full");
  s.own_plan_first = get_bool("centre.own-plan-first");
  s.station_between_turns = get_bool("centre.station-between-turns");
  s.follow_known = get_bool("centre.follow-known");
  s.centre_plan_interval = get_int("centre.own-plan-interval");
  s.centre_plan_stagger = get_bool("centre.own-plan-stagger");
  s.keep_plan = get_bool("team.keep-plan");
  s.plan_memo = get_bool("team.plan-memo");
  s.common_knowledge = get_bool("team.common-knowledge");
  s.heard_commitment = get_bool("team.heard-commitment");
  s.keep_plan_max_age = get_int("team.keep-plan-max-age");
  s.keep_plan_slack_mm = get_double("team.keep-plan-slack");
  s.keep_plan_interval = get_int("team.keep-plan-interval");
  s.water_per_m2_degree = get_double("water.per-m2-degree");
  s.water_heat_rate = get_double("water.heat-rate");
  const std::string& water_model = get("water.model");
  s.water_model = water_model == "resq"     ? WaterModel::kResq
                  : water_model == "linear" ? WaterModel::kLinear
                                            : WaterModel::kAuto;
  s.out_temperature = get_double("water.out-temperature");
  s.size_shots = get("water.shot") == "need";
  s.shot_target = get_double("water.shot-target");
  s.shot_margin = get_double("water.shot-margin");
  s.shot_min = get_double("water.shot-min");
  s.shot_isolation_m = get_double("water.shot-isolation");
  s.book_shots = get_bool("water.book-shots");
  s.water_reserve = get_double("water.reserve");
  s.water_max_rounds = get_double("water.max-rounds");
  s.doomed_within_m = get_double("water.doomed-within");
  s.doomed_share = get_double("water.doomed-share");
  s.concentrate = get_bool("water.concentrate");
  const std::string& reward = get("fire.reward");
  s.fire_reward = reward == "threat"  ? FireReward::kThreat
                  : reward == "saved" ? FireReward::kSaved
                                      : FireReward::kArea;
  s.presume_out = get_bool("water.presume-out");
  s.drop_empty = get_bool("water.drop-empty");
  s.hold_thin = get_bool("water.hold-thin");
  s.scouts = get_int("search.scouts");
  s.scout_until = get_int("search.scout-until");
  s.scout_unseen_share = get_double("search.scout-unseen-share");
  s.los_range_mm = get_double("search.view-range");
  s.search_spread_mm = get_double("search.spread");
  s.range_margin = get_double("move.range-margin");
  s.building_path_penalty = get_double("move.building-penalty");
  parse_param_list(s.planner_params, "team.planner-params");  // validates the syntax at start-up
  return s;
}

std::string ConfigTable::render_default_file() {
  std::ostringstream os;
  os << "# rcrs-fire-agent configuration (key: value). Generated from the config table (--print-config); every "
        "key can\n"
        "# also be given on the command line as --set key=value. Booleans: "
     << values::kBoolSpellings << ".\n";
  for (const auto& k : config_keys()) {
    os << "\n# " << k.help << " [" << describe(k) << (k.flags.empty() ? "" : "; flag " + k.flags) << "]\n"
       << k.name << ": " << k.default_value << "\n";
  }
  return os.str();
}

std::string ConfigTable::help_text() {
  std::ostringstream os;
  os << "Config keys (file 'key: value' or --set key=value; booleans " << values::kBoolSpellings << "):\n";
  for (const auto& k : config_keys()) {
    os << "  " << k.name << " (" << describe(k) << ", default '" << k.default_value << "'"
       << (k.flags.empty() ? "" : ", flag " + k.flags) << "): " << k.help << "\n";
  }
  return os.str();
}

std::map<std::string, std::string> parse_param_list(const std::string& text, const std::string& key) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (values::trim(item).empty()) continue;
    const ConfigLine l = parse_config_override(item, "config key '" + key + "'");
    out[l.key] = l.value;
  }
  return out;
}

}  // namespace rcrs::agent
