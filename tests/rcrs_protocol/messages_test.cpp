// Typed messages: the §16 test vectors (decode and byte-exact encode), the KASense example, round trips of
// every message, and the error results (missing component, wrong slot, unknown URN, garbage).
#include "rcrs_protocol/messages.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "rcrs_protocol/urn.h"
#include "test_util.h"
#include "wire_builder.h"

namespace rcrs {
namespace {

using test::hex;
using test::to_hex;

constexpr EntityId kFb = 210552869;

template <typename T>
T decode_as(const Bytes& frame) {
  auto r = decode_frame(frame);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what);
  if (!r.ok()) return T{};
  EXPECT_TRUE(std::holds_alternative<T>(*r)) << "decoded as " << message_name(*r);
  return std::holds_alternative<T>(*r) ? std::get<T>(*r) : T{};
}

// ---- §16 test vectors
// --------------------------------------------------------------------------------------

struct Vector {
  const char* name;
  Message message;
  const char* frame;
};

std::vector<Vector> vectors() {
  return {
      {"AKConnect", AKConnect{1, 2, "fb", {4364}},
       "00 00 00 2d 08 92 02 12 07 08 81 04 12 02 48 01 12 07 08 83 04 12 02 48 02 12 09 08 84 04 12 04 62 "
       "02 66 62 "
       "12 0b 08 85 04 12 06 52 04 0a 02 8c 22"},
      {"AKAcknowledge", AKAcknowledge{1, kFb},
       "00 00 00 18 08 93 02 12 07 08 81 04 12 02 48 01 12 0a 08 82 04 12 05 28 a5 90 b3 64"},
      {"AKExtinguish", AKExtinguish{.agent_id = kFb, .time = 5, .target = 3, .water = 3000},
       "00 00 00 2b 08 87 26 12 0a 08 82 04 12 05 28 a5 90 b3 64 12 07 08 8e 04 12 02 48 05 12 07 08 81 28 "
       "12 02 28 "
       "03 12 08 08 84 28 12 03 48 b8 17"},
      {"AKMove", AKMove{.agent_id = kFb, .time = 5, .path = {255, 256}},
       "00 00 00 4b 08 82 26 12 0a 08 82 04 12 05 28 a5 90 b3 64 12 07 08 8e 04 12 02 48 05 12 0d 08 85 28 "
       "12 08 32 "
       "06 0a 04 ff 01 80 02 12 10 08 82 28 12 0b 48 ff ff ff ff ff ff ff ff ff 01 12 10 08 83 28 12 0b 48 "
       "ff ff ff "
       "ff ff ff ff ff ff 01"},
      {"AKSubscribe", AKSubscribe{.agent_id = kFb, .time = 3, .channels = {1}},
       "00 00 00 24 08 8b 26 12 0a 08 82 04 12 05 28 a5 90 b3 64 12 07 08 8e 04 12 02 48 03 12 0a 08 88 28 "
       "12 05 52 "
       "03 0a 01 01"},
      {"AKSpeak", AKSpeak{.agent_id = kFb, .time = 4, .channel = 1, .message = test::bytes_of("hi")},
       "00 00 00 2c 08 8c 26 12 0a 08 82 04 12 05 28 a5 90 b3 64 12 07 08 8e 04 12 02 48 04 12 07 08 87 28 "
       "12 02 48 "
       "01 12 09 08 86 28 12 04 5a 02 68 69"},
      {"AKRest", AKRest{.agent_id = kFb, .time = 4},
       "00 00 00 18 08 81 26 12 0a 08 82 04 12 05 28 a5 90 b3 64 12 07 08 8e 04 12 02 48 04"},
      {"Shutdown", Shutdown{}, "00 00 00 03 08 97 02"},
  };
}

TEST(Section16Vectors, DecodeToTheDocumentedValues) {
  for (const auto& v : vectors()) {
    SCOPED_TRACE(v.name);
    auto r = decode_frame(hex(v.frame));
    ASSERT_TRUE(r.ok()) << r.error().what;
    EXPECT_EQ(*r, v.message);
    EXPECT_EQ(message_name(*r), v.name);
  }
  // A few fields spelled out, so a symmetric encode/decode bug cannot hide behind operator==.
  const auto move = decode_as<AKMove>(hex(vectors()[3].frame));
  EXPECT_EQ(move.agent_id, kFb);
  EXPECT_EQ(move.time, 5);
  EXPECT_EQ(move.path, (std::vector<EntityId>{255, 256}));
  EXPECT_EQ(move.destination_x, -1);
  EXPECT_EQ(move.destination_y, -1);
  const auto ext = decode_as<AKExtinguish>(hex(vectors()[2].frame));
  EXPECT_EQ(ext.target, 3);
  EXPECT_EQ(ext.water, 3000);
  const auto con = decode_as<AKConnect>(hex(vectors()[0].frame));
  EXPECT_EQ(con.request_id, 1);
  EXPECT_EQ(con.version, 2);
  EXPECT_EQ(con.name, "fb");
  EXPECT_EQ(con.requested_entity_types, (std::vector<std::int32_t>{4364}));
}

TEST(Section16Vectors, EncodeByteForByte) {
  for (const auto& v : vectors()) {
    SCOPED_TRACE(v.name);
    EXPECT_EQ(to_hex(encode_frame(v.message)), to_hex(hex(v.frame)));
    const Bytes body = encode_body(v.message);
    EXPECT_EQ(make_frame(body), hex(v.frame));
  }
}

TEST(Section16Vectors, KASenseExampleDecodes) {
  const Bytes body =
      hex("08 96 02 12 07 08 82 04 12 02 28 07 12 07 08 8e 04 12 02 48 01 12 1c 08 8f 04 12 17 0a 15 0a 13 "
          "08 2a 10 84 "
          "22 1a 07 08 8d 24 10 01 18 00 1a 03 08 9d 24 12 07 08 90 04 12 02 12 00");
  auto r = decode_body(body);
  ASSERT_TRUE(r.ok()) << r.error().what;
  const auto& s = std::get<KASense>(*r);
  EXPECT_EQ(s.agent_id, 7);
  EXPECT_EQ(s.time, 1);
  ASSERT_EQ(s.updates.changes.size(), 1u);
  const EntityChange& c = s.updates.changes[0];
  EXPECT_EQ(c.id, 42);
  EXPECT_EQ(c.urn, urn::entity::kBuilding);
  ASSERT_EQ(c.properties.size(), 2u);
  EXPECT_EQ(c.properties[0].urn, urn::prop::kFieryness);
  ASSERT_TRUE(c.properties[0].defined());
  EXPECT_EQ(std::get<std::int32_t>(c.properties[0].value), 0);
  EXPECT_EQ(c.properties[1].urn, urn::prop::kTemperature);
  EXPECT_FALSE(c.properties[1].defined());
  EXPECT_TRUE(s.updates.deletes.empty());
  EXPECT_TRUE(s.hearing.empty());
  // Java wrote it; our encoder writes the same bytes.
  EXPECT_EQ(to_hex(encode_body(s)), to_hex(body));

  // Applied to a table: FIERYNESS defined 0, TEMPERATURE present but undefined.
  EntityTable table;
  const auto stats = table.apply(s.updates);
  EXPECT_EQ(stats.created, 1u);
  const Entity* b = table.find(42);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->fieryness(), 0);
  ASSERT_NE(b->find(urn::prop::kTemperature), nullptr);
  EXPECT_FALSE(b->is_defined(urn::prop::kTemperature));
}

