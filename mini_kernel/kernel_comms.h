#pragma once
/// @file The mini kernel's ChannelCommunicationModel (rcrs-protocol.md §11): subscriptions, voice range,
/// radio bandwidth per channel and step (ascending sender id), seeded input/output noise, hearing next step.

#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <vector>

#include "mini_kernel/java_random.h"
#include "mini_kernel/kernel_config.h"
#include "mini_kernel/kernel_counters.h"
#include "rcrs_protocol/entity.h"
#include "rcrs_protocol/messages.h"

namespace rcrs::kernel {

/// Noise probabilities of one channel (`comms.channels.N.noise.{input,output}.{failure,dropout}.{use,p}`).
struct ChannelNoise {
  double input_failure = 0;   ///< Message vanishes (once per message).
  double input_dropout = 0;   ///< Message delivered empty (once per message).
  double output_failure = 0;  ///< Lost for one receiver.
  double output_dropout = 0;  ///< Delivered empty to one receiver.
};

/// One channel of the config.
struct Channel {
  bool voice = false;          ///< Type voice (else radio).
  std::int64_t range = 0;      ///< Voice range, mm.
  std::int64_t size = 0;       ///< Voice: maximum message size, bytes.
  std::int64_t max = 0;        ///< Voice: maximum messages per agent and step.
  std::int64_t bandwidth = 0;  ///< Radio: bytes per step, all agents together.
  ChannelNoise noise;          ///< Noise.
};

/// What the comms model needs to know about an agent.
struct CommsParticipant {
  EntityId id = 0;      ///< Entity id.
  bool human = false;   ///< FB, AT, PF or civilian (hears voice); false for centres.
  bool centre = false;  ///< Centre: max.centre subscriptions.
  double x = 0, y = 0;  ///< Position, mm.
};

/// Channels, subscriptions and the per-step delivery of AKSpeak.
class CommsModel {
 public:
  /// Reads `comms.channels.*` from the config. The noise draws from `kernel_random` when given (the real
  /// kernel's generator, as the GIS left it: its radio noise draws from it, message by message and receiver by
  /// receiver), otherwise from a generator seeded with `seed`.
  CommsModel(const KernelConfig& config, std::uint64_t seed,
             std::optional<JavaMersenneTwister> kernel_random = std::nullopt);

  /// Processes one step's filtered Subscribe and Speak commands (subscribes first, then speaks by ascending
  /// sender id and arrival order) and returns what each receiver hears. `who` looks up a participant by id
  /// (nullptr when unknown); `receivers` are every entity that can hear (agents and other humans).
  std::map<EntityId, std::vector<AKSpeak>> process(const std::vector<AKSubscribe>& subscribes,
                                                   const std::vector<AKSpeak>& speaks,
                                                   const std::vector<CommsParticipant>& receivers,
                                                   RejectCounters& counters);
  /// An agent's current radio subscriptions.
  std::vector<std::int32_t> subscriptions(EntityId id) const;
  /// The configured channels (index = channel number).
  const std::vector<Channel>& channels() const { return channels_; }

 private:
  // Step 1 of process(): subscriptions replace the old ones (too many: ignored; unknown channels skipped).
  void subscribe(const std::vector<AKSubscribe>& subscribes,
                 const std::map<EntityId, const CommsParticipant*>& by_id, RejectCounters& counters);
  // A speak admitted on its channel goes through the channel's noise to its receivers.
  void transmit(const AKSpeak& sp, const Channel& ch, const CommsParticipant* sender,
                const std::vector<CommsParticipant>& receivers, RejectCounters& counters,
                std::map<EntityId, std::vector<AKSpeak>>& heard);
  // True with probability p (a draw from rng_ only when p > 0).
  bool draw(double p);
  std::vector<Channel> channels_;
  std::int64_t max_platoon_ = 1;
  std::int64_t max_centre_ = 2;
  std::map<EntityId, std::vector<std::int32_t>> subs_;
  // Per channel, its subscribers in the order of the real kernel's HashSet (insertion order within a
  // bucket), and the most it ever held (the set's table never shrinks).
  std::vector<std::vector<EntityId>> members_;
  std::vector<std::size_t> most_members_;
  std::mt19937_64 rng_;
  std::optional<JavaMersenneTwister> twister_;
};

}  // namespace rcrs::kernel
