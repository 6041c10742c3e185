// The recorded real-kernel session (../shared/captures/testmap-fires-fb-session): every frame decodes and
// re-encodes, the facts of its README hold, the streams decode at any chunking, the variant file matches.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "rcrs_protocol/frame_decoder.h"
#include "rcrs_protocol/messages.h"
#include "rcrs_protocol/urn.h"
#include "test_util.h"
#include "rcrs_test/sense_lookup.h"

namespace rcrs {
namespace {

namespace fs = std::filesystem;
using namespace rcrs::urn;  // NOLINT: test file

constexpr EntityId kFb = 1102153632;

struct Frame {
  std::string file;  // "013-fb-k2a-KASense-t04.bin"
  std::string conn;  // fb, fs, err-py, err-java
  bool to_agent = false;
  std::string name;  // KASense
  int step = -1;
  Bytes bytes;
  Message message;
};

std::string stem_field(const std::string& file, const std::string& conn) {
  return file.substr(4 + conn.size() + 1);  // after "NNN-<conn>-"
}

// Every frame file of the session, in file order, decoded.
const std::vector<Frame>& frames() {
  static const std::vector<Frame> all = [] {
    std::vector<Frame> out;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(test::capture_dir())) {
      if (e.path().extension() == ".bin") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& p : files) {
      Frame f;
      f.file = p.filename().string();
      for (const char* c : {"err-java", "err-py", "fb", "fs"}) {
        if (f.file.compare(4, std::string(c).size() + 1, std::string(c) + "-") == 0) {
          f.conn = c;
          break;
        }
      }
      std::string rest = stem_field(f.file, f.conn);  // "k2a-KASense-t04.bin"
      f.to_agent = rest.rfind("k2a", 0) == 0;
      rest = rest.substr(4, rest.size() - 4 - 4);  // "KASense-t04"
      const auto dash = rest.find("-t");
      if (dash != std::string::npos) {
        f.step = std::stoi(rest.substr(dash + 2));
        rest = rest.substr(0, dash);
      }
      f.name = rest;
      f.bytes = test::read_file(p);
      auto r = decode_frame(f.bytes);
      if (r.ok()) f.message = std::move(r).value();
      out.push_back(std::move(f));
    }
    return out;
  }();
  return all;
}

const Frame& frame(const std::string& prefix) {
  for (const auto& f : frames()) {
    if (f.file.rfind(prefix, 0) == 0) return f;
  }
  throw std::runtime_error("no capture frame " + prefix);
}

template <typename T>
const T& as(const std::string& prefix) {
  return std::get<T>(frame(prefix).message);
}

std::vector<const Frame*> of(const std::string& conn, const std::string& name) {
  std::vector<const Frame*> out;
  for (const auto& f : frames()) {
    if (f.conn == conn && f.name == name) out.push_back(&f);
  }
  return out;
}

using test::change_of;
using test::prop_of;

std::string text(const Bytes& b) {
  return std::string(b.begin(), b.end());
}

// ---- every frame
// -----------------------------------------------------------------------------------------------

TEST(Captures, EveryFrameDecodesAndReencodes) {
  RCRS_REQUIRE_CAPTURES();
  ASSERT_EQ(frames().size(), 67u);
  std::size_t byte_exact = 0;
  for (const auto& f : frames()) {
    SCOPED_TRACE(f.file);
    ASSERT_GE(f.bytes.size(), 4u);
    EXPECT_EQ(static_cast<std::size_t>(read_be32(f.bytes.data())) + 4, f.bytes.size());
    auto r = decode_frame(f.bytes);
    ASSERT_TRUE(r.ok()) << r.error().what;
    EXPECT_EQ(message_name(*r), f.name);
    if (f.step >= 0) {
      EXPECT_EQ(time_of(*r), f.step);
    }
    const Bytes again = encode_frame(*r);
    auto r2 = decode_frame(again);
    ASSERT_TRUE(r2.ok()) << r2.error().what;
    EXPECT_EQ(*r2, *r);
    // Byte-exact with the Java bytes, except where Java's order is not ours to reproduce: the AgentConfig map
    // of KAConnectOK (a Java hash map; we write keys sorted) and the Python-encoded AKConnect (064).
    const bool java_order = f.name != "KAConnectOK" && f.file.rfind("064", 0) != 0;
    if (java_order) {
      EXPECT_EQ(test::to_hex(again), test::to_hex(f.bytes));
    }
    byte_exact += again == f.bytes;
  }
  EXPECT_EQ(byte_exact, 67u - 3u);  // the 2 KAConnectOK and 064 differ only in entry order
}

TEST(Captures, IndexAgreesWithTheFiles) {
  RCRS_REQUIRE_CAPTURES();
  std::ifstream in(test::capture_dir() / "index.tsv");
  std::string line;
  std::getline(in, line);  // header
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::size_t p = 0;
    for (std::size_t q; (q = line.find('\t', p)) != std::string::npos; p = q + 1)
      cols.push_back(line.substr(p, q - p));
    cols.push_back(line.substr(p));
    ASSERT_GE(cols.size(), 9u) << line;
    const Frame& f = frame(cols[0]);
    SCOPED_TRACE(f.file);
    EXPECT_EQ(message_urn(f.message), std::stoi(cols[6]));
    EXPECT_EQ(message_name(f.message), cols[7]);
    EXPECT_EQ(f.bytes.size(), std::stoul(cols[8]));
    ++rows;
  }
  EXPECT_EQ(rows, frames().size());
}