// ---- round trips
// ---------------------------------------------------------------------------------------------

Entity rich_building() {
  Entity e(960, urn::entity::kBuilding);
  e.set(urn::prop::kX, 123456);
  e.set(urn::prop::kY, -5);
  e.set(urn::prop::kEdges, std::vector<Edge>{{0, 0, 10, 0, 0}, {10, 0, 10, 10, 961}, {10, 10, 0, 0, -1}});
  e.set(urn::prop::kIgnition, true);
  e.set(urn::prop::kFieryness, 3);
  e.undefine(urn::prop::kTemperature);
  e.set(urn::prop::kBlockades, std::vector<std::int32_t>{});
  e.set(4700, 2.5);                         // doubleValue (no standard property; still carried)
  e.set(4701, Bytes{0, 1, 255});            // byteList
  e.set(4702, IntMatrix{{1, 2}, {}, {3}});  // intMatrix
  e.set(4703, Point2D{1.5, -2.25});         // point2D
  return e;
}

std::vector<Message> every_message() {
  Config cfg;
  cfg.set("fire.tank.maximum", "15000");
  cfg.set("kernel.agents.ignoreuntil", "3");
  cfg.set("empty.value", "");
  Entity fb(kFb, urn::entity::kFireBrigade);
  fb.set(urn::prop::kPositionHistory, std::vector<std::int32_t>{});
  fb.set(urn::prop::kWaterQuantity, 15000);
  ChangeSet cs;
  cs.changes.push_back(
      EntityChange{42,
                   urn::entity::kBuilding,
                   {Property{urn::prop::kFieryness, 0}, Property{urn::prop::kTemperature, {}}}});
  cs.changes.push_back(
      EntityChange{99,
                   urn::entity::kBlockade,
                   {Property{urn::prop::kApexes, std::vector<std::int32_t>{1, 2, 3, 4, 5, 6}}}});
  cs.deletes = {7, 8};
  const AKSpeak heard{
      .agent_id = 482151809, .time = 3, .channel = 1, .message = test::bytes_of("Extinguishing 955")};
  return {
      AKConnect{9, 2, "sample.SampleCentre", {4360, 4361, 4362}},
      AKAcknowledge{9, 248},
      KAConnectOK{9, kFb, {rich_building(), fb, Entity(5, urn::entity::kRoad)}, cfg},
      KAConnectError{11, "No more agents"},
      KASense{kFb, 4, cs, {heard, AKSpeak{.agent_id = kFb, .time = 3, .channel = 0, .message = {}}}},
      KASense{kFb, 1, {}, {}},
      Shutdown{},
      AKRest{.agent_id = kFb, .time = 1},
      AKMove{.agent_id = kFb, .time = 2, .path = {279, 274, 976}, .destination_x = 1000, .destination_y = -2},
      AKMove{.agent_id = kFb, .time = 2, .path = {}},
      AKLoad{.agent_id = kFb, .time = 3, .target = 77},
      AKUnload{.agent_id = kFb, .time = 3},
      AKSay{.agent_id = kFb, .time = 3, .message = test::bytes_of("Help")},
      AKTell{.agent_id = kFb, .time = 3, .channel = 2, .message = Bytes{0, 0, 7}},
      AKExtinguish{.agent_id = kFb, .time = 6, .target = 255, .water = 3000},
      AKRescue{.agent_id = kFb, .time = 7, .target = 1234},
      AKClear{.agent_id = kFb, .time = 8, .target = 4321},
      AKClearArea{.agent_id = kFb, .time = 9, .destination_x = -100, .destination_y = 200},
      AKSubscribe{.agent_id = kFb, .time = 3, .channels = {1, 2}},
      AKSubscribe{.agent_id = kFb, .time = 3, .channels = {}},
      AKSpeak{.agent_id = kFb, .time = 4, .channel = 1, .message = Bytes{0xde, 0xad, 0x00, 0xbe, 0xef}},
  };
}

