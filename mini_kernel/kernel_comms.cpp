#include "mini_kernel/kernel_comms.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace rcrs::kernel {
namespace {

double noise_p(const KernelConfig& c, const std::string& prefix) {
  if (!c.has(prefix + ".p")) return 0;
  if (!c.get_bool(prefix + ".use", true)) return 0;
  return std::clamp(c.get_double(prefix + ".p", 0), 0.0, 1.0);
}

}  // namespace

CommsModel::CommsModel(const KernelConfig& config, std::uint64_t seed,
                       std::optional<JavaMersenneTwister> kernel_random)
    : rng_(seed), twister_(std::move(kernel_random)) {
  const std::int64_t count = config.get_int("comms.channels.count", 0);
  if (count < 0 || count > 1000) throw std::runtime_error("config key comms.channels.count: out of range");
  max_platoon_ = config.get_int("comms.channels.max.platoon", 1);
  max_centre_ = config.get_int("comms.channels.max.centre", 2);
  for (std::int64_t i = 0; i < count; ++i) {
    const std::string p = "comms.channels." + std::to_string(i) + ".";
    Channel ch;
    const std::string type = config.get(p + "type", i == 0 ? "voice" : "radio");
    if (type != "voice" && type != "radio") {
      throw std::runtime_error("config key " + p + "type: '" + type + "' is neither voice nor radio");
    }
    ch.voice = type == "voice";
    ch.range = config.get_int(p + "range", 30000);
    ch.size = config.get_int(p + "messages.size", 256);
    ch.max = config.get_int(p + "messages.max", 1);
    ch.bandwidth = config.get_int(p + "bandwidth", 1024);
    ch.noise.input_failure = noise_p(config, p + "noise.input.failure");
    ch.noise.input_dropout = noise_p(config, p + "noise.input.dropout");
    ch.noise.output_failure = noise_p(config, p + "noise.output.failure");
    ch.noise.output_dropout = noise_p(config, p + "noise.output.dropout");
    channels_.push_back(ch);
  }
  members_.assign(channels_.size(), {});
  most_members_.assign(channels_.size(), 0);
}

std::vector<std::int32_t> CommsModel::subscriptions(EntityId id) const {
  auto it = subs_.find(id);
  return it == subs_.end() ? std::vector<std::int32_t>{} : it->second;
}

std::map<EntityId, std::vector<AKSpeak>> CommsModel::process(const std::vector<AKSubscribe>& subscribes,
                                                             const std::vector<AKSpeak>& speaks,
                                                             const std::vector<CommsParticipant>& receivers,
                                                             RejectCounters& counters) {
  std::map<EntityId, const CommsParticipant*> by_id;
  for (const auto& r : receivers) by_id[r.id] = &r;
  subscribe(subscribes, by_id, counters);
  // 2. Speaks, ascending sender id, arrival order within a sender.
  std::vector<const AKSpeak*> order;
  for (const AKSpeak& s : speaks) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(),
                   [](const AKSpeak* a, const AKSpeak* b) { return a->agent_id < b->agent_id; });
  std::vector<std::int64_t> used(channels_.size(), 0);
  std::map<EntityId, std::int64_t> voice_count;
  std::map<EntityId, std::vector<AKSpeak>> heard;
  for (const AKSpeak* sp : order) {
    const EntityId from = sp->agent_id;
    if (sp->message.empty()) {
      counters.add(reason::kSpeakEmpty, from);
      continue;
    }
    if (sp->channel < 0 || sp->channel >= static_cast<std::int32_t>(channels_.size())) {
      counters.add(reason::kSpeakBadChannel, from);
      continue;
    }
    const Channel& ch = channels_[sp->channel];
    auto sender_it = by_id.find(from);
    const CommsParticipant* sender = sender_it == by_id.end() ? nullptr : sender_it->second;
    if (ch.voice) {
      if (!sender || !sender->human) {
        counters.add(reason::kVoiceNotHuman, from);
        continue;
      }
      if (static_cast<std::int64_t>(sp->message.size()) > ch.size) {
        counters.add(reason::kVoiceTooLong, from);
        continue;
      }
      if (++voice_count[from] > ch.max) {
        counters.add(reason::kVoiceTooMany, from);
        continue;
      }
    } else {
      // As rcrs-server's RadioChannel: every message spoken counts against the bandwidth, the ones it discards
      // and the ones input noise destroys too, so once a channel is over its bandwidth it carries nothing more.
      const auto bytes = static_cast<std::int64_t>(sp->message.size());
      used[sp->channel] += bytes;
      if (used[sp->channel] > ch.bandwidth) {
        counters.add(reason::kRadioBandwidth, from);
        continue;
      }
    }
    transmit(*sp, ch, sender, receivers, counters, heard);
  }
  return heard;
}