// ---- handshake
// -------------------------------------------------------------------------------------------------

TEST(CapturesFacts, Handshake) {
  RCRS_REQUIRE_CAPTURES();
  const auto& c = as<AKConnect>("001");
  EXPECT_EQ(frame("001").bytes.size(), 71u);
  EXPECT_EQ(c.request_id, 1);
  EXPECT_EQ(c.version, 2);
  EXPECT_EQ(c.name, "sample.SampleFireBrigade");
  EXPECT_EQ(c.requested_entity_types, (std::vector<std::int32_t>{4364}));

  const auto& ok = as<KAConnectOK>("002");
  EXPECT_EQ(frame("002").bytes.size(), 17805u);
  EXPECT_EQ(ok.request_id, 1);
  EXPECT_EQ(ok.agent_id, kFb);
  EXPECT_EQ(ok.entities.size(), 103u);
  std::map<std::int32_t, int> per_type;
  for (const auto& e : ok.entities) ++per_type[e.urn()];
  EXPECT_EQ(per_type, (std::map<std::int32_t, int>{{entity::kRoad, 58},
                                                   {entity::kBuilding, 36},
                                                   {entity::kFireBrigade, 8},
                                                   {entity::kFireStation, 1}}));
  EntityTable table;
  for (const auto& e : ok.entities) table.insert(e);
  EXPECT_EQ(table.ids_of_type(entity::kFireStation), (std::vector<EntityId>{248}));

  EXPECT_EQ(ok.config.size(), 35u);
  EXPECT_FALSE(ok.config.contains("kernel.timesteps"));
  const std::map<std::string, int> values = {{"fire.tank.maximum", 15000},
                                             {"fire.extinguish.max-sum", 3000},
                                             {"fire.extinguish.max-distance", 50000},
                                             {"kernel.agents.ignoreuntil", 3},
                                             {"kernel.agents.think-time", 1000},
                                             {"scenario.agents.fb", 8},
                                             {"scenario.agents.fs", 1},
                                             {"perception.los.max-distance", 30000},
                                             {"comms.channels.count", 4},
                                             {"comms.channels.max.platoon", 1},
                                             {"comms.channels.max.centre", 2}};
  for (const auto& [k, v] : values) EXPECT_EQ(ok.config.require_int(k), v) << k;

  // Own entity: 11 properties, all defined.
  const Entity* me = table.find(kFb);
  ASSERT_NE(me, nullptr);
  EXPECT_EQ(me->properties().size(), 11u);
  for (const auto& p : me->properties()) EXPECT_TRUE(p.defined()) << property_name(p.urn);
  EXPECT_EQ(me->position(), 279);
  EXPECT_EQ(table.find(279)->urn(), entity::kRoad);
  EXPECT_EQ(me->x(), 110000);
  EXPECT_EQ(me->y(), 21053);
  EXPECT_EQ(me->water(), 15000);
  EXPECT_EQ(me->get_int(prop::kHp), 10000);
  EXPECT_EQ(me->get_int(prop::kStamina), 10000);
  EXPECT_EQ(me->get_int(prop::kDirection), 0);
  EXPECT_EQ(me->get_int(prop::kDamage), 0);
  EXPECT_EQ(me->get_int(prop::kBuriedness), 0);
  EXPECT_EQ(me->get_int(prop::kTravelDistance), 0);
  ASSERT_NE(me->get_int_list(prop::kPositionHistory), nullptr);
  EXPECT_TRUE(me->get_int_list(prop::kPositionHistory)->empty());

  // The other 7 brigades: X, Y, POSITION, WATER_QUANTITY only.
  const std::vector<EntityId> others = {210552869,  410064826,  482151809, 1548259968,
                                        1557027963, 1962675462, 2100749274};
  std::vector<EntityId> fbs = table.ids_of_type(entity::kFireBrigade);
  fbs.erase(std::remove(fbs.begin(), fbs.end(), kFb), fbs.end());
  EXPECT_EQ(fbs, others);
  for (EntityId id : others) {
    std::set<std::int32_t> props;
    for (const auto& p : table.find(id)->properties()) props.insert(p.urn);
    EXPECT_EQ(props, (std::set<std::int32_t>{prop::kX, prop::kY, prop::kPosition, prop::kWaterQuantity}))
        << id;
  }
  // Areas carry edges; neighbours are areas of the map.
  for (EntityId id : table.ids_of_type(entity::kRoad)) {
    EXPECT_FALSE(table.find(id)->edges().empty()) << id;
    for (EntityId n : table.find(id)->neighbours()) EXPECT_NE(table.find(n), nullptr) << id << " → " << n;
  }

  const auto& ack = as<AKAcknowledge>("003");
  EXPECT_EQ(frame("003").bytes.size(), 29u);
  EXPECT_EQ(ack.request_id, 1);
  EXPECT_EQ(ack.agent_id, kFb);
}