TEST(MessageRoundTrip, EveryMessageSurvivesBodyAndFrame) {
  std::set<std::int32_t> urns;
  for (const Message& m : every_message()) {
    SCOPED_TRACE(std::string(message_name(m)));
    urns.insert(message_urn(m));
    auto body = decode_body(encode_body(m));
    ASSERT_TRUE(body.ok()) << body.error().what;
    EXPECT_EQ(*body, m);
    auto frame = decode_frame(encode_frame(m));
    ASSERT_TRUE(frame.ok()) << frame.error().what;
    EXPECT_EQ(*frame, m);
    EXPECT_EQ(encode_body(*frame), encode_body(m));  // deterministic
  }
  EXPECT_EQ(urns.size(), std::variant_size_v<Message>) << "every alternative of Message is covered";
}

TEST(MessageRoundTrip, UndefinedAndOddPropertiesKeepTheirState) {
  KAConnectOK ok{1, 2, {rich_building()}, {}};
  auto r = decode_body(encode_body(ok));
  ASSERT_TRUE(r.ok());
  const Entity& e = std::get<KAConnectOK>(*r).entities.at(0);
  ASSERT_NE(e.find(urn::prop::kTemperature), nullptr);
  EXPECT_FALSE(e.find(urn::prop::kTemperature)->defined());
  EXPECT_EQ(e.get_bool(urn::prop::kIgnition), true);
  ASSERT_NE(e.get_int_list(urn::prop::kBlockades), nullptr);
  EXPECT_TRUE(e.get_int_list(urn::prop::kBlockades)->empty());
  EXPECT_EQ(e.neighbours(), (std::vector<EntityId>{961}));
  EXPECT_EQ(std::get<Point2D>(e.find(4703)->value), (Point2D{1.5, -2.25}));
}

