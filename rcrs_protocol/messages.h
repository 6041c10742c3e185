#pragma once
/// @file Typed agent-side messages of the RCRS 2.x protocol (rcrs-protocol.md §5) and their encoding.
///
/// Every message and command is a plain aggregate; `Message` is the variant of all of them. Commands carry
/// `agent_id` and `time` first, so designated initialisers read naturally:
///   `rcrs::AKExtinguish{.agent_id = me, .time = t, .target = 956, .water = 3000}`.
///
/// Encoding (§4) always writes every component, each in its documented slot, in the order the Java kernel and
/// agents write them (captures/README "Component order on the wire"), so frames are byte-for-byte comparable
/// with the Java ones. Decoding never throws on bad input: it returns a DecodeResult whose error names the
/// message and the component ("AKMove: component Path (5125) missing"). An unknown message URN is its own
/// status (DecodeStatus::kUnknownMessage) so a caller can ignore it (§4 "Receiving (agent side)").
///
/// Entities and properties (§3.4): each property is encoded in the slot of its PropertyValue alternative
/// (std::int32_t → intValue, bool → boolValue, std::vector<int32_t> → intList, std::vector<Edge> → edgeList,
/// ...), and undefined properties are written as `urn` + `defined = false`. On decoding, a defined property
/// takes the value of whichever slot is set, even when §3.4 names another slot for that URN (the Java kernel
/// always uses the right one, so this only matters for hand-made peers); a defined property with no slot set
/// gets the default value of its §3.4 kind (0, false or an empty list); `defined = false` always decodes as
/// undefined, whatever slot is set.

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "rcrs_protocol/config.h"
#include "rcrs_protocol/entity.h"

