#include "rcrs_protocol/messages.h"

#include <google/protobuf/arena.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>

#include <iterator>
#include <limits>
#include <tuple>
#include <type_traits>

#include "rcrs.pb.h"
#include "rcrs_protocol/frame_decoder.h"
#include "rcrs_protocol/urn.h"
#include "rcrs_protocol/wire_entities.h"

namespace rcrs {

namespace {

namespace w = ::rcrs::wire;
using Slot = w::MessageComponentProto::ComponentCase;
using U = std::int32_t;

// ---- properties and entities
// ---------------------------------------------------------------------------------

void encode_property(const Property& p, w::PropertyProto* out) {
  out->set_urn(p.urn);
  if (!p.defined()) return;  // urn + defined=false (not even written: proto3 default)
  out->set_defined(true);
  const PropertyValue& v = p.value;
  if (const auto* i = std::get_if<std::int32_t>(&v)) {
    out->set_intvalue(*i);
  } else if (const auto* b = std::get_if<bool>(&v)) {
    out->set_boolvalue(*b);
  } else if (const auto* d = std::get_if<double>(&v)) {
    out->set_doublevalue(*d);
  } else if (const auto* bytes = std::get_if<Bytes>(&v)) {
    out->set_bytelist(bytes->data(), bytes->size());
  } else if (const auto* list = std::get_if<std::vector<std::int32_t>>(&v)) {
    out->mutable_intlist()->mutable_values()->Add(list->begin(), list->end());
  } else if (const auto* matrix = std::get_if<IntMatrix>(&v)) {
    auto* m = out->mutable_intmatrix();
    for (const auto& row : *matrix) m->add_values()->mutable_values()->Add(row.begin(), row.end());
  } else if (const auto* edges = std::get_if<std::vector<Edge>>(&v)) {
    auto* list_out = out->mutable_edgelist()->mutable_edges();
    list_out->Reserve(static_cast<int>(edges->size()));
    for (const Edge& e : *edges) {
      auto* pe = list_out->Add();
      pe->set_startx(e.start_x);
      pe->set_starty(e.start_y);
      pe->set_endx(e.end_x);
      pe->set_endy(e.end_y);
      pe->set_neighbour(e.neighbour);
    }
  } else if (const auto* pt = std::get_if<Point2D>(&v)) {
    auto* po = out->mutable_point2d();
    po->set_x(pt->x);
    po->set_y(pt->y);
  }
}

// The value a defined property with no slot set gets: the default of its §3.4 kind.
PropertyValue default_value_for(std::int32_t prop_urn) {
  switch (prop_urn) {
    case urn::prop::kIgnition:
      return false;
    case urn::prop::kBlockades:
    case urn::prop::kApexes:
    case urn::prop::kPositionHistory:
      return std::vector<std::int32_t>{};
    case urn::prop::kEdges:
      return std::vector<Edge>{};
    default:
      return std::int32_t{0};
  }
}

std::vector<std::int32_t> to_vector(const w::IntListProto& l) {
  return {l.values().begin(), l.values().end()};
}

Property decode_property(const w::PropertyProto& p) {
  Property out;
  out.urn = p.urn();
  if (!p.defined()) return out;  // undefined, whatever slot may be set (Java undefines)
  switch (p.value_case()) {
    case w::PropertyProto::kIntValue:
      out.value = p.intvalue();
      break;
    case w::PropertyProto::kBoolValue:
      out.value = p.boolvalue();
      break;
    case w::PropertyProto::kDoubleValue:
      out.value = p.doublevalue();
      break;
    case w::PropertyProto::kByteList:
      out.value = Bytes(p.bytelist().begin(), p.bytelist().end());
      break;
    case w::PropertyProto::kIntList:
      out.value = to_vector(p.intlist());
      break;
    case w::PropertyProto::kIntMatrix: {
      IntMatrix m;
      m.reserve(static_cast<std::size_t>(p.intmatrix().values_size()));
      for (const auto& row : p.intmatrix().values()) m.push_back(to_vector(row));
      out.value = std::move(m);
      break;
    }
    case w::PropertyProto::kEdgeList: {
      std::vector<Edge> edges;
      edges.reserve(static_cast<std::size_t>(p.edgelist().edges_size()));
      for (const auto& e : p.edgelist().edges()) {
        edges.push_back(Edge{e.startx(), e.starty(), e.endx(), e.endy(), e.neighbour()});
      }
      out.value = std::move(edges);
      break;
    }
    case w::PropertyProto::kPoint2D:
      out.value = Point2D{p.point2d().x(), p.point2d().y()};
      break;
    case w::PropertyProto::VALUE_NOT_SET:
      out.value = default_value_for(p.urn());
      break;
  }
  return out;
}

void encode_entity(const Entity& e, w::EntityProto* out) {
  out->set_urn(e.urn());
  out->set_entityid(e.id());
  out->mutable_properties()->Reserve(static_cast<int>(e.properties().size()));
  for (const Property& p : e.properties()) encode_property(p, out->add_properties());
}

void encode_change_set(const ChangeSet& cs, w::ChangeSetProto* out) {
  out->mutable_changes()->Reserve(static_cast<int>(cs.changes.size()));
  for (const EntityChange& c : cs.changes) {
    auto* pc = out->add_changes();
    pc->set_entityid(c.id);
    pc->set_urn(c.urn);
    for (const Property& p : c.properties) encode_property(p, pc->add_properties());
  }
  out->mutable_deletes()->Add(cs.deletes.begin(), cs.deletes.end());
}

}  // namespace

Entity decode_entity(const w::EntityProto& p) {
  Entity e(p.entityid(), p.urn());
  for (const auto& prop : p.properties()) {
    Property decoded = decode_property(prop);
    e.set(decoded.urn, std::move(decoded.value));
  }
  return e;
}

ChangeSet decode_change_set(const w::ChangeSetProto& p) {
  ChangeSet cs;
  cs.changes.reserve(static_cast<std::size_t>(p.changes_size()));
  for (const auto& pc : p.changes()) {
    EntityChange c;
    c.id = pc.entityid();
    c.urn = pc.urn();
    c.properties.reserve(static_cast<std::size_t>(pc.properties_size()));
    for (const auto& prop : pc.properties()) c.properties.push_back(decode_property(prop));
    cs.changes.push_back(std::move(c));
  }
  cs.deletes.assign(p.deletes().begin(), p.deletes().end());
  return cs;
}

namespace {

// ---- message components: one table read by the encoder and the decoder
// ------------------------------------

void encode_message(const Message& msg, w::MessageProto& out);
class Reader;
DecodeResult<Message> decode_message(const w::MessageProto& m, const DecodeOptions& opt);

// A component kind: the one-of slot its value takes, how the value is written there (`put`) and read back
// (`get`, on a component whose slot is right, or unset when DecodeOptions::accept_unset_slot allows it).
struct EntityIdSlot {
  static constexpr Slot kSlot = w::MessageComponentProto::kEntityID;
  static void put(std::int32_t v, w::MessageComponentProto& c) { c.set_entityid(v); }
  static void get(const w::MessageComponentProto& c, std::int32_t& v, Reader&, U) { v = c.entityid(); }
};
struct IntSlot {
  static constexpr Slot kSlot = w::MessageComponentProto::kIntValue;
  static void put(std::int32_t v, w::MessageComponentProto& c) { c.set_intvalue(v); }
  static void get(const w::MessageComponentProto& c, std::int32_t& v, Reader&, U) { v = c.intvalue(); }
};
struct IntListSlot {
  static constexpr Slot kSlot = w::MessageComponentProto::kIntList;
  static void put(const std::vector<std::int32_t>& v, w::MessageComponentProto& c) {
    c.mutable_intlist()->mutable_values()->Add(v.begin(), v.end());
  }
  static void get(const w::MessageComponentProto& c, std::vector<std::int32_t>& v, Reader&, U) {
    v = to_vector(c.intlist());
  }
};
struct IdListSlot {
  static constexpr Slot kSlot = w::MessageComponentProto::kEntityIDList;
  static void put(const std::vector<std::int32_t>& v, w::MessageComponentProto& c) {
    c.mutable_entityidlist()->mutable_values()->Add(v.begin(), v.end());
  }
  static void get(const w::MessageComponentProto& c, std::vector<std::int32_t>& v, Reader&, U) {
    v = to_vector(c.entityidlist());
  }
};
struct RawSlot {
  static constexpr Slot kSlot = w::MessageComponentProto::kRawData;
  static void put(const Bytes& v, w::MessageComponentProto& c) { c.set_rawdata(v.data(), v.size()); }
  static void get(const w::MessageComponentProto& c, Bytes& v, Reader&, U) {
    v.assign(c.rawdata().begin(), c.rawdata().end());
  }
};
struct StringSlot {
  static constexpr Slot kSlot = w::MessageComponentProto::kStringValue;
  static void put(const std::string& v, w::MessageComponentProto& c) { c.set_stringvalue(v); }
  static void get(const w::MessageComponentProto& c, std::string& v, Reader&, U) { v = c.stringvalue(); }
};
struct EntityListSlot {
  static constexpr Slot kSlot = w::MessageComponentProto::kEntityList;
  static void put(const std::vector<Entity>& v, w::MessageComponentProto& c) {
    auto* list = c.mutable_entitylist()->mutable_entities();
    list->Reserve(static_cast<int>(v.size()));
    for (const Entity& e : v) encode_entity(e, list->Add());
  }
  static void get(const w::MessageComponentProto& c, std::vector<Entity>& v, Reader&, U) {
    const auto& list = c.entitylist().entities();
    v.reserve(static_cast<std::size_t>(list.size()));
    for (const auto& e : list) v.push_back(decode_entity(e));
  }
};
struct ConfigSlot {  // only KAConnectOK's AgentConfig has one
  static constexpr Slot kSlot = w::MessageComponentProto::kConfig;
  static void put(const Config& v, w::MessageComponentProto& c) {
    auto* cfg = c.mutable_config();
    for (const auto& [k, value] : v.data()) {
      auto* entry = cfg->add_data();
      entry->set_key(k);
      entry->set_value(value);
    }
  }
  static void get(const w::MessageComponentProto& c, Config& v, Reader&, U) {
    for (const auto& entry : c.config().data()) v.set(entry.key(), entry.value(), "KAConnectOK");
  }
};
struct ChangeSetSlot {
  static constexpr Slot kSlot = w::MessageComponentProto::kChangeSet;
  static void put(const ChangeSet& v, w::MessageComponentProto& c) {
    encode_change_set(v, c.mutable_changeset());
  }
  static void get(const w::MessageComponentProto& c, ChangeSet& v, Reader&, U) {
    v = decode_change_set(c.changeset());
  }
};
struct HearingSlot {  // KASense's Hearing: only AK_SPEAK entries are kept
  static constexpr Slot kSlot = w::MessageComponentProto::kCommandList;
  static void put(const std::vector<AKSpeak>& v, w::MessageComponentProto& c) {
    auto* heard = c.mutable_commandlist();
    for (const AKSpeak& s : v) encode_message(s, *heard->add_commands());
  }
  static void get(const w::MessageComponentProto& c, std::vector<AKSpeak>& v, Reader& r, U key);
};

/// One component of message type M: its key, its kind and the member holding its value.
template <typename Kind, typename M, typename V>
struct Component {
  U key;
  V M::*member;
};
template <typename Kind, typename M, typename V>
constexpr Component<Kind, M, V> component(U key, V M::*member) {
  return {key, member};
}

/// AgentID and Time first (every command, and KASense), then `rest`.
template <typename M, typename... Rest>
constexpr auto with_agent_and_time(Rest... rest) {
  return std::tuple{component<EntityIdSlot>(urn::comp::kAgentId, &M::agent_id),
                    component<IntSlot>(urn::comp::kTime, &M::time), rest...};
}

// Every message's components, in the Java order of captures/README "Component order on the wire".
template <typename M>
constexpr std::tuple<> kComponents{};  // Shutdown: none
template <>
constexpr auto kComponents<AKConnect> =
    std::tuple{component<IntSlot>(urn::comp::kRequestId, &AKConnect::request_id),
               component<IntSlot>(urn::comp::kVersion, &AKConnect::version),
               component<StringSlot>(urn::comp::kName, &AKConnect::name),
               component<IntListSlot>(urn::comp::kRequestedEntityTypes, &AKConnect::requested_entity_types)};
template <>
constexpr auto kComponents<AKAcknowledge> =
    std::tuple{component<IntSlot>(urn::comp::kRequestId, &AKAcknowledge::request_id),
               component<EntityIdSlot>(urn::comp::kAgentId, &AKAcknowledge::agent_id)};
template <>
constexpr auto kComponents<KAConnectOK> =
    std::tuple{component<IntSlot>(urn::comp::kRequestId, &KAConnectOK::request_id),
               component<EntityIdSlot>(urn::comp::kAgentId, &KAConnectOK::agent_id),
               component<EntityListSlot>(urn::comp::kEntities, &KAConnectOK::entities),
               component<ConfigSlot>(urn::comp::kAgentConfig, &KAConnectOK::config)};
template <>
constexpr auto kComponents<KAConnectError> =
    std::tuple{component<IntSlot>(urn::comp::kRequestId, &KAConnectError::request_id),
               component<StringSlot>(urn::comp::kReason, &KAConnectError::reason)};
template <>
constexpr auto kComponents<KASense> =
    with_agent_and_time<KASense>(component<ChangeSetSlot>(urn::comp::kUpdates, &KASense::updates),
                                 component<HearingSlot>(urn::comp::kHearing, &KASense::hearing));
template <>
constexpr auto kComponents<AKRest> = with_agent_and_time<AKRest>();
template <>
constexpr auto kComponents<AKMove> =
    with_agent_and_time<AKMove>(component<IdListSlot>(urn::cmdcomp::kPath, &AKMove::path),
                                component<IntSlot>(urn::cmdcomp::kDestinationX, &AKMove::destination_x),
                                component<IntSlot>(urn::cmdcomp::kDestinationY, &AKMove::destination_y));
template <>
constexpr auto kComponents<AKLoad> =
    with_agent_and_time<AKLoad>(component<EntityIdSlot>(urn::cmdcomp::kTarget, &AKLoad::target));
template <>
constexpr auto kComponents<AKUnload> = with_agent_and_time<AKUnload>();
template <>
constexpr auto kComponents<AKSay> = with_agent_and_time<AKSay>(component<RawSlot>(urn::cmdcomp::kMessage,
                                                                                  &AKSay::message));
template <>
constexpr auto kComponents<AKTell> =
    with_agent_and_time<AKTell>(component<IntSlot>(urn::cmdcomp::kChannel, &AKTell::channel),
                                component<RawSlot>(urn::cmdcomp::kMessage, &AKTell::message));
template <>
constexpr auto kComponents<AKExtinguish> =
    with_agent_and_time<AKExtinguish>(component<EntityIdSlot>(urn::cmdcomp::kTarget, &AKExtinguish::target),
                                      component<IntSlot>(urn::cmdcomp::kWater, &AKExtinguish::water));
template <>
constexpr auto kComponents<AKRescue> =
    with_agent_and_time<AKRescue>(component<EntityIdSlot>(urn::cmdcomp::kTarget, &AKRescue::target));
template <>
constexpr auto kComponents<AKClear> =
    with_agent_and_time<AKClear>(component<EntityIdSlot>(urn::cmdcomp::kTarget, &AKClear::target));
template <>
constexpr auto kComponents<AKClearArea> = with_agent_and_time<AKClearArea>(
    component<IntSlot>(urn::cmdcomp::kDestinationX, &AKClearArea::destination_x),
    component<IntSlot>(urn::cmdcomp::kDestinationY, &AKClearArea::destination_y));
template <>
constexpr auto kComponents<AKSubscribe> =
    with_agent_and_time<AKSubscribe>(component<IntListSlot>(urn::cmdcomp::kChannels, &AKSubscribe::channels));
template <>
constexpr auto kComponents<AKSpeak> =
    with_agent_and_time<AKSpeak>(component<IntSlot>(urn::cmdcomp::kChannel, &AKSpeak::channel),
                                 component<RawSlot>(urn::cmdcomp::kMessage, &AKSpeak::message));

// ---- message encoding: every component, in its table order
// ------------------------------------------------

template <typename Kind, typename M, typename V>
void put(const Component<Kind, M, V>& c, const M& m, w::MessageProto& out) {
  auto* e = out.add_components();
  e->set_key(c.key);
  Kind::put(m.*c.member, *e->mutable_value());
}

void encode_message(const Message& msg, w::MessageProto& out) {
  std::visit(
      [&out]<typename M>(const M& m) {
        out.set_urn(m.kUrn);
        std::apply([&](const auto&... c) { (put(c, m, out), ...); }, kComponents<M>);
      },
      msg);
}

// ---- message decoding
// ----------------------------------------------------------------------------------------

std::string_view slot_name(Slot s) {
  // Indexed by the slot's field number (0: none set), as MessageComponentProto numbers them.
  static constexpr std::string_view kNames[] = {
      "none",         "changeSet (1)",    "commandList (2)",  "config (3)",     "entity (4)",
      "entityID (5)", "entityIDList (6)", "entityList (7)",   "floatList (8)",  "intValue (9)",
      "intList (10)", "rawData (11)",     "stringValue (12)", "stringList (13)"};
  static_assert(std::size(kNames) == w::MessageComponentProto::kStringList + 1);
  const auto i = static_cast<std::size_t>(s);
  return i < std::size(kNames) ? kNames[i] : "?";
}

class Reader {
 public:
  Reader(const w::MessageProto& m, const DecodeOptions& opt) : m_(m), opt_(opt) {}
  std::int32_t urn() const { return m_.urn(); }
  const std::optional<DecodeError>& error() const { return err_; }
  const DecodeOptions& options() const { return opt_; }