TEST(MessageRoundTrip, ComponentOrderDoesNotMatter) {
  for (const Message& m : every_message()) {
    SCOPED_TRACE(std::string(message_name(m)));
    auto s = test::split(encode_body(m));
    std::reverse(s.entries.begin(), s.entries.end());
    auto r = decode_body(test::join(s));
    ASSERT_TRUE(r.ok()) << r.error().what;
    EXPECT_EQ(*r, m);
  }
}

// ---- errors
// ----------------------------------------------------------------------------------------------------

TEST(MessageErrors, EveryMissingComponentIsNamed) {
  for (const Message& m : every_message()) {
    const auto whole = test::split(encode_body(m));
    for (std::size_t i = 0; i < whole.entries.size(); ++i) {
      auto s = whole;
      const std::int32_t key = s.entries[i].first;
      s.entries.erase(s.entries.begin() + static_cast<std::ptrdiff_t>(i));
      SCOPED_TRACE(std::string(message_name(m)) + " without " + std::to_string(key));
      auto r = decode_body(test::join(s));
      ASSERT_FALSE(r.ok());
      EXPECT_EQ(r.status(), DecodeStatus::kMissingComponent);
      EXPECT_EQ(r.error().message_urn, message_urn(m));
      EXPECT_EQ(r.error().component_urn, key);
      const std::string expected = std::string(message_name(m)) + ": component " +
                                   std::string(urn::component_name(key)) + " (" + std::to_string(key) +
                                   ") missing";
      EXPECT_EQ(r.error().what, expected);
    }
  }
}

TEST(MessageErrors, AKMovePathMissingReadsAsDocumented) {
  const Bytes b = test::body(
      urn::cmd::kMove, {test::entry(514, test::comp_int(5, kFb)), test::entry(526, test::comp_int(9, 5)),
                        test::entry(5122, test::comp_int(9, -1)), test::entry(5123, test::comp_int(9, -1))});
  auto r = decode_body(b);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what, "AKMove: component Path (5125) missing");
}

TEST(MessageErrors, WrongSlotIsNamed) {
  // AgentID in intValue (9) instead of entityID (5): the Java kernel would read 0 and ignore the command.
  const Bytes agent_in_9 = test::body(
      urn::cmd::kRest, {test::entry(514, test::comp_int(9, kFb)), test::entry(526, test::comp_int(9, 4))});
  auto r = decode_body(agent_in_9);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status(), DecodeStatus::kWrongSlot);
  EXPECT_EQ(r.error().component_urn, 514);
  EXPECT_EQ(r.error().what,
            "AKRest: component AgentID (514) in wrong slot (intValue (9), expected entityID (5))");

  // Path in intList (10) instead of entityIDList (6); Channels in entityIDList instead of intList.
  const Bytes path_in_10 = test::body(
      urn::cmd::kMove, {test::entry(514, test::comp_int(5, kFb)), test::entry(526, test::comp_int(9, 5)),
                        test::entry(5125, test::comp_list(10, {1, 2})),
                        test::entry(5122, test::comp_int(9, -1)), test::entry(5123, test::comp_int(9, -1))});
  auto m = decode_body(path_in_10);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().what,
            "AKMove: component Path (5125) in wrong slot (intList (10), expected entityIDList (6))");
  const Bytes channels_in_6 = test::body(
      urn::cmd::kSubscribe, {test::entry(514, test::comp_int(5, kFb)), test::entry(526, test::comp_int(9, 3)),
                             test::entry(5128, test::comp_list(6, {1}))});
  auto c = decode_body(channels_in_6);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status(), DecodeStatus::kWrongSlot);
  EXPECT_EQ(c.error().component_urn, 5128);
}