bool CommsModel::draw(double p) {
  if (p <= 0) return false;
  if (twister_) return twister_->next_double() < p;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return u(rng_) < p;
}

void CommsModel::transmit(const AKSpeak& sp, const Channel& ch, const CommsParticipant* sender,
                          const std::vector<CommsParticipant>& receivers, RejectCounters& counters,
                          std::map<EntityId, std::vector<AKSpeak>>& heard) {
  const EntityId from = sp.agent_id;
  AKSpeak msg = sp;
  if (draw(ch.noise.input_failure)) {
    counters.add(reason::kNoiseFailure, from);
    return;
  }
  if (draw(ch.noise.input_dropout)) {
    counters.add(reason::kNoiseDropout, from);
    msg.message.clear();
  }
  auto deliver = [&](EntityId to) {
    if (draw(ch.noise.output_failure)) {
      counters.add(reason::kNoiseFailure, from);
      return;
    }
    AKSpeak copy = msg;
    if (draw(ch.noise.output_dropout)) {
      counters.add(reason::kNoiseDropout, from);
      copy.message.clear();
    }
    heard[to].push_back(std::move(copy));
  };
  if (ch.voice) {
    for (const auto& r : receivers) {
      if (!r.human) continue;
      if (std::hypot(r.x - sender->x, r.y - sender->y) <= static_cast<double>(ch.range)) deliver(r.id);
    }
  } else {
    // The channel's subscriber set in the real kernel's HashSet order: bucket, then insertion order.
    const std::uint32_t cap = java_grown_table(most_members_[sp.channel]);
    std::vector<EntityId> order = members_[sp.channel];
    std::stable_sort(order.begin(), order.end(),
                     [cap](EntityId a, EntityId b) { return java_bucket(a, cap) < java_bucket(b, cap); });
    for (EntityId id : order) deliver(id);
  }
}

void CommsModel::subscribe(const std::vector<AKSubscribe>& subscribes,
                           const std::map<EntityId, const CommsParticipant*>& by_id, RejectCounters& counters) {
  // 1. Subscriptions (replace; too many → the whole subscribe ignored; unknown channels skipped), in ascending
  // agent id as the real kernel collects its agents' commands: the subscriber sets' order, and so the order of
  // the noise draws, does not depend on which connection's command arrived first.
  std::vector<const AKSubscribe*> order;
  for (const AKSubscribe& s : subscribes) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(),
                   [](const AKSubscribe* a, const AKSubscribe* b) { return a->agent_id < b->agent_id; });
  for (const AKSubscribe* sp : order) {
    const AKSubscribe& s = *sp;
    auto it = by_id.find(s.agent_id);
    const bool centre = it != by_id.end() && it->second->centre;
    const std::int64_t limit = centre ? max_centre_ : max_platoon_;
    if (static_cast<std::int64_t>(s.channels.size()) > limit) {
      counters.add(reason::kSubscribeTooMany, s.agent_id);
      continue;
    }
    std::vector<std::int32_t> keep;
    for (std::int32_t c : s.channels) {
      if (c >= 0 && c < static_cast<std::int32_t>(channels_.size()) && !channels_[c].voice) keep.push_back(c);
    }
    subs_[s.agent_id] = keep;
    // The real kernel takes the agent off every channel, then onto the requested ones.
    for (std::size_t c = 0; c < members_.size(); ++c) {
      auto& m = members_[c];
      m.erase(std::remove(m.begin(), m.end(), s.agent_id), m.end());
    }
    for (std::int32_t c : keep) {
      auto& m = members_[static_cast<std::size_t>(c)];
      if (std::find(m.begin(), m.end(), s.agent_id) == m.end()) m.push_back(s.agent_id);
      most_members_[static_cast<std::size_t>(c)] =
          std::max(most_members_[static_cast<std::size_t>(c)], m.size());
    }
  }
}

}  // namespace rcrs::kernel