  /// Reads component `c` into `m`; after the first error nothing more is read.
  template <typename Kind, typename M, typename V>
  void get(const Component<Kind, M, V>& c, M& m) {
    if (const auto* found = need(c.key, Kind::kSlot)) Kind::get(*found, m.*c.member, *this, c.key);
  }
  const w::MessageComponentProto* need(U key, Slot slot) {
    if (err_) return nullptr;
    const w::MessageComponentProto* found = nullptr;
    for (const auto& e : m_.components()) {
      if (e.key() == key) found = &e.value();  // map semantics: the last entry of a key wins
    }
    if (found == nullptr) {
      fail(DecodeStatus::kMissingComponent, key, "missing");
      return nullptr;
    }
    if (found->component_case() != slot) {
      if (found->component_case() == w::MessageComponentProto::COMPONENT_NOT_SET && opt_.accept_unset_slot) {
        return found;  // the getters of an unset one-of return defaults, as Java's do
      }
      fail(DecodeStatus::kWrongSlot, key,
           "in wrong slot (" + std::string(slot_name(found->component_case())) + ", expected " +
               std::string(slot_name(slot)) + ")");
      return nullptr;
    }
    return found;
  }
  void fail(DecodeStatus status, U key, const std::string& what) {
    if (err_) return;
    err_ = DecodeError{status, m_.urn(), key,
                       std::string(urn::message_name(m_.urn())) + ": component " +
                           std::string(urn::component_name(key)) + " (" + std::to_string(key) + ") " + what};
  }
  void fail_nested(const DecodeError& inner, U key, const std::string& where) {
    if (err_) return;
    err_ = DecodeError{inner.status, m_.urn(), key,
                       std::string(urn::message_name(m_.urn())) + ": " + where + ": " + inner.what};
  }