TEST(MessageErrors, UnsetSlotIsWrongUnlessAccepted) {
  // A map entry whose value has no one-of set (§4 "Zero values"), e.g. an empty path from a Python client.
  const Bytes b = test::body(
      urn::cmd::kMove, {test::entry(514, test::comp_int(5, kFb)), test::entry(526, test::comp_int(9, 5)),
                        test::entry(5125, Bytes{}), test::entry(5122, test::comp_int(9, -1)),
                        test::entry(5123, test::comp_int(9, -1))});
  auto strict = decode_body(b);
  ASSERT_FALSE(strict.ok());
  EXPECT_EQ(strict.status(), DecodeStatus::kWrongSlot);
  EXPECT_NE(strict.error().what.find("wrong slot (none"), std::string::npos) << strict.error().what;
  auto lenient = decode_body(b, DecodeOptions{.accept_unset_slot = true});
  ASSERT_TRUE(lenient.ok()) << lenient.error().what;
  EXPECT_TRUE(std::get<AKMove>(*lenient).path.empty());
  EXPECT_EQ(std::get<AKMove>(*lenient).agent_id, kFb);
}

TEST(MessageErrors, DuplicateKeyLastWinsAsInAMap) {
  const Bytes b = test::body(urn::cmd::kRest,
                             {test::entry(514, test::comp_int(5, 1)), test::entry(526, test::comp_int(9, 4)),
                              test::entry(514, test::comp_int(5, 2))});
  auto r = decode_body(b);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(std::get<AKRest>(*r).agent_id, 2);
}

TEST(MessageErrors, ExtraUnknownComponentsAreIgnored) {
  auto s = test::split(encode_body(AKRest{.agent_id = kFb, .time = 4}));
  s.entries.emplace_back(9999, test::entry(9999, test::comp_int(9, 1)));
  auto r = decode_body(test::join(s));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, Message(AKRest{.agent_id = kFb, .time = 4}));
}

TEST(MessageErrors, UnknownUrnIsItsOwnStatus) {
  for (std::int32_t u : {0, 257, 273, 280, 4353, 4877, 9999, -1}) {
    SCOPED_TRACE(u);
    auto r = decode_body(test::body(u, {}));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status(), DecodeStatus::kUnknownMessage);
    EXPECT_EQ(r.error().message_urn, u);
  }
  EXPECT_EQ(peek_message_urn(test::body(4866, {})), 4866);
}

TEST(MessageErrors, GarbageAndTruncationAreMalformedNotCrashes) {
  const Bytes good = encode_body(AKMove{.agent_id = kFb, .time = 5, .path = {255, 256}});
  // Every strict prefix either fails to parse or lacks a component; none is accepted as the whole message.
  for (std::size_t n = 1; n < good.size(); ++n) {
    auto r = decode_body(std::span<const std::uint8_t>(good.data(), n));
    EXPECT_FALSE(r.ok()) << "prefix " << n;
  }
  auto g = decode_body(hex("ff ff ff ff ff ff ff ff ff ff ff"));
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.status(), DecodeStatus::kMalformed);
  auto bad_wire_type = decode_body(hex("0f 01 02"));
  EXPECT_EQ(bad_wire_type.status(), DecodeStatus::kMalformed);
  auto frame = decode_frame(hex("00 00 00 05 08 97 02"));
  EXPECT_EQ(frame.status(), DecodeStatus::kBadFrame);
  EXPECT_EQ(decode_frame(hex("00 00")).status(), DecodeStatus::kBadFrame);
  EXPECT_EQ(decode_frame(hex("ff ff ff ff 08")).status(), DecodeStatus::kBadFrame);
  EXPECT_THROW((void)g.value(), std::logic_error);
}

/// A KASense body for agent 1 at `time`: Updates holding the ChangeSetProto `change_set`, Hearing holding the
/// MessageListProto `commands`, each in its slot.
Bytes ka_sense_body(std::int32_t time, const Bytes& change_set, const Bytes& commands) {
  Bytes updates;
  test::put_len(updates, 1, change_set);
  Bytes hearing;
  test::put_len(hearing, 2, commands);
  return test::body(urn::msg::kKaSense,
                    {test::entry(514, test::comp_int(5, 1)), test::entry(526, test::comp_int(9, time)),
                     test::entry(527, updates), test::entry(528, hearing)});
}

TEST(MessageErrors, HearingEntryErrorNamesTheEntry) {
  // A heard AKSpeak without its Channel.
  const Bytes speak = test::body(
      urn::cmd::kSpeak, {test::entry(514, test::comp_int(5, 1)), test::entry(526, test::comp_int(9, 3)),
                         test::entry(5126, test::comp_bytes(11, test::bytes_of("x")))});
  Bytes list;
  test::put_len(list, 1, speak);
  const Bytes b = ka_sense_body(4, {}, list);
  auto r = decode_body(b);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status(), DecodeStatus::kMissingComponent);
  EXPECT_EQ(r.error().what, "KASense: Hearing entry 0: AKSpeak: component Channel (5127) missing");
}

