#include "mini_kernel/kernel_config.h"

namespace rcrs::kernel {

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
comms.channels.0.noise.input.dropout.p: 0.1
comms.channels.1.noise.input.failure.p: 0.1
comms.channels.1.noise.output.dropout.p: 0.05
comms.channels.2.noise.input.failure.p: 0.1
comms.channels.2.noise.output.dropout.p: 0.05
comms.channels.3.noise.input.failure.p: 0.1
comms.channels.3.noise.output.dropout.p: 0.05
clear.repair.rate: 15
clear.repair.distance: 10000
clear.repair.rad: 2000
perception.los.max-distance: 30000
perception.los.ray-count: 72
perception.los.precision.hp: 1000
perception.los.precision.damage: 50
random.seed: 1023
kernel-move.distance-per-step: 40000
gis.map.floor-placement.random: true
gis.map.floor-placement.random.floor-rate.1: 2
gis.map.floor-placement.random.floor-rate.2: 1
gis.map.floor-placement.random.floor-rate.3: 1
gis.map.building-code-placement.random: true
gis.map.building-code-placement.random.code-rate.0: 75
gis.map.building-code-placement.random.code-rate.1: 20
gis.map.building-code-placement.random.code-rate.2: 5
)";
  parse(defaults, "<defaults>");
}

void KernelConfig::parse(std::string_view text, std::string_view origin) { config_.load_text(text, origin); }

void KernelConfig::load_file(const std::filesystem::path& file) { config_.load_file(file.string()); }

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
    if (auto it = config_.data().find(k); it != config_.data().end()) out[k] = it->second;
  }
  static const char* const kChannelKeys[] = {"type", "range", "messages.size", "messages.max", "bandwidth"};
  const std::int64_t channels = get_int("comms.channels.count", 0);
  for (std::int64_t c = 0; c < channels; ++c) {
    for (const char* s : kChannelKeys) {
      std::string k = "comms.channels." + std::to_string(c) + "." + s;
      if (auto it = config_.data().find(k); it != config_.data().end()) out[k] = it->second;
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