 private:
  const w::MessageProto& m_;
  const DecodeOptions& opt_;
  std::optional<DecodeError> err_;
};

void HearingSlot::get(const w::MessageComponentProto& c, std::vector<AKSpeak>& v, Reader& r, U key) {
  int index = 0;
  for (const auto& heard : c.commandlist().commands()) {
    if (heard.urn() == AKSpeak::kUrn) {
      auto d = decode_message(heard, r.options());
      if (!d) {
        r.fail_nested(d.error(), key, "Hearing entry " + std::to_string(index));
        return;
      }
      v.push_back(std::get<AKSpeak>(std::move(d).value()));
    }
    ++index;  // other heard URNs (AKSay, AKTell, …) are skipped, as documented
  }
}

template <typename T>
DecodeResult<Message> decode_as(Reader& r) {
  T value;
  std::apply([&](const auto&... c) { (r.get(c, value), ...); }, kComponents<T>);
  if (r.error()) return *r.error();
  return Message(std::move(value));
}

template <std::size_t... I>
DecodeResult<Message> dispatch(Reader& r, std::index_sequence<I...>) {
  DecodeResult<Message> out = DecodeError{DecodeStatus::kUnknownMessage, r.urn(), 0,
                                          "unknown message URN " + std::to_string(r.urn())};
  (void)((std::variant_alternative_t<I, Message>::kUrn == r.urn()
              ? (out = decode_as<std::variant_alternative_t<I, Message>>(r), true)
              : false) ||
         ...);
  return out;
}

DecodeResult<Message> decode_message(const w::MessageProto& m, const DecodeOptions& opt) {
  Reader r(m, opt);
  return dispatch(r, std::make_index_sequence<std::variant_size_v<Message>>{});
}

DecodeError malformed(const std::string& what) {
  return DecodeError{DecodeStatus::kMalformed, 0, 0, what};
}

}  // namespace

// ---- public API
// ----------------------------------------------------------------------------------------------

std::int32_t message_urn(const Message& m) {
  return std::visit([](const auto& x) { return x.kUrn; }, m);
}

std::string_view message_name(const Message& m) {
  return urn::message_name(message_urn(m));
}

bool is_command(const Message& m) {
  const auto u = message_urn(m);
  return u >= urn::cmd::kRest && u <= urn::cmd::kSpeak;
}

bool is_action_command_urn(std::int32_t u) {
  switch (u) {
    case urn::cmd::kRest:
    case urn::cmd::kMove:
    case urn::cmd::kLoad:
    case urn::cmd::kUnload:
    case urn::cmd::kRescue:
    case urn::cmd::kClear:
    case urn::cmd::kClearArea:
    case urn::cmd::kExtinguish:
      return true;
    default:
      return false;
  }
}

bool is_action_command(const Message& m) {
  return is_action_command_urn(message_urn(m));
}

std::optional<EntityId> agent_id_of(const Message& m) {
  return std::visit(
      [](const auto& x) -> std::optional<EntityId> {
        if constexpr (requires { x.agent_id; }) {
          return x.agent_id;
        } else {
          return std::nullopt;
        }
      },
      m);
}

std::optional<std::int32_t> time_of(const Message& m) {
  return std::visit(
      [](const auto& x) -> std::optional<std::int32_t> {
        if constexpr (requires { x.time; }) {
          return x.time;
        } else {
          return std::nullopt;
        }
      },
      m);
}

std::string_view decode_status_name(DecodeStatus s) {
  static constexpr std::string_view kNames[] = {
      "ok", "malformed", "unknown message", "missing component", "wrong slot", "bad frame"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(DecodeStatus::kBadFrame) + 1);
  const auto i = static_cast<std::size_t>(s);
  return i < std::size(kNames) ? kNames[i] : "?";
}

Bytes encode_body(const Message& m) {
  google::protobuf::Arena arena;
  auto* proto = google::protobuf::Arena::CreateMessage<w::MessageProto>(&arena);
  encode_message(m, *proto);
  Bytes out(proto->ByteSizeLong());
  proto->SerializeWithCachedSizesToArray(out.data());
  return out;
}

void append_frame(const Message& m, Bytes& out) {
  google::protobuf::Arena arena;
  auto* proto = google::protobuf::Arena::CreateMessage<w::MessageProto>(&arena);
  encode_message(m, *proto);
  const std::size_t size = proto->ByteSizeLong();
  const std::size_t at = out.size();
  out.resize(at + FrameDecoder::kHeaderSize + size);
  write_be32(static_cast<std::int32_t>(size), out.data() + at);
  proto->SerializeWithCachedSizesToArray(out.data() + at + FrameDecoder::kHeaderSize);
}

Bytes encode_frame(const Message& m) {
  Bytes out;
  append_frame(m, out);
  return out;
}

Bytes make_frame(std::span<const std::uint8_t> body) {
  Bytes out(FrameDecoder::kHeaderSize + body.size());
  write_be32(static_cast<std::int32_t>(body.size()), out.data());
  std::copy(body.begin(), body.end(), out.begin() + FrameDecoder::kHeaderSize);
  return out;
}

DecodeResult<Message> decode_body(std::span<const std::uint8_t> body, const DecodeOptions& options) {
  if (body.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    return malformed("body of " + std::to_string(body.size()) + " bytes is too large to parse");
  }
  google::protobuf::Arena arena;
  auto* proto = google::protobuf::Arena::CreateMessage<w::MessageProto>(&arena);
  if (!proto->ParseFromArray(body.data(), static_cast<int>(body.size()))) {
    const auto u = peek_message_urn(body);
    DecodeError e =
        malformed("body of " + std::to_string(body.size()) + " bytes is not a valid MessageProto");
    if (u) {
      e.message_urn = *u;
      e.what = std::string(urn::message_name(*u)) + " (" + std::to_string(*u) + "): " + e.what;
    }
    return e;
  }
  return decode_message(*proto, options);
}

DecodeResult<Message> decode_frame(std::span<const std::uint8_t> frame, const DecodeOptions& options) {
  if (frame.size() < FrameDecoder::kHeaderSize) {
    return DecodeError{
        DecodeStatus::kBadFrame, 0, 0,
        "frame of " + std::to_string(frame.size()) + " bytes is shorter than its length prefix"};
  }
  const std::int32_t len = read_be32(frame.data());
  if (len < 0 || static_cast<std::size_t>(len) != frame.size() - FrameDecoder::kHeaderSize) {
    return DecodeError{DecodeStatus::kBadFrame, 0, 0,
                       "frame length prefix " + std::to_string(len) + " does not match the " +
                           std::to_string(frame.size() - FrameDecoder::kHeaderSize) + " body bytes"};
  }
  return decode_body(frame.subspan(FrameDecoder::kHeaderSize), options);
}

std::optional<std::int32_t> peek_message_urn(std::span<const std::uint8_t> body) {
  using google::protobuf::internal::WireFormatLite;
  if (body.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) return std::nullopt;
  google::protobuf::io::CodedInputStream in(body.data(), static_cast<int>(body.size()));
  std::optional<std::int32_t> urn_value;
  while (true) {
    const std::uint32_t tag = in.ReadTag();
    if (tag == 0) break;
    if (tag == WireFormatLite::MakeTag(1, WireFormatLite::WIRETYPE_VARINT)) {
      std::uint64_t v = 0;
      if (!in.ReadVarint64(&v)) return std::nullopt;
      urn_value = static_cast<std::int32_t>(static_cast<std::uint32_t>(v));
      continue;  // the last occurrence wins, as in protobuf
    }
    if (!WireFormatLite::SkipField(&in, tag)) return std::nullopt;
  }
  if (!in.ConsumedEntireMessage()) return std::nullopt;
  return urn_value.value_or(0);
}

}  // namespace rcrs