// ---- property slots
// --------------------------------------------------------------------------------------------

Bytes change_set_with_property(const Bytes& property) {
  Bytes change;
  test::put_tag(change, 1, 0);
  test::put_int32(change, 42);
  test::put_tag(change, 2, 0);
  test::put_int32(change, urn::entity::kBuilding);
  test::put_len(change, 3, property);
  Bytes cs;
  test::put_len(cs, 1, change);
  return ka_sense_body(1, cs, {});
}

Property only_property(const Bytes& body) {
  auto r = decode_body(body);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what);
  if (!r.ok()) return {};
  return std::get<KASense>(*r).updates.changes.at(0).properties.at(0);
}

TEST(PropertySlots, UnexpectedSlotKeepsTheSlotsValue) {
  Bytes p;  // FIERYNESS (int per §3.4) sent as boolValue true
  test::put_tag(p, 1, 0);
  test::put_int32(p, urn::prop::kFieryness);
  test::put_tag(p, 2, 0);
  test::put_int32(p, 1);
  test::put_tag(p, 4, 0);
  test::put_int32(p, 1);
  const Property prop = only_property(change_set_with_property(p));
  EXPECT_EQ(prop.value, PropertyValue(true));
}

TEST(PropertySlots, DefinedWithoutValueGetsTheKindsDefault) {
  for (auto [u, expected] : std::vector<std::pair<std::int32_t, PropertyValue>>{
           {urn::prop::kFieryness, std::int32_t{0}},
           {urn::prop::kIgnition, false},
           {urn::prop::kBlockades, std::vector<std::int32_t>{}},
           {urn::prop::kEdges, std::vector<Edge>{}}}) {
    SCOPED_TRACE(u);
    Bytes p;
    test::put_tag(p, 1, 0);
    test::put_int32(p, u);
    test::put_tag(p, 2, 0);
    test::put_int32(p, 1);
    EXPECT_EQ(only_property(change_set_with_property(p)).value, expected);
  }
}

TEST(PropertySlots, NotDefinedWinsOverAValue) {
  Bytes p;  // defined = false but an intValue present: undefined, as Java undefines
  test::put_tag(p, 1, 0);
  test::put_int32(p, urn::prop::kTemperature);
  test::put_tag(p, 3, 0);
  test::put_int32(p, 93);
  EXPECT_FALSE(only_property(change_set_with_property(p)).defined());
}

// ---- helpers
// ---------------------------------------------------------------------------------------------------

TEST(MessageHelpers, UrnsIdsTimesAndActions) {
  EXPECT_EQ(message_urn(AKMove{}), 4866);
  EXPECT_EQ(message_urn(Shutdown{}), 279);
  EXPECT_EQ(message_name(KASense{}), "KASense");
  EXPECT_EQ(agent_id_of(AKExtinguish{.agent_id = 5}), 5);
  EXPECT_EQ(agent_id_of(KASense{.agent_id = 6}), 6);
  EXPECT_EQ(agent_id_of(AKConnect{}), std::nullopt);
  EXPECT_EQ(agent_id_of(Shutdown{}), std::nullopt);
  EXPECT_EQ(time_of(AKSpeak{.time = 9}), 9);
  EXPECT_EQ(time_of(AKAcknowledge{}), std::nullopt);
  const std::set<std::int32_t> actions = {4865, 4866, 4867, 4868, 4871, 4872, 4873, 4874};
  for (const Message& m : every_message()) {
    SCOPED_TRACE(std::string(message_name(m)));
    EXPECT_EQ(is_action_command(m), actions.count(message_urn(m)) == 1);
    EXPECT_EQ(is_command(m), message_urn(m) >= 4865 && message_urn(m) <= 4876);
  }
  EXPECT_FALSE(is_action_command(AKSpeak{}));
  EXPECT_FALSE(is_action_command(AKSubscribe{}));
  EXPECT_EQ(decode_status_name(DecodeStatus::kWrongSlot), "wrong slot");
}

}  // namespace
}  // namespace rcrs
