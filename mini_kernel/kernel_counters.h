#pragma once
/// @file Counters of rejected or dropped commands and connections, by reason (and by agent), printable and
/// machine-readable (JSON) for end-to-end tests.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "rcrs_protocol/entity.h"

namespace rcrs::kernel {

/// Reason names used by the mini kernel (stable strings: tests and the JSON summary use them).
namespace reason {
inline constexpr std::string_view kWrongTime = "wrong-time";      ///< Time ≠ t (§6.2 WrongTime).
inline constexpr std::string_view kFrozen = "frozen";             ///< t < ignoreuntil (FrozenAgents).
inline constexpr std::string_view kDead = "dead";                 ///< HP ≤ 0 (DeadAgents).
inline constexpr std::string_view kBuried = "buried";             ///< Buriedness > 0 (BuriedAgents).
inline constexpr std::string_view kExtraAction = "extra-action";  ///< Second action in a step.
inline constexpr std::string_view kWrongAgent = "wrong-agent";    ///< AgentID not the connection's.
inline constexpr std::string_view kLate = "late";                 ///< Arrived after the step ended.
inline constexpr std::string_view kExtinguishNotBuilding =
    "extinguish-not-building";  ///< Target not a building.
inline constexpr std::string_view kExtinguishNotBrigade =
    "extinguish-not-fire-brigade";                                                    ///< Sender has no tank.
inline constexpr std::string_view kExtinguishOverMaxSum = "extinguish-over-max-sum";  ///< §10.1 rule 1.
inline constexpr std::string_view kExtinguishOverTank = "extinguish-over-tank";       ///< §10.1 rule 2.
inline constexpr std::string_view kExtinguishOutOfRange = "extinguish-out-of-range";  ///< §10.1 rule 3.
inline constexpr std::string_view kExtinguishNegative = "extinguish-negative-water";  ///< §10.1 rule 4.
inline constexpr std::string_view kMoveInvalidPath = "move-invalid-path";  ///< Path not along passable edges.
inline constexpr std::string_view kMoveNotHuman = "move-not-human";        ///< A centre tried to move.
inline constexpr std::string_view kRescueInvalid = "rescue-invalid";  ///< Rescue target not valid (§10.5).
inline constexpr std::string_view kUnsupported = "unsupported-command";      ///< Load/Unload/Clear/ClearArea.
inline constexpr std::string_view kSayTellIgnored = "say-tell-ignored";      ///< AKSay/AKTell (§11).
inline constexpr std::string_view kSubscribeTooMany = "subscribe-too-many";  ///< More channels than allowed.
inline constexpr std::string_view kSpeakEmpty = "speak-empty";               ///< Empty AKSpeak.
inline constexpr std::string_view kSpeakBadChannel = "speak-bad-channel";    ///< Channel does not exist.
inline constexpr std::string_view kVoiceNotHuman = "voice-not-human";        ///< A centre spoke on voice.
inline constexpr std::string_view kVoiceTooLong = "voice-too-long";          ///< Longer than messages.size.
inline constexpr std::string_view kVoiceTooMany = "voice-too-many";          ///< More than messages.max.
inline constexpr std::string_view kRadioBandwidth = "radio-bandwidth";       ///< Channel budget exhausted.
inline constexpr std::string_view kNoiseFailure = "noise-failure";  ///< Message lost to failure noise.
inline constexpr std::string_view kNoiseDropout = "noise-dropout";  ///< Content emptied by dropout.
inline constexpr std::string_view kDroppedAgent = "agent-dropped";  ///< A connection was dropped.
}  // namespace reason

/// Counts by reason, and by (agent, reason).
class RejectCounters {
 public:
  /// Adds one occurrence of `why` for `agent` (0 when no agent is known).
  void add(std::string_view why, EntityId agent = 0, std::int64_t n = 1);
  /// The count of one reason (0 when never seen).
  std::int64_t count(std::string_view why) const;
  /// The count of one reason for one agent.
  std::int64_t count(std::string_view why, EntityId agent) const;
  /// Every reason and count, sorted by reason.
  const std::map<std::string, std::int64_t, std::less<>>& by_reason() const { return by_reason_; }
  /// Per agent, per reason.
  const std::map<EntityId, std::map<std::string, std::int64_t, std::less<>>>& by_agent() const {
    return by_agent_;
  }
  /// The total of every reason.
  std::int64_t total() const;
  /// A multi-line human-readable table ("reason: count").
  std::string to_text() const;

 private:
  std::map<std::string, std::int64_t, std::less<>> by_reason_;
  std::map<EntityId, std::map<std::string, std::int64_t, std::less<>>> by_agent_;
};

}  // namespace rcrs::kernel