// ---- senses
// ----------------------------------------------------------------------------------------------------

TEST(CapturesFacts, SensesOfTheFireBrigade) {
  RCRS_REQUIRE_CAPTURES();
  const auto senses = of("fb", "KASense");
  ASSERT_EQ(senses.size(), 12u);
  for (int t = 1; t <= 12; ++t) {
    const auto& s = std::get<KASense>(senses[static_cast<std::size_t>(t - 1)]->message);
    EXPECT_EQ(s.time, t);
    EXPECT_EQ(s.agent_id, kFb);
    EXPECT_TRUE(s.updates.deletes.empty());
  }
  EXPECT_EQ(frames()[33].file, "034-fb-k2a-Shutdown.bin");
  EXPECT_EQ(frames()[33].bytes, test::hex("00 00 00 03 08 97 02"));
  EXPECT_TRUE(std::holds_alternative<Shutdown>(frames()[33].message));

  const auto& s1 = as<KASense>("004");
  EXPECT_EQ(s1.updates.changes.size(), 13u);
  EXPECT_TRUE(s1.hearing.empty());
  int roads = 0, buildings = 0, self = 0;
  for (const auto& c : s1.updates.changes) {
    if (c.urn == entity::kRoad) {
      ++roads;
      ASSERT_NE(prop_of(c, prop::kBlockades), nullptr) << c.id;
      EXPECT_FALSE(prop_of(c, prop::kBlockades)->defined()) << c.id;
    } else if (c.urn == entity::kBuilding) {
      ++buildings;
      ASSERT_NE(prop_of(c, prop::kTemperature), nullptr) << c.id;
      EXPECT_FALSE(prop_of(c, prop::kTemperature)->defined()) << c.id;
    }
    self += c.id == kFb;
  }
  EXPECT_EQ(roads, 6);
  EXPECT_EQ(buildings, 6);
  EXPECT_EQ(self, 1);
}

