#include "mini_kernel/kernel_config.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rcrs::kernel {
namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

}  // namespace

KernelConfig::KernelConfig() {
  const char* defaults = R"(
kernel.timesteps: 300
kernel.agents.think-time: 1000
kernel.agents.ignoreuntil: 3
kernel.startup.connect-time: 300000
kernel.perception: rescuecore2.standard.kernel.LineOfSightPerception
kernel.communication-model: rescuecore2.standard.kernel.comms.ChannelCommunicationModel
fire.tank.maximum: 15000
fire.tank.refill_rate: 1500
fire.tank.refill_hydrant_rate: 400
fire.extinguish.max-sum: 3000
fire.extinguish.max-distance: 50000
comms.channels.count: 4
comms.channels.max.platoon: 1
comms.channels.max.centre: 2
comms.channels.0.type: voice
comms.channels.0.range: 30000
comms.channels.0.messages.size: 256
comms.channels.0.messages.max: 1
comms.channels.1.type: radio
comms.channels.1.bandwidth: 1024
comms.channels.2.type: radio
comms.channels.2.bandwidth: 1024
comms.channels.3.type: radio
comms.channels.3.bandwidth: 1024
clear.repair.rate: 15
clear.repair.distance: 10000
clear.repair.rad: 2000
perception.los.max-distance: 30000
perception.los.ray-count: 72
perception.los.precision.hp: 1000
perception.los.precision.damage: 50
random.seed: 1023
kernel-move.distance-per-step: 40000
)";
  parse(defaults, "<defaults>");
}

void KernelConfig::parse(std::string_view text, std::string_view origin) {
  std::istringstream in{std::string(text)};
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::string t = trim(line);
    if (t.empty() || t[0] == '!') continue;
    auto sep = t.find_first_of(":=");
    if (sep == std::string::npos) {
      throw std::runtime_error(std::string(origin) + ":" + std::to_string(lineno) +
                               ": expected 'key: value', got '" + t + "'");
    }
    std::string key = trim(std::string_view(t).substr(0, sep));
    // "key +: value" (append) is treated as a plain assignment.
    if (!key.empty() && key.back() == '+') key = trim(std::string_view(key).substr(0, key.size() - 1));
    if (key.empty()) {
      throw std::runtime_error(std::string(origin) + ":" + std::to_string(lineno) + ": empty key");
    }
    values_[key] = trim(std::string_view(t).substr(sep + 1));
  }
}

void KernelConfig::load_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read config file " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  parse(ss.str(), file.string());
}

std::string KernelConfig::get(const std::string& key, const std::string& fallback) const {
  auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

std::int64_t KernelConfig::get_int(const std::string& key, std::int64_t fallback) const {
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const std::string& v = it->second;
  std::int64_t out = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || p != v.data() + v.size()) {
    throw std::runtime_error("config key " + key + ": '" + v + "' is not an integer");
  }
  return out;
}

double KernelConfig::get_double(const std::string& key, double fallback) const {
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  try {
    std::size_t used = 0;
    double d = std::stod(it->second, &used);
    if (used != it->second.size()) throw std::invalid_argument("trailing");
    return d;
  } catch (const std::exception&) {
    throw std::runtime_error("config key " + key + ": '" + it->second + "' is not a number");
  }
}

bool KernelConfig::get_bool(const std::string& key, bool fallback) const {
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  std::string v = it->second;
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
  if (v == "true" || v == "t" || v == "yes" || v == "y" || v == "1") return true;
  if (v == "false" || v == "f" || v == "no" || v == "n" || v == "0") return false;
  throw std::runtime_error("config key " + key + ": '" + it->second + "' is not a boolean");
}

std::map<std::string, std::string> KernelConfig::agent_config(const AgentCounts& counts) const {
  static const char* const kPlain[] = {"kernel.agents.think-time",       "kernel.agents.ignoreuntil",
                                       "kernel.startup.connect-time",    "fire.tank.maximum",
                                       "fire.tank.refill_rate",          "fire.tank.refill_hydrant_rate",
                                       "fire.extinguish.max-sum",        "fire.extinguish.max-distance",
                                       "comms.channels.count",           "comms.channels.max.platoon",
                                       "comms.channels.max.centre",      "clear.repair.rate",
                                       "clear.repair.distance",          "clear.repair.rad",
                                       "perception.los.max-distance",    "perception.los.precision.hp",
                                       "perception.los.precision.damage"};
  std::map<std::string, std::string> out;
  for (const char* k : kPlain) {
    if (auto it = values_.find(k); it != values_.end()) out[k] = it->second;
  }
  static const char* const kChannelKeys[] = {"type", "range", "messages.size", "messages.max", "bandwidth"};
  const std::int64_t channels = get_int("comms.channels.count", 0);
  for (std::int64_t c = 0; c < channels; ++c) {
    for (const char* s : kChannelKeys) {
      std::string k = "comms.channels." + std::to_string(c) + "." + s;
      if (auto it = values_.find(k); it != values_.end()) out[k] = it->second;
    }
  }
  out["kernel.perception"] = "rescuecore2.standard.kernel.LineOfSightPerception";
  out["kernel.communication-model"] = "rescuecore2.standard.kernel.comms.ChannelCommunicationModel";
  out["scenario.agents.fb"] = std::to_string(counts.fb);
  out["scenario.agents.fs"] = std::to_string(counts.fs);
  out["scenario.agents.at"] = std::to_string(counts.at);
  out["scenario.agents.ac"] = std::to_string(counts.ac);
  out["scenario.agents.pf"] = std::to_string(counts.pf);
  out["scenario.agents.po"] = std::to_string(counts.po);
  return out;
}

}  // namespace rcrs::kernel