namespace rcrs {

// ---- control messages (§5.1 – §5.6)
// ------------------------------------------------------------------------

/// AK_CONNECT (274), agent → kernel: RequestID, Version, Name, RequestedEntityTypes.
struct AKConnect {
  static constexpr std::int32_t kUrn = 274;  ///< Message URN.
  std::int32_t request_id = 1;               ///< Any int, echoed back by the kernel.
  std::int32_t version = 2;                  ///< Protocol version, 2.
  std::string name{};                        ///< Free text for kernel logs.
  std::vector<std::int32_t>
      requested_entity_types{};  ///< Entity URNs in order of preference ([4364] for an FB).
  bool operator==(const AKConnect&) const = default;
};

/// KA_CONNECT_OK (276), kernel → agent: RequestID, AgentID, Entities, AgentConfig.
struct KAConnectOK {
  static constexpr std::int32_t kUrn = 276;  ///< Message URN.
  std::int32_t request_id = 0;               ///< The AKConnect's request id.
  EntityId agent_id = 0;                     ///< The agent's own entity id.
  std::vector<Entity> entities{};            ///< The initial world (§7.2), in wire order.
  Config config{};                           ///< The filtered agent config (§9).
  bool operator==(const KAConnectOK&) const = default;
};

/// KA_CONNECT_ERROR (277), kernel → agent: RequestID, Reason.
struct KAConnectError {
  static constexpr std::int32_t kUrn = 277;  ///< Message URN.
  std::int32_t request_id = 0;               ///< The AKConnect's request id.
  std::string reason{};                      ///< E.g. "No more agents".
  bool operator==(const KAConnectError&) const = default;
};

/// AK_ACKNOWLEDGE (275), agent → kernel: RequestID, AgentID.
struct AKAcknowledge {
  static constexpr std::int32_t kUrn = 275;  ///< Message URN.
  std::int32_t request_id = 0;               ///< The same request id.
  EntityId agent_id = 0;                     ///< The id from KAConnectOK.
  bool operator==(const AKAcknowledge&) const = default;
};

/// AK_SPEAK (4876), agent → kernel, and the content of KASense hearing: Channel, Message.
struct AKSpeak {
  static constexpr std::int32_t kUrn = 4876;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step the sender spoke in.
  std::int32_t channel = 0;                   ///< 0 voice, ≥ 1 radio.
  Bytes message{};                            ///< Raw bytes (may be empty or garbled after noise).
  bool operator==(const AKSpeak&) const = default;
};

/// KA_SENSE (278), kernel → agent: AgentID, Time, Updates, Hearing.
struct KASense {
  static constexpr std::int32_t kUrn = 278;  ///< Message URN.
  EntityId agent_id = 0;                     ///< Addressee.
  std::int32_t time = 0;                     ///< Step t (first is 1).
  ChangeSet updates{};                       ///< What the agent perceives now (§7.3).
  /// Heard messages (§11). Only AK_SPEAK entries are kept; any other heard URN is skipped on decoding.
  std::vector<AKSpeak> hearing{};
  bool operator==(const KASense&) const = default;
};

/// SHUTDOWN (279), kernel → agent: no components.
struct Shutdown {
  static constexpr std::int32_t kUrn = 279;  ///< Message URN.
  bool operator==(const Shutdown&) const = default;
};

// ---- commands (§5.7): every one has AgentID (slot 5) and Time (slot 9)
// -------------------------------------

/// AK_REST (4865): an action that does nothing.
struct AKRest {
  static constexpr std::int32_t kUrn = 4865;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  bool operator==(const AKRest&) const = default;
};

/// AK_MOVE (4866): Path (slot 6), DestinationX/Y (slot 9, −1 = centroid of the last area).
struct AKMove {
  static constexpr std::int32_t kUrn = 4866;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  std::vector<EntityId> path{};               ///< Area ids, each adjacent to the previous.
  std::int32_t destination_x = -1;            ///< Destination X (mm) or −1.
  std::int32_t destination_y = -1;            ///< Destination Y (mm) or −1.
  bool operator==(const AKMove&) const = default;
};

/// AK_LOAD (4867): Target (ambulance teams only).
struct AKLoad {
  static constexpr std::int32_t kUrn = 4867;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  EntityId target = 0;                        ///< Human to load.
  bool operator==(const AKLoad&) const = default;
};

/// AK_UNLOAD (4868): no extra components (ambulance teams only).
struct AKUnload {
  static constexpr std::int32_t kUrn = 4868;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  bool operator==(const AKUnload&) const = default;
};

/// AK_SAY (4869): Message (ignored by the default communication model).
struct AKSay {
  static constexpr std::int32_t kUrn = 4869;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  Bytes message{};                            ///< Raw bytes.
  bool operator==(const AKSay&) const = default;
};

/// AK_TELL (4870): Channel, Message (ignored by the default communication model).
struct AKTell {
  static constexpr std::int32_t kUrn = 4870;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  std::int32_t channel = 0;                   ///< Channel.
  Bytes message{};                            ///< Raw bytes.
  bool operator==(const AKTell&) const = default;
};

/// AK_EXTINGUISH (4871): Target (slot 5, a building), Water (slot 9). Nothing is clamped (§10.1).
struct AKExtinguish {
  static constexpr std::int32_t kUrn = 4871;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  EntityId target = 0;                        ///< Building-family entity.
  std::int32_t water = 0;                     ///< Water to use, ≤ max-sum and ≤ tank.
  bool operator==(const AKExtinguish&) const = default;
};

/// AK_RESCUE (4872): Target (fire brigades only, §10.5).
struct AKRescue {
  static constexpr std::int32_t kUrn = 4872;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  EntityId target = 0;                        ///< Buried human in the same area.
  bool operator==(const AKRescue&) const = default;
};

/// AK_CLEAR (4873): Target (police only).
struct AKClear {
  static constexpr std::int32_t kUrn = 4873;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  EntityId target = 0;                        ///< Blockade.
  bool operator==(const AKClear&) const = default;
};

/// AK_CLEAR_AREA (4874): DestinationX/Y (police only).
struct AKClearArea {
  static constexpr std::int32_t kUrn = 4874;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  std::int32_t destination_x = 0;             ///< X, mm.
  std::int32_t destination_y = 0;             ///< Y, mm.
  bool operator==(const AKClearArea&) const = default;
};

/// AK_SUBSCRIBE (4875): Channels (slot 10 intList); replaces all previous subscriptions (§11).
struct AKSubscribe {
  static constexpr std::int32_t kUrn = 4875;  ///< Command URN.
  EntityId agent_id = 0;                      ///< Sender.
  std::int32_t time = 0;                      ///< Step answered.
  std::vector<std::int32_t> channels{};       ///< Channels to listen to.
  bool operator==(const AKSubscribe&) const = default;
};

/// Any agent-side message or command.
using Message = std::variant<AKConnect, AKAcknowledge, KAConnectOK, KAConnectError, KASense, Shutdown, AKRest,
                             AKMove, AKLoad, AKUnload, AKSay, AKTell, AKExtinguish, AKRescue, AKClear,
                             AKClearArea, AKSubscribe, AKSpeak>;

// ---- helpers
// -------------------------------------------------------------------------------------------------

/// The message's URN (e.g. 4866 for AKMove).
std::int32_t message_urn(const Message& m);
/// The message's name ("AKMove").
std::string_view message_name(const Message& m);
/// True for the standard commands (URN 0x13xx): AKRest … AKSpeak.
bool is_command(const Message& m);
/// True for the action commands of which the kernel keeps only the first per agent and step (§0.6): Rest,
/// Move, Load, Unload, Rescue, Clear, ClearArea, Extinguish.
bool is_action_command(const Message& m);
/// True for an action command URN (§0.6).
bool is_action_command_urn(std::int32_t urn);
/// The AgentID of a command, AKAcknowledge, KAConnectOK or KASense; nullopt for the others.
std::optional<EntityId> agent_id_of(const Message& m);
/// The Time of a command or KASense; nullopt for the others.
std::optional<std::int32_t> time_of(const Message& m);

// ---- decoding results
// --------------------------------------------------------------------------------------

/// Why a decode failed.
enum class DecodeStatus {
  kOk = 0,            ///< Not an error.
  kMalformed,         ///< The bytes are not a valid MessageProto (protobuf parse failure).
  kUnknownMessage,    ///< A valid MessageProto whose URN is not an agent-side message; may be ignored (§4).
  kMissingComponent,  ///< A component the message needs is absent.
  kWrongSlot,         ///< A component is present with another one-of slot (or none) set.
  kBadFrame,          ///< A whole frame whose 4-byte length does not match its size.
};

/// Name of a status ("missing component").
std::string_view decode_status_name(DecodeStatus s);

/// A decode error: status, the message and component concerned (0 when not applicable) and a readable text.
struct DecodeError {
  DecodeStatus status = DecodeStatus::kMalformed;  ///< The kind of error.
  std::int32_t message_urn = 0;                    ///< Message URN, when the frame got that far.
  std::int32_t component_urn = 0;                  ///< Component URN for missing / wrong-slot errors.
  std::string what{};                              ///< E.g. "AKMove: component Path (5125) missing".
};

/// A value or a DecodeError; never throws on bad input (value() on an error is misuse and throws).
template <typename T>
class DecodeResult {
 public:
  /// A success.
  DecodeResult(T value)
      : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT(google-explicit-constructor)
  /// A failure.
  DecodeResult(DecodeError error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  /// True on success.
  bool ok() const { return v_.index() == 0; }
  /// True on success.
  explicit operator bool() const { return ok(); }
  /// The status (kOk on success).
  DecodeStatus status() const { return ok() ? DecodeStatus::kOk : std::get<1>(v_).status; }
  /// The value; throws std::logic_error on a failure.
  T& value() & { return ok() ? std::get<0>(v_) : fail(); }
  /// The value; throws std::logic_error on a failure.
  const T& value() const& { return ok() ? std::get<0>(v_) : fail(); }
  /// The value, moved out; throws std::logic_error on a failure.
  T&& value() && { return ok() ? std::get<0>(std::move(v_)) : std::move(fail()); }
  /// The value (precondition ok()).
  T& operator*() & { return value(); }
  /// The value (precondition ok()).
  const T& operator*() const& { return value(); }
  /// Member access to the value (precondition ok()).
  T* operator->() { return &value(); }
  /// Member access to the value (precondition ok()).
  const T* operator->() const { return &value(); }
  /// The error; throws std::logic_error on a success.
  const DecodeError& error() const {
    if (ok()) throw std::logic_error("DecodeResult::error() on a success");
    return std::get<1>(v_);
  }

 private:
  [[noreturn]] T& fail() const {
    throw std::logic_error("DecodeResult::value() on an error: " + std::get<1>(v_).what);
  }
  std::variant<T, DecodeError> v_;
};

/// Options of the decoders.
struct DecodeOptions {
  /// Accept a component entry with no one-of slot set as the slot's default value (0, empty list, empty
  /// string), as the Java kernel's getters do (§4 "Zero values"). Off: such an entry is a kWrongSlot error.
  bool accept_unset_slot = false;
};

// ---- encoding and decoding
// -----------------------------------------------------------------------------------

/// Encodes a message to a MessageProto body (no length prefix).
Bytes encode_body(const Message& m);
/// Encodes a message to a whole frame: 4-byte big-endian length, then the body.
Bytes encode_frame(const Message& m);
/// Appends the frame of a message to `out` (header and body contiguous).
void append_frame(const Message& m, Bytes& out);
/// Prefixes a body with its 4-byte big-endian length.
Bytes make_frame(std::span<const std::uint8_t> body);

/// Decodes a MessageProto body.
DecodeResult<Message> decode_body(std::span<const std::uint8_t> body, const DecodeOptions& options = {});
/// Decodes one whole frame (length prefix + body); kBadFrame when the prefix does not match the size.
DecodeResult<Message> decode_frame(std::span<const std::uint8_t> frame, const DecodeOptions& options = {});

/// The message URN of a body without decoding the rest; nullopt when the body is not a MessageProto.
std::optional<std::int32_t> peek_message_urn(std::span<const std::uint8_t> body);

}  // namespace rcrs