TEST(CapturesFacts, WhenFireFirstShows) {
  RCRS_REQUIRE_CAPTURES();
  auto burning_at = [](const KASense& s) {
    std::set<EntityId> ids;
    for (const auto& c : s.updates.changes) {
      if (const Property* p = prop_of(c, prop::kFieryness);
          p && p->defined() && std::get<std::int32_t>(p->value) > 0) {
        ids.insert(c.id);
      }
    }
    return ids;
  };
  EXPECT_TRUE(burning_at(as<KASense>("004")).empty());
  const auto& s2 = as<KASense>("006");
  EXPECT_EQ(s2.time, 2);
  EXPECT_EQ(burning_at(s2), (std::set<EntityId>{255, 956, 957, 958}));
  for (EntityId id : {255, 956, 957, 958}) {
    EXPECT_EQ(std::get<std::int32_t>(prop_of(*change_of(s2, id), prop::kFieryness)->value), 1) << id;
  }
  EXPECT_EQ(s2.updates.changes.size(), 25u);
  EXPECT_EQ(std::count_if(s2.updates.changes.begin(), s2.updates.changes.end(),
                          [](const EntityChange& c) { return c.urn == entity::kBlockade; }),
            12);
  const auto& s4 = as<KASense>("013");
  EXPECT_EQ(s4.time, 4);
  EXPECT_EQ(std::get<std::int32_t>(prop_of(*change_of(s4, 956), prop::kFieryness)->value), 5);
}

TEST(CapturesFacts, FireFighting) {
  RCRS_REQUIRE_CAPTURES();
  const auto& e = as<AKExtinguish>("007");
  EXPECT_EQ(frame("007").bytes.size(), 49u);
  EXPECT_EQ(e.agent_id, kFb);
  EXPECT_EQ(e.time, 2);
  EXPECT_EQ(e.target, 956);
  EXPECT_EQ(e.water, 3000);
  const auto& sp = as<AKSpeak>("008");
  EXPECT_EQ(sp.channel, 1);
  EXPECT_EQ(text(sp.message), "Extinguishing 956");
  EXPECT_EQ(as<AKExtinguish>("011").time, 3);
  EXPECT_EQ(as<AKExtinguish>("011").target, 956);

  std::vector<std::pair<int, EntityId>> all;
  for (const Frame* f : of("fb", "AKExtinguish")) {
    const auto& x = std::get<AKExtinguish>(f->message);
    EXPECT_EQ(x.water, 3000);
    all.emplace_back(x.time, x.target);
  }
  EXPECT_EQ(all, (std::vector<std::pair<int, EntityId>>{{2, 956}, {3, 956}, {4, 957}, {5, 958}, {6, 255}}));

  // The tank, through the entity table as an agent would see it.
  EntityTable table;
  for (const auto& ent : as<KAConnectOK>("002").entities) table.insert(ent);
  std::vector<int> water;
  for (const Frame* f : of("fb", "KASense")) {
    table.apply(std::get<KASense>(f->message).updates);
    water.push_back(table.find(kFb)->water().value_or(-1));
  }
  water.resize(7);
  EXPECT_EQ(water, (std::vector<int>{15000, 15000, 15000, 12000, 9000, 6000, 3000}));

  const auto& sub = as<AKSubscribe>("010");
  EXPECT_EQ(sub.time, 3);
  EXPECT_EQ(sub.channels, (std::vector<std::int32_t>{1}));
  const auto& fs_sub = as<AKSubscribe>("043");
  EXPECT_EQ(fs_sub.time, 3);
  EXPECT_EQ(fs_sub.channels, (std::vector<std::int32_t>{1, 2}));
}

TEST(CapturesFacts, Hearing) {
  RCRS_REQUIRE_CAPTURES();
  const auto& s4 = as<KASense>("013");
  ASSERT_EQ(s4.hearing.size(), 2u);
  std::map<EntityId, std::string> heard;
  for (const auto& h : s4.hearing) {
    EXPECT_EQ(h.time, 3);
    EXPECT_EQ(h.channel, 1);
    heard[h.agent_id] = text(h.message);
  }
  EXPECT_EQ(heard,
            (std::map<EntityId, std::string>{{482151809, "Extinguishing 955"}, {kFb, "Extinguishing 956"}}));

  std::vector<int> fb_steps;
  for (const Frame* f : of("fb", "KASense")) {
    const auto& s = std::get<KASense>(f->message);
    if (!s.hearing.empty()) fb_steps.push_back(s.time);
  }
  EXPECT_EQ(fb_steps, (std::vector<int>{4, 5, 6, 7}));
  std::vector<std::size_t> fs_counts;
  for (const Frame* f : of("fs", "KASense"))
    fs_counts.push_back(std::get<KASense>(f->message).hearing.size());
  EXPECT_EQ(fs_counts, (std::vector<std::size_t>{0, 0, 0, 2, 3, 1, 1, 0, 0, 0, 0, 0}));
}

