#include "rcrs_protocol/messages.h"

#include <google/protobuf/arena.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>

#include <limits>
#include <type_traits>

#include "rcrs.pb.h"
#include "rcrs_protocol/frame_decoder.h"
#include "rcrs_protocol/urn.h"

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

Entity decode_entity(const w::EntityProto& p) {
  Entity e(p.entityid(), p.urn());
  for (const auto& prop : p.properties()) {
    Property decoded = decode_property(prop);
    e.set(decoded.urn, std::move(decoded.value));
  }
  return e;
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

// ---- message encoding: every component, in the Java order of captures/README
// -------------------------------

class Builder {
 public:
  explicit Builder(w::MessageProto& m) : m_(m) {}
  w::MessageComponentProto* add(U key) {
    auto* e = m_.add_components();
    e->set_key(key);
    return e->mutable_value();
  }
  void entity_id(U key, std::int32_t v) { add(key)->set_entityid(v); }
  void int_value(U key, std::int32_t v) { add(key)->set_intvalue(v); }
  void int_list(U key, const std::vector<std::int32_t>& v) {
    add(key)->mutable_intlist()->mutable_values()->Add(v.begin(), v.end());
  }
  void id_list(U key, const std::vector<std::int32_t>& v) {
    add(key)->mutable_entityidlist()->mutable_values()->Add(v.begin(), v.end());
  }
  void raw(U key, const Bytes& v) { add(key)->set_rawdata(v.data(), v.size()); }
  void str(U key, const std::string& v) { add(key)->set_stringvalue(v); }

 private:
  w::MessageProto& m_;
};

void encode_message(const Message& msg, w::MessageProto& out);

template <typename T>
void command_header(const T& c, Builder& b) {
  b.entity_id(urn::comp::kAgentId, c.agent_id);
  b.int_value(urn::comp::kTime, c.time);
}

void fields(const AKConnect& m, Builder& b) {
  b.int_value(urn::comp::kRequestId, m.request_id);
  b.int_value(urn::comp::kVersion, m.version);
  b.str(urn::comp::kName, m.name);
  b.int_list(urn::comp::kRequestedEntityTypes, m.requested_entity_types);
}
void fields(const AKAcknowledge& m, Builder& b) {
  b.int_value(urn::comp::kRequestId, m.request_id);
  b.entity_id(urn::comp::kAgentId, m.agent_id);
}
void fields(const KAConnectOK& m, Builder& b) {
  b.int_value(urn::comp::kRequestId, m.request_id);
  b.entity_id(urn::comp::kAgentId, m.agent_id);
  auto* list = b.add(urn::comp::kEntities)->mutable_entitylist()->mutable_entities();
  list->Reserve(static_cast<int>(m.entities.size()));
  for (const Entity& e : m.entities) encode_entity(e, list->Add());
  auto* cfg = b.add(urn::comp::kAgentConfig)->mutable_config();
  for (const auto& [k, v] : m.config.data()) {
    auto* entry = cfg->add_data();
    entry->set_key(k);
    entry->set_value(v);
  }
}
void fields(const KAConnectError& m, Builder& b) {
  b.int_value(urn::comp::kRequestId, m.request_id);
  b.str(urn::comp::kReason, m.reason);
}
void fields(const KASense& m, Builder& b) {
  b.entity_id(urn::comp::kAgentId, m.agent_id);
  b.int_value(urn::comp::kTime, m.time);
  encode_change_set(m.updates, b.add(urn::comp::kUpdates)->mutable_changeset());
  auto* heard = b.add(urn::comp::kHearing)->mutable_commandlist();
  for (const AKSpeak& s : m.hearing) encode_message(s, *heard->add_commands());
}
void fields(const Shutdown&, Builder&) {}
void fields(const AKRest& m, Builder& b) {
  command_header(m, b);
}
void fields(const AKMove& m, Builder& b) {
  command_header(m, b);
  b.id_list(urn::cmdcomp::kPath, m.path);
  b.int_value(urn::cmdcomp::kDestinationX, m.destination_x);
  b.int_value(urn::cmdcomp::kDestinationY, m.destination_y);
}
void fields(const AKLoad& m, Builder& b) {
  command_header(m, b);
  b.entity_id(urn::cmdcomp::kTarget, m.target);
}
void fields(const AKUnload& m, Builder& b) {
  command_header(m, b);
}
void fields(const AKSay& m, Builder& b) {
  command_header(m, b);
  b.raw(urn::cmdcomp::kMessage, m.message);
}
void fields(const AKTell& m, Builder& b) {
  command_header(m, b);
  b.int_value(urn::cmdcomp::kChannel, m.channel);
  b.raw(urn::cmdcomp::kMessage, m.message);
}
void fields(const AKExtinguish& m, Builder& b) {
  command_header(m, b);
  b.entity_id(urn::cmdcomp::kTarget, m.target);
  b.int_value(urn::cmdcomp::kWater, m.water);
}
void fields(const AKRescue& m, Builder& b) {
  command_header(m, b);
  b.entity_id(urn::cmdcomp::kTarget, m.target);
}
void fields(const AKClear& m, Builder& b) {
  command_header(m, b);
  b.entity_id(urn::cmdcomp::kTarget, m.target);
}
void fields(const AKClearArea& m, Builder& b) {
  command_header(m, b);
  b.int_value(urn::cmdcomp::kDestinationX, m.destination_x);
  b.int_value(urn::cmdcomp::kDestinationY, m.destination_y);
}
void fields(const AKSubscribe& m, Builder& b) {
  command_header(m, b);
  b.int_list(urn::cmdcomp::kChannels, m.channels);
}
void fields(const AKSpeak& m, Builder& b) {
  command_header(m, b);
  b.int_value(urn::cmdcomp::kChannel, m.channel);
  b.raw(urn::cmdcomp::kMessage, m.message);
}

void encode_message(const Message& msg, w::MessageProto& out) {
  std::visit(
      [&out](const auto& m) {
        out.set_urn(m.kUrn);
        Builder b(out);
        fields(m, b);
      },
      msg);
}

// ---- message decoding
// ----------------------------------------------------------------------------------------

std::string_view slot_name(Slot s) {
  switch (s) {
    case w::MessageComponentProto::kChangeSet:
      return "changeSet (1)";
    case w::MessageComponentProto::kCommandList:
      return "commandList (2)";
    case w::MessageComponentProto::kConfig:
      return "config (3)";
    case w::MessageComponentProto::kEntity:
      return "entity (4)";
    case w::MessageComponentProto::kEntityID:
      return "entityID (5)";
    case w::MessageComponentProto::kEntityIDList:
      return "entityIDList (6)";
    case w::MessageComponentProto::kEntityList:
      return "entityList (7)";
    case w::MessageComponentProto::kFloatList:
      return "floatList (8)";
    case w::MessageComponentProto::kIntValue:
      return "intValue (9)";
    case w::MessageComponentProto::kIntList:
      return "intList (10)";
    case w::MessageComponentProto::kRawData:
      return "rawData (11)";
    case w::MessageComponentProto::kStringValue:
      return "stringValue (12)";
    case w::MessageComponentProto::kStringList:
      return "stringList (13)";
    case w::MessageComponentProto::COMPONENT_NOT_SET:
      return "none";
  }
  return "?";
}

class Reader {
 public:
  Reader(const w::MessageProto& m, const DecodeOptions& opt) : m_(m), opt_(opt) {}
  std::int32_t urn() const { return m_.urn(); }
  const std::optional<DecodeError>& error() const { return err_; }
  const DecodeOptions& options() const { return opt_; }

  std::int32_t entity_id(U key) {
    const auto* c = need(key, w::MessageComponentProto::kEntityID);
    return c ? c->entityid() : 0;
  }
  std::int32_t int_value(U key) {
    const auto* c = need(key, w::MessageComponentProto::kIntValue);
    return c ? c->intvalue() : 0;
  }
  std::vector<std::int32_t> int_list(U key) {
    const auto* c = need(key, w::MessageComponentProto::kIntList);
    return c ? to_vector(c->intlist()) : std::vector<std::int32_t>{};
  }
  std::vector<std::int32_t> id_list(U key) {
    const auto* c = need(key, w::MessageComponentProto::kEntityIDList);
    return c ? to_vector(c->entityidlist()) : std::vector<std::int32_t>{};
  }
  Bytes raw(U key) {
    const auto* c = need(key, w::MessageComponentProto::kRawData);
    return c ? Bytes(c->rawdata().begin(), c->rawdata().end()) : Bytes{};
  }
  std::string str(U key) {
    const auto* c = need(key, w::MessageComponentProto::kStringValue);
    return c ? c->stringvalue() : std::string{};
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

DecodeResult<Message> decode_message(const w::MessageProto& m, const DecodeOptions& opt);

template <typename T>
void header(Reader& r, T& c) {
  c.agent_id = r.entity_id(urn::comp::kAgentId);
  c.time = r.int_value(urn::comp::kTime);
}

void read(Reader& r, AKConnect& m) {
  m.request_id = r.int_value(urn::comp::kRequestId);
  m.version = r.int_value(urn::comp::kVersion);
  m.name = r.str(urn::comp::kName);
  m.requested_entity_types = r.int_list(urn::comp::kRequestedEntityTypes);
}
void read(Reader& r, AKAcknowledge& m) {
  m.request_id = r.int_value(urn::comp::kRequestId);
  m.agent_id = r.entity_id(urn::comp::kAgentId);
}
void read(Reader& r, KAConnectOK& m) {
  m.request_id = r.int_value(urn::comp::kRequestId);
  m.agent_id = r.entity_id(urn::comp::kAgentId);
  if (const auto* c = r.need(urn::comp::kEntities, w::MessageComponentProto::kEntityList)) {
    const auto& list = c->entitylist().entities();
    m.entities.reserve(static_cast<std::size_t>(list.size()));
    for (const auto& e : list) m.entities.push_back(decode_entity(e));
  }
  if (const auto* c = r.need(urn::comp::kAgentConfig, w::MessageComponentProto::kConfig)) {
    for (const auto& entry : c->config().data()) m.config.set(entry.key(), entry.value(), "KAConnectOK");
  }
}
void read(Reader& r, KAConnectError& m) {
  m.request_id = r.int_value(urn::comp::kRequestId);
  m.reason = r.str(urn::comp::kReason);
}
void read(Reader& r, KASense& m) {
  m.agent_id = r.entity_id(urn::comp::kAgentId);
  m.time = r.int_value(urn::comp::kTime);
  if (const auto* c = r.need(urn::comp::kUpdates, w::MessageComponentProto::kChangeSet)) {
    m.updates = decode_change_set(c->changeset());
  }
  if (const auto* c = r.need(urn::comp::kHearing, w::MessageComponentProto::kCommandList)) {
    int index = 0;
    for (const auto& heard : c->commandlist().commands()) {
      if (heard.urn() == AKSpeak::kUrn) {
        auto d = decode_message(heard, r.options());
        if (!d) {
          r.fail_nested(d.error(), urn::comp::kHearing, "Hearing entry " + std::to_string(index));
          return;
        }
        m.hearing.push_back(std::get<AKSpeak>(std::move(d).value()));
      }
      ++index;  // other heard URNs (AKSay, AKTell, …) are skipped, as documented
    }
  }
}
void read(Reader&, Shutdown&) {}
void read(Reader& r, AKRest& m) {
  header(r, m);
}
void read(Reader& r, AKMove& m) {
  header(r, m);
  m.path = r.id_list(urn::cmdcomp::kPath);
  m.destination_x = r.int_value(urn::cmdcomp::kDestinationX);
  m.destination_y = r.int_value(urn::cmdcomp::kDestinationY);
}
void read(Reader& r, AKLoad& m) {
  header(r, m);
  m.target = r.entity_id(urn::cmdcomp::kTarget);
}
void read(Reader& r, AKUnload& m) {
  header(r, m);
}
void read(Reader& r, AKSay& m) {
  header(r, m);
  m.message = r.raw(urn::cmdcomp::kMessage);
}
void read(Reader& r, AKTell& m) {
  header(r, m);
  m.channel = r.int_value(urn::cmdcomp::kChannel);
  m.message = r.raw(urn::cmdcomp::kMessage);
}
void read(Reader& r, AKExtinguish& m) {
  header(r, m);
  m.target = r.entity_id(urn::cmdcomp::kTarget);
  m.water = r.int_value(urn::cmdcomp::kWater);
}
void read(Reader& r, AKRescue& m) {
  header(r, m);
  m.target = r.entity_id(urn::cmdcomp::kTarget);
}
void read(Reader& r, AKClear& m) {
  header(r, m);
  m.target = r.entity_id(urn::cmdcomp::kTarget);
}
void read(Reader& r, AKClearArea& m) {
  header(r, m);
  m.destination_x = r.int_value(urn::cmdcomp::kDestinationX);
  m.destination_y = r.int_value(urn::cmdcomp::kDestinationY);
}
void read(Reader& r, AKSubscribe& m) {
  header(r, m);
  m.channels = r.int_list(urn::cmdcomp::kChannels);
}
void read(Reader& r, AKSpeak& m) {
  header(r, m);
  m.channel = r.int_value(urn::cmdcomp::kChannel);
  m.message = r.raw(urn::cmdcomp::kMessage);
}

template <typename T>
DecodeResult<Message> decode_as(Reader& r) {
  T value;
  read(r, value);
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
  switch (s) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kMalformed:
      return "malformed";
    case DecodeStatus::kUnknownMessage:
      return "unknown message";
    case DecodeStatus::kMissingComponent:
      return "missing component";
    case DecodeStatus::kWrongSlot:
      return "wrong slot";
    case DecodeStatus::kBadFrame:
      return "bad frame";
  }
  return "?";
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
