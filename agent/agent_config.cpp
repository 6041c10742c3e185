#include "agent/agent_config.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rcrs::agent {

namespace {

using T = ConfigType;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

const char* type_name(ConfigType t) {
  switch (t) {
    case T::kInt:
      return "int";
    case T::kDouble:
      return "double";
    case T::kBool:
      return "bool";
    case T::kString:
      return "string";
  }
  return "?";
}

const ConfigKey* find_key(const std::string& name) {
  for (const auto& k : config_keys()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

bool parse_bool(const std::string& v, bool& out) {
  std::string l = v;
  std::transform(l.begin(), l.end(), l.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (l == "true" || l == "t" || l == "yes" || l == "y" || l == "1") {
    out = true;
    return true;
  }
  if (l == "false" || l == "f" || l == "no" || l == "n" || l == "0") {
    out = false;
    return true;
  }
  return false;
}

bool parse_number(const std::string& v, bool integer, double& out) {
  if (v.empty()) return false;
  errno = 0;
  char* end = nullptr;
  if (integer) {
    const long long x = std::strtoll(v.c_str(), &end, 10);
    if (errno != 0 || end == nullptr || *end != '\0') return false;
    out = static_cast<double>(x);
  } else {
    const double x = std::strtod(v.c_str(), &end);
    if (errno != 0 || end == nullptr || *end != '\0' || !std::isfinite(x)) return false;
    out = x;
  }
  return true;
}

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

const std::vector<ConfigKey>& config_keys() {
  // The one table. Ranges are inclusive. Defaults marked (ours) are this project's choices (paper.md).
  static const std::vector<ConfigKey> keys = {
      {"kernel.host", T::kString, "localhost", 0, 0, {}, "kernel host name or address (-h/--host)"},
      {"kernel.port", T::kInt, "27931", 1, 65535, {}, "kernel TCP port (-p/--port)"},
      {"kernel.timesteps",
       T::kInt,
       "300",
       1,
       100000,
       {},
       "run length in steps; the kernel does not send it (rcrs-protocol.md §9)"},
      {"team.mode",
       T::kString,
       "centre",
       0,
       0,
       {"centre", "decentralised"},
       "centre: the fire station plans for all; decentralised: every brigade plans (--mode)"},
      {"team.planner", T::kString, "spatap_ext", 0, 0, {}, "registered planner name (--planner)"},
      {"team.planner-params", T::kString, "", 0, 0, {}, "planner parameters as name=value,name=value"},
      {"team.start-time",
       T::kInt,
       "0",
       0,
       100000,
       {},
       "brigades stay idle (Rest) before this step (--start-time)"},
      {"team.think-share",
       T::kDouble,
       "0.5",
       0.01,
       0.9,
       {},
       "share of kernel.agents.think-time given to the planner (ours: 0.5)"},
      {"team.think-time",
       T::kInt,
       "1000",
       10,
       60000,
       {},
       "think time in ms when the kernel config has no kernel.agents.think-time"},
      {"team.seed", T::kInt, "1", 0, 2147483647, {}, "seed for tie-breaking and search"},
      {"centre.own-plan-first",
       T::kBool,
       "true",
       0,
       1,
       {},
       "centre mode: a brigade whose own plan gives it a fire follows that (fresher) plan; the station's assignment "
       "serves brigades the own plan leaves idle"},
      {"centre.assignment-timeout",
       T::kInt,
       "5",
       1,
       1000,
       {},
       "cycles without an assignment after which a brigade plans for itself"},
      {"radio.channel", T::kInt, "0", 0, 64, {}, "radio channel to use; 0 = the first radio channel offered"},
      {"radio.speak-first",
       T::kBool,
       "true",
       0,
       0,
       {},
       "write Speak/Subscribe before the cycle's one action: a fast command collector may close the step at "
       "the last action and drop what follows (false: action first)"},
      {"radio.station-share",
       T::kDouble,
       "0.4",
       0.05,
       0.95,
       {},
       "share of the channel bandwidth left to the station's assignments in centre mode"},
      {"world.report-max-age",
       T::kInt,
       "40",
       1,
       10000,
       {},
       "fire information older than this (cycles) is dropped"},
      {"world.confidence-half-life",
       T::kDouble,
       "12",
       0.5,
       10000,
       {},
       "cycles after which the confidence in an unconfirmed fire halves (ours)"},
      {"world.confidence-min", T::kDouble, "0.15", 0, 1, {}, "fires with a lower confidence are not planned"},
      {"water.refill-low", T::kDouble, "0.25", 0, 1, {}, "go refilling when the tank is below this share"},
      {"water.refill-full", T::kDouble, "0.95", 0, 1, {}, "rest at the refuge or hydrant until this share"},
      {"water.per-m2-degree",
       T::kDouble,
       "0.18",
       0,
       1000,
       {},
       "water a fire needs per m² of total area and degree of temperature (resq-fire calibration: 500 m² at 100 "
       "degrees takes 9000 in one step)"},
      {"water.heat-rate",
       T::kDouble,
       "25",
       0,
       1000,
       {},
       "degrees a fire gains per cycle, to estimate the temperature of a fire seen earlier or not seen at all"},
      {"water.reserve",
       T::kDouble,
       "0.1",
       0,
       1,
       {},
       "with no refuge or hydrant: share of the team's water kept for fires that start later"},
      {"water.max-rounds",
       T::kDouble,
       "2",
       0.5,
       100,
       {},
       "a fire is fought only when the team can deliver its need within this many cycles (else the water is "
       "wasted: the fire gains energy faster)"},
      {"search.view-range", T::kDouble, "30000", 1000, 1e7, {}, "assumed line-of-sight range, mm (§7.3)"},
      {"search.spread",
       T::kDouble,
       "60000",
       0,
       1e8,
       {},
       "brigades' search goals are kept this far apart, mm"},
      {"move.range-margin", T::kDouble, "0.9", 0.1, 1, {}, "approach a target to this share of max-distance"},
      {"move.building-penalty", T::kDouble, "3", 1, 1000, {}, "path cost factor for crossing buildings"},
  };
  return keys;
}

ConfigTable::ConfigTable() {
  for (const auto& k : config_keys()) values_[k.name] = k.default_value;
}

void ConfigTable::set(const std::string& key, const std::string& raw, const std::string& source) {
  const ConfigKey* k = find_key(key);
  if (k == nullptr) throw ConfigFileError(source + ": unknown config key '" + key + "'");
  const std::string value = trim(raw);
  const std::string where = source + ": key '" + key + "' (" + type_name(k->type) + ")";
  switch (k->type) {
    case T::kBool: {
      bool b = false;
      if (!parse_bool(value, b)) throw ConfigFileError(where + ": '" + value + "' is not a bool");
      break;
    }
    case T::kInt:
    case T::kDouble: {
      double x = 0;
      if (!parse_number(value, k->type == T::kInt, x)) {
        throw ConfigFileError(where + ": '" + value + "' is not a" +
                              (k->type == T::kInt ? "n int" : " number"));
      }
      if (x < k->min || x > k->max) {
        throw ConfigFileError(where + ": " + value + " is outside [" + format_number(k->min) + ", " +
                              format_number(k->max) + "]");
      }
      break;
    }
    case T::kString:
      if (!k->choices.empty() && std::find(k->choices.begin(), k->choices.end(), value) == k->choices.end()) {
        std::string list;
        for (const auto& c : k->choices) list += (list.empty() ? "" : "|") + c;
        throw ConfigFileError(where + ": '" + value + "' is not one of " + list);
      }
      break;
  }
  values_[key] = value;
}

void ConfigTable::apply_override(const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigFileError("--set: '" + kv + "' is not key=value");
  }
  set(trim(kv.substr(0, eq)), kv.substr(eq + 1), "--set");
}

void ConfigTable::load_text(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto colon = line.find(':');
    const std::string where = source + ":" + std::to_string(n);
    if (colon == std::string::npos || colon == 0)
      throw ConfigFileError(where + ": expected 'key: value', got '" + line + "'");
    set(trim(line.substr(0, colon)), line.substr(colon + 1), where);
  }
}

void ConfigTable::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigFileError(path + ": cannot open config file");
  std::ostringstream os;
  os << in.rdbuf();
  load_text(os.str(), path);
}

const std::string& ConfigTable::get(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw ConfigFileError("unknown config key '" + key + "'");
  return it->second;
}

int ConfigTable::get_int(const std::string& key) const {
  return std::atoi(get(key).c_str());
}
double ConfigTable::get_double(const std::string& key) const {
  return std::strtod(get(key).c_str(), nullptr);
}
bool ConfigTable::get_bool(const std::string& key) const {
  bool b = false;
  parse_bool(get(key), b);
  return b;
}

AgentSettings ConfigTable::settings() const {
  AgentSettings s;
  s.host = get("kernel.host");
  s.port = get_int("kernel.port");
  s.timesteps = get_int("kernel.timesteps");
  s.mode = get("team.mode");
  s.planner = get("team.planner");
  s.planner_params = get("team.planner-params");
  s.start_time = get_int("team.start-time");
  s.think_share = get_double("team.think-share");
  s.think_time_ms = get_int("team.think-time");
  s.seed = get_int("team.seed");
  s.assignment_timeout = get_int("centre.assignment-timeout");
  s.radio_channel = get_int("radio.channel");
  s.station_bandwidth_share = get_double("radio.station-share");
  s.speak_first = get_bool("radio.speak-first");
  s.report_max_age = get_int("world.report-max-age");
  s.confidence_half_life = get_double("world.confidence-half-life");
  s.confidence_min = get_double("world.confidence-min");
  s.refill_low = get_double("water.refill-low");
  s.refill_full = get_double("water.refill-full");
  s.own_plan_first = get_bool("centre.own-plan-first");
  s.water_per_m2_degree = get_double("water.per-m2-degree");
  s.water_heat_rate = get_double("water.heat-rate");
  s.water_reserve = get_double("water.reserve");
  s.water_max_rounds = get_double("water.max-rounds");
  s.los_range_mm = get_double("search.view-range");
  s.search_spread_mm = get_double("search.spread");
  s.range_margin = get_double("move.range-margin");
  s.building_path_penalty = get_double("move.building-penalty");
  parse_param_list(s.planner_params, "team.planner-params");  // validates the syntax at start-up
  return s;
}

std::string ConfigTable::render_default_file() {
  std::ostringstream os;
  os << "# rcrs-fire-agent configuration (key: value). Generated from the config table; every key can also "
        "be\n"
        "# given on the command line as --set key=value.\n";
  for (const auto& k : config_keys()) {
    os << "\n# " << k.help << " [" << type_name(k.type);
    if (k.type == T::kInt || k.type == T::kDouble)
      os << ", " << format_number(k.min) << ".." << format_number(k.max);
    if (!k.choices.empty()) {
      os << ":";
      for (const auto& c : k.choices) os << " " << c;
    }
    os << "]\n" << k.name << ": " << k.default_value << "\n";
  }
  return os.str();
}

std::string ConfigTable::help_text() {
  std::ostringstream os;
  os << "Config keys (file 'key: value' or --set key=value):\n";
  for (const auto& k : config_keys()) {
    os << "  " << k.name << " (" << type_name(k.type) << ", default '" << k.default_value << "'";
    if (k.type == T::kInt || k.type == T::kDouble)
      os << ", " << format_number(k.min) << ".." << format_number(k.max);
    os << "): " << k.help << "\n";
  }
  return os.str();
}

std::map<std::string, std::string> parse_param_list(const std::string& text, const std::string& key) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    item = trim(item);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigFileError("key '" + key + "': '" + item + "' is not name=value");
    out[trim(item.substr(0, eq))] = trim(item.substr(eq + 1));
  }
  return out;
}

}  // namespace rcrs::agent