TEST(CapturesFacts, Movement) {
  RCRS_REQUIRE_CAPTURES();
  EntityTable table;
  for (const auto& ent : as<KAConnectOK>("002").entities) table.insert(ent);
  for (const Frame* f : of("fb", "KASense")) {
    const auto& s = std::get<KASense>(f->message);
    SCOPED_TRACE("t=" + std::to_string(s.time));
    const EntityChange* me = change_of(s, kFb);
    ASSERT_NE(me, nullptr);
    const Property* hist = prop_of(*me, prop::kPositionHistory);
    ASSERT_NE(hist, nullptr);
    EXPECT_EQ(hist->defined(), !(s.time >= 4 && s.time <= 7));
    table.apply(s.updates);
    if (s.time <= 7) {
      EXPECT_EQ(table.find(kFb)->position(), 279);
    } else {
      EXPECT_NE(table.find(kFb)->position(), 279);
    }
  }
  const auto& m1 = as<AKMove>("005");
  EXPECT_EQ(m1.time, 1);
  EXPECT_EQ(m1.path, (std::vector<EntityId>{279, 274, 976, 924, 952}));
  EXPECT_EQ(m1.destination_x, -1);
  EXPECT_EQ(m1.destination_y, -1);
  const auto& m12 = as<AKMove>("033");
  EXPECT_EQ(m12.time, 12);
  EXPECT_EQ(m12.path, (std::vector<EntityId>{976, 921, 949}));
  EXPECT_EQ(m12.destination_x, -1);
  EXPECT_EQ(m12.destination_y, -1);
}

TEST(CapturesFacts, FireStationAndErrors) {
  RCRS_REQUIRE_CAPTURES();
  const auto& c = as<AKConnect>("035");
  EXPECT_EQ(c.request_id, 9);
  EXPECT_EQ(c.name, "sample.SampleCentre");
  EXPECT_EQ(c.requested_entity_types, (std::vector<std::int32_t>{4360, 4361, 4362}));
  const auto& ok = as<KAConnectOK>("036");
  EXPECT_EQ(frame("036").bytes.size(), 17755u);
  EXPECT_EQ(ok.agent_id, 248);
  EXPECT_EQ(ok.entities.size(), 103u);
  EXPECT_EQ(ok.config.size(), 35u);
  EXPECT_EQ(as<KASense>("038").updates.changes.size(), 5u);
  const auto rests = of("fs", "AKRest");
  ASSERT_EQ(rests.size(), 12u);
  for (std::size_t i = 0; i < rests.size(); ++i) {
    EXPECT_EQ(rests[i]->bytes.size(), 26u);
    EXPECT_EQ(std::get<AKRest>(rests[i]->message),
              (AKRest{.agent_id = 248, .time = static_cast<int>(i) + 1}));
  }

  const auto& py = as<AKConnect>("064");
  EXPECT_EQ(py.request_id, 1);
  EXPECT_EQ(py.name, "extra-fb");
  EXPECT_EQ(py.requested_entity_types, (std::vector<std::int32_t>{4364}));
  EXPECT_EQ(as<KAConnectError>("065"), (KAConnectError{1, "No more agents"}));
  EXPECT_EQ(frame("065").bytes.size(), 39u);
  EXPECT_EQ(as<AKConnect>("066").requested_entity_types,
            (std::vector<std::int32_t>{4360, 4361, 4362, 4364, 4365, 4366}));
  EXPECT_EQ(as<KAConnectError>("067"), (KAConnectError{11, "No more agents"}));
}

