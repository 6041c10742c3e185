#pragma once
/// @file The radio room: everything between the team's radio messages (radio_codec.h) and the world model,
/// so that the world model knows no radio format. Hearing decodes what a sense heard on the team's channel,
/// folds brigades' reports (and a station's relay, as sightings only) into the world model (as neutral
/// TeammateReports) and keeps the newest assignment a fire station spoke; the reporter builds what an agent
/// speaks: a brigade's report of its own fresh observations, the station's assignments and relay, each within
/// its share of the channel's bandwidth.

#include <cstddef>
#include <optional>
#include <vector>

#include "agent/decision_log.h"
#include "agent/radio_codec.h"
#include "agent/world_model.h"
#include "rcrs_protocol/messages.h"

namespace rcrs::agent {

struct TeamPlan;

/// The radio set-up read from the kernel config (§9, §11).
struct RadioSetup {
  int channel = 0;      ///< Radio channel used (≥ 1), 0 = no radio.
  int bandwidth = 0;    ///< Bytes per step on that channel for the whole team.
  int max_platoon = 1;  ///< comms.channels.max.platoon.
  int max_centre = 2;   ///< comms.channels.max.centre.
  int channels = 0;     ///< comms.channels.count: the kernel's channels, voice and radio.
};

/// A radio report as a world-model update: ages become absolute cycles (the report's time minus the age).
TeammateReport to_teammate_report(const ReportMessage& report);

/// What this agent's next radio report should carry about buildings: its own observations that nobody has
/// bettered, at most RadioCodec::kMaxAge cycles old, burning ones first (newest, then largest), then the
/// buildings it saw stop burning in the last 3 cycles.
std::vector<FireReportEntry> report_entries(const WorldModel& world);

/// What a station relays (centre mode, `radio.station-relay`): the newest the team knows of every building,
/// whoever saw it, at most RadioCodec::kMaxAge cycles old, in report_entries()'s order. A brigade that missed
/// a teammate's report (the kernel's radio loses some) hears it from the station.
std::vector<FireReportEntry> relay_entries(const WorldModel& world);

/// The station's relay of cycle `world.now()`: relay_entries() from the station's own area, no water.
ReportMessage relay_of(const WorldModel& world);

/// This brigade's report of cycle `world.now()`: own position, water, whether it is immobile, and
/// report_entries(); with `say_target`, also the fire it noted it works on this cycle (note_own_target).
ReportMessage report_of(const WorldModel& world, bool say_target = false);

/// The station's assignments of cycle `time` from a team plan: one entry per brigade the plan covers (in the
/// order of `brigades`), those with a target first so that a tight bandwidth keeps the useful part.
AssignmentMessage assignments_of(const TeamPlan& plan, const std::vector<EntityId>& brigades, int time);
/// An assignment message as team targets: each brigade's one target, or none.
SharedTargets targets_of(const AssignmentMessage& a);

/// Decodes heard radio and folds it in.
class RadioHearing {
 public:
  /// Hears nothing.
  RadioHearing() = default;
  /// Hears `channel` (0: nothing) with `codec` (which must outlive it).
  RadioHearing(const RadioCodec* codec, int channel) : codec_(codec), channel_(channel) {}

  /// Folds one sense's radio into `world` (whose self is the listener): brigades' reports go into the world
  /// model (it decides what it trusts); assignments are kept when a fire station spoke them, they are not
  /// from the future and newer than the one held. Empty, garbled or foreign messages are ignored.
  void hear(const KASense& sense, WorldModel& world);

  /// The newest station assignment heard so far.
  const std::optional<AssignmentMessage>& assignment() const { return assignment_; }
  /// Reports decoded so far.
  int reports_heard() const { return reports_heard_; }

 private:
  const RadioCodec* codec_ = nullptr;
  int channel_ = 0;
  std::optional<AssignmentMessage> assignment_;
  int reports_heard_ = 0;
};

/// Encodes what an agent speaks, within a byte budget, as a Speak on the team's channel.
class RadioReporter {
 public:
  /// Speaks nothing.
  RadioReporter() = default;
  /// Speaks on `radio.channel` (0: nothing) with `codec` (which must outlive it).
  RadioReporter(const RadioCodec* codec, RadioSetup radio) : codec_(codec), radio_(radio) {}

  /// The bytes one of `speakers` agents may speak when they share `share` (0..1) of the channel.
  std::size_t budget(double share, std::size_t speakers) const;
  /// The bytes one of `stations` stations speaks in centre mode: `share` (radio.station-share) of the channel
  /// split among them, but no more than its assignments to all `brigades` can take, so that what a station
  /// cannot use goes to the brigades' reports. Every agent computes the same from the map and the team.
  std::size_t station_budget(double share, std::size_t stations, std::size_t brigades) const;
  /// The bytes the `brigades` brigades share per cycle when `stations` stations speak beside them (0: the
  /// whole channel is the brigades').
  std::size_t brigades_bytes(double share, std::size_t stations, std::size_t brigades) const;
  /// The bytes one of `stations` stations relays the team's fires in per cycle (centre mode): `relay_share`
  /// of the channel split among them, taken only when the brigades keep, beside it and the assignments
  /// (station `share`), room for reports of kRelayRoomFires fires each at cycle `time`; else 0. Every agent
  /// computes the same, so the brigades leave it free (brigades_bytes minus stations times this).
  std::size_t relay_bytes(double relay_share, double share, std::size_t stations, std::size_t brigades,
                          int time) const;
  /// The fires a brigade's report keeps room for before a station relays.
  static constexpr int kRelayRoomFires = 8;

  /// Speakers taking turns on a channel too narrow for all of them every cycle.
  struct Turns {
    std::size_t every = 1;  ///< Each speaker speaks once every `every` cycles (1: every cycle).
    std::size_t bytes = 0;  ///< The bytes of one turn.
    /// Whether speaker `index` (its place in an order every agent knows) speaks in cycle `time`.
    bool speaks(std::size_t index, int time) const {
      return every <= 1 || index % every == static_cast<std::size_t>(std::max(0, time)) % every;
    }
  };
  /// How `speakers` share `bytes` per cycle when a message worth speaking takes `least` bytes: all of them
  /// every cycle while bytes / speakers ≥ least (today's channels), otherwise in turns, as few speakers per
  /// cycle as give each at least `least` (the kernel drops whatever exceeds the bandwidth, the highest ids
  /// first, so speaking all at once would silence some of them and leave the rest too short to say a fire).
  static Turns turns(std::size_t bytes, std::size_t speakers, std::size_t least);
  /// The Speak carrying `message` in at most `max_bytes` (trailing entries dropped to fit); nullopt when
  /// there is no radio or nothing fits.
  std::optional<AKSpeak> speak(const ReportMessage& message, std::size_t max_bytes) const;
  /// The same for assignments.
  std::optional<AKSpeak> speak(const AssignmentMessage& message, std::size_t max_bytes) const;
  /// The radio set-up.
  const RadioSetup& radio() const { return radio_; }

 private:
  std::optional<AKSpeak> wrap(Bytes bytes) const;

  const RadioCodec* codec_ = nullptr;
  RadioSetup radio_;
};

}  // namespace rcrs::agent
