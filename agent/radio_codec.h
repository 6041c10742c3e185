#pragma once
/// @file The team's own radio codec: compact, versioned binary messages spoken on one radio channel
/// (rcrs-protocol.md §11). Brigades report burning buildings (with the age of the observation), their own
/// position and water; the fire station sends assignments. Entity ids travel as indices into the sorted id
/// lists of the shared map, so a building costs 1-2 bytes; a map fingerprint and a CRC-8 guard every message.
///
/// Layout: [version<<4 | type][map fingerprint][payload ...][crc8 of everything before]. Integers in the
/// payload are unsigned LEB128 varints. Empty, truncated, garbled, unknown-version or wrong-map messages
/// decode to nullopt: they are ignored, never trusted.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <variant>
#include <vector>

#include "rcrs_map/id_index.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// One building in a report: its id, the fieryness seen and how many cycles ago it was seen.
struct FireReportEntry {
  EntityId building = 0;  ///< Building id.
  int fieryness = 0;      ///< 0..8 as seen (0 and 4..8 tell the others it is not burning).
  int age = 0;            ///< Cycles between the observation and the report's time, saturated at 15.
  int temperature = -1;   ///< TEMPERATURE seen, in steps of 10 up to 2540 (−1: not known).
  bool operator==(const FireReportEntry&) const = default;
};

/// A brigade's report: when, where, how much water, and the buildings it knows about.
struct ReportMessage {
  int time = 0;                        ///< The sender's cycle.
  EntityId position = 0;               ///< The sender's area.
  int water = 0;                       ///< The sender's tank (rounded down to 100).
  std::vector<FireReportEntry> fires;  ///< Buildings, most important first.
  bool immobile = false;               ///< The sender is buried or dead: plan without it.
  EntityId sprayed = 0;                ///< The building it sprayed at `time` (0: none).
  int sprayed_water = 0;               ///< The water of that spray (rounded down to 100).
  /// The sender is trapped inside a blockade with no fire in its range: plan without it until it says
  /// otherwise.
  bool out_of_play = false;
  /// The sender says which fire it works on, for the team's allocation (only teams whose planner carries an
  /// allocation over from step to step, `dsa_distributed`, say it): `target`, 0 for none.
  bool says_target = false;
  EntityId target = 0;  ///< With says_target: the building it works on, 0 none.
  bool operator==(const ReportMessage&) const = default;
};

/// One assignment: a brigade and the building it should work on (0 = none: search or plan yourself).
struct Assignment {
  EntityId brigade = 0;  ///< Fire brigade id.
  EntityId target = 0;   ///< Building id, or 0.
  bool operator==(const Assignment&) const = default;
};

/// The station's assignments for one cycle.
struct AssignmentMessage {
  int time = 0;                         ///< The station's cycle.
  std::vector<Assignment> assignments;  ///< One entry per brigade it plans for.
  bool operator==(const AssignmentMessage&) const = default;
};

/// A decoded radio message.
using RadioMessage = std::variant<ReportMessage, AssignmentMessage>;

/// Encoder/decoder pair over the shared map's id lists.
class RadioCodec {
 public:
  /// The codec version written in every message; other versions are ignored.
  static constexpr int kVersion = 3;
  /// Bytes of framing around a payload (header byte, fingerprint, CRC).
  static constexpr std::size_t kOverhead = 3;
  /// Largest age a report carries (older observations say 15).
  static constexpr int kMaxAge = 15;

  /// An empty codec (encodes nothing, decodes nothing).
  RadioCodec() = default;
  /// Builds the index lists (areas, buildings, fire brigades) from the world of KAConnectOK.
  /// `areas`: the map's one numbering of its areas (the planning graph's); built here when null.
  explicit RadioCodec(const EntityTable& world, std::shared_ptr<const map::IdIndex> areas = nullptr);

  /// Encodes a report in at most `max_bytes`, dropping trailing fire entries to fit; empty if even the header
  /// does not fit or an id is not in the map.
  Bytes encode(const ReportMessage& msg, std::size_t max_bytes) const;
  /// Encodes assignments in at most `max_bytes`, dropping trailing entries to fit (empty if nothing fits).
  Bytes encode(const AssignmentMessage& msg, std::size_t max_bytes) const;
  /// The most bytes an assignment message to `brigades` brigades can take on this map (every brigade with a
  /// target, any time the decoder accepts): what a station needs of the channel to reach them all.
  std::size_t assignment_bound(std::size_t brigades) const;
  /// The bytes of the least report worth speaking at cycle `time`: `fires` fires (at least one), no spray, a
  /// tank of two bytes (up to 1,638,300 litres), from the map's last area about its last buildings. Brigades
  /// that cannot each have this much every cycle take turns (RadioReporter::turns).
  std::size_t report_floor(int time, int fires = 1) const;
  /// Decodes a message; nullopt for empty, garbled, unknown-version, wrong-map or out-of-range content.
  std::optional<RadioMessage> decode(std::span<const std::uint8_t> bytes) const;

  /// The map fingerprint written in every message.
  std::uint8_t fingerprint() const { return fingerprint_; }

 private:
  /// An optional building on the wire: its index + 1, 0 for none; nullopt when it is not a building of the map.
  std::optional<std::uint32_t> building_code(EntityId building) const;
  /// The building of a code building_code gave (the caller checks code <= the building count).
  EntityId building_of_code(std::uint32_t code) const;
  std::shared_ptr<const map::IdIndex> areas_;  // shared with the planning graph and the router
  map::IdIndex buildings_;
  map::IdIndex brigades_;
  std::uint8_t fingerprint_ = 0;
};

/// CRC-8 (polynomial 0x07, init 0) of a byte span.
std::uint8_t crc8(std::span<const std::uint8_t> bytes);

}  // namespace rcrs::agent