TEST(Captures, VariantWithOtherComponentOrderDecodesEqual) {
  RCRS_REQUIRE_CAPTURES();
  const Bytes v =
      test::read_file(test::capture_dir() / "variants" / "064-err-py-a2k-AKConnect-other-order.bin");
  ASSERT_FALSE(v.empty());
  EXPECT_NE(v, frame("064").bytes);  // really another byte order
  auto r = decode_frame(v);
  ASSERT_TRUE(r.ok()) << r.error().what;
  EXPECT_EQ(*r, frame("064").message);
}

// ---- streams at any chunking
// ---------------------------------------------------------------------------------

// The frame bodies of a stream fed in pieces ending at `cuts`.
std::vector<Bytes> split_stream(const Bytes& s, const std::vector<std::size_t>& cuts) {
  FrameDecoder d;
  std::vector<Bytes> out;
  Bytes body;
  std::size_t from = 0;
  auto pull = [&] {
    while (d.next(body) == FrameDecoder::Status::kFrame) out.push_back(body);
    EXPECT_FALSE(d.failed()) << d.error();
  };
  for (std::size_t cut : cuts) {
    d.feed(std::span<const std::uint8_t>(s.data() + from, cut - from));
    pull();
    from = cut;
  }
  d.feed(std::span<const std::uint8_t>(s.data() + from, s.size() - from));
  pull();
  EXPECT_TRUE(d.idle());
  return out;
}

std::vector<Message> decode_all(const std::vector<Bytes>& bodies) {
  std::vector<Message> out;
  for (const auto& b : bodies) {
    auto r = decode_body(b);
    EXPECT_TRUE(r.ok()) << r.error().what;
    if (r.ok()) out.push_back(std::move(r).value());
  }
  return out;
}

TEST(Captures, StreamsDecodeAtEveryChunking) {
  RCRS_REQUIRE_CAPTURES();
  std::size_t streams = 0;
  for (const auto& e : fs::directory_iterator(test::capture_dir() / "streams")) {
    const std::string name = e.path().filename().string();  // fb-k2a.bin
    SCOPED_TRACE(name);
    const Bytes s = test::read_file(e.path());
    const std::string conn = name.substr(0, name.size() - 8);
    const bool to_agent = name.find("-k2a") != std::string::npos;
    std::vector<Message> expected;
    std::vector<Bytes> bodies;
    Bytes concat;
    for (const auto& f : frames()) {
      if (f.conn == conn && f.to_agent == to_agent) {
        expected.push_back(f.message);
        bodies.emplace_back(f.bytes.begin() + 4, f.bytes.end());
        concat.insert(concat.end(), f.bytes.begin(), f.bytes.end());
      }
    }
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(s, concat) << "the stream is the frames in order";
    // Whole, and in fixed chunks of several sizes, decoded to messages.
    EXPECT_EQ(decode_all(split_stream(s, {})), expected);
    for (std::size_t chunk : {1, 2, 3, 4, 5, 7, 13, 64, 1000, 4096}) {
      std::vector<std::size_t> cuts;
      for (std::size_t p = chunk; p < s.size(); p += chunk) cuts.push_back(p);
      EXPECT_EQ(decode_all(split_stream(s, cuts)), expected) << "chunk " << chunk;
    }
    // One cut at a byte boundary: the frame bodies come out identical. Every boundary of the first 4 KiB (all
    // of the short streams, the first frames of the long ones), every boundary within 6 bytes of a frame
    // boundary, and every 37th byte elsewhere (keeps the sanitizer run short).
    std::set<std::size_t> points;
    for (std::size_t p = 1; p < s.size(); p += (p < 4096 ? 1 : 37)) points.insert(p);
    std::size_t at = 0;
    for (const auto& b : bodies) {
      at += b.size() + 4;
      for (std::size_t q = at > 6 ? at - 6 : 1; q <= at + 6 && q < s.size(); ++q) points.insert(q);
    }
    for (std::size_t p : points) {
      const auto got = split_stream(s, {p});
      ASSERT_EQ(got, bodies) << "cut at " << p;
    }
    ++streams;
  }
  EXPECT_EQ(streams, 8u);
}

}  // namespace
}  // namespace rcrs
