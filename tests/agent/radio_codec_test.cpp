#include "agent/radio_codec.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

EntityTable table_of(const std::vector<Entity>& es) {
  EntityTable t;
  for (const auto& e : es) t.insert(e);
  return t;
}

TEST(RadioCodec, ReportRoundTrip) {
  const RadioCodec c(table_of(testing::chain_world(3)));
  ReportMessage r{17, 4, 12300, {{103, 2, 0}, {105, 1, 3}, {106, 5, 20}}};
  const Bytes b = c.encode(r, 200);
  ASSERT_FALSE(b.empty());
  EXPECT_LE(b.size(), 20u);  // compact: indices, not ids
  const auto d = c.decode(b);
  ASSERT_TRUE(d.has_value());
  const auto& got = std::get<ReportMessage>(*d);
  EXPECT_EQ(got.time, 17);
  EXPECT_EQ(got.position, 4);
  EXPECT_EQ(got.water, 12300);
  ASSERT_EQ(got.fires.size(), 3u);
  EXPECT_EQ(got.fires[0], (FireReportEntry{103, 2, 0}));
  EXPECT_EQ(got.fires[2].age, RadioCodec::kMaxAge);  // saturated
}

TEST(RadioCodec, AssignmentRoundTrip) {
  const RadioCodec c(table_of(testing::chain_world(3)));
  AssignmentMessage a{40, {{301, 103}, {302, 0}, {303, 106}}};
  const Bytes b = c.encode(a, 100);
  const auto d = c.decode(b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(std::get<AssignmentMessage>(*d), a);
}

TEST(RadioCodec, FitsTheBudgetByDroppingTrailingEntries) {
  const RadioCodec c(table_of(testing::chain_world(3)));
  ReportMessage r{5, 1, 15000, {}};
  for (EntityId b = 101; b <= 106; ++b) r.fires.push_back({b, 1, 0});
  for (std::size_t budget = 0; budget < 30; ++budget) {
    const Bytes b = c.encode(r, budget);
    EXPECT_LE(b.size(), budget);
    if (b.empty()) continue;
    const auto d = c.decode(b);
    ASSERT_TRUE(d.has_value()) << budget;
    const auto& got = std::get<ReportMessage>(*d);
    for (std::size_t i = 0; i < got.fires.size(); ++i) EXPECT_EQ(got.fires[i], r.fires[i]);
  }
  EXPECT_EQ(std::get<ReportMessage>(*c.decode(c.encode(r, 1000))).fires.size(), 6u);
}

TEST(RadioCodec, EmptyUnknownVersionAndWrongMapAreIgnored) {
  const EntityTable world = table_of(testing::chain_world(3));
  const RadioCodec c(world);
  EXPECT_FALSE(c.decode({}).has_value());
  Bytes b = c.encode(AssignmentMessage{3, {{301, 101}}}, 100);
  ASSERT_TRUE(c.decode(b).has_value());
  Bytes v = b;
  v[0] = static_cast<std::uint8_t>((7 << 4) | (v[0] & 0x0F));  // version 7
  v.back() = crc8(std::span<const std::uint8_t>(v).first(v.size() - 1));
  EXPECT_FALSE(c.decode(v).has_value());
  const RadioCodec other(table_of(testing::chain_world(4)));  // another team list → another fingerprint
  ASSERT_NE(other.fingerprint(), c.fingerprint());
  EXPECT_FALSE(other.decode(b).has_value());
}

TEST(RadioCodec, EverySingleBitFlipIsRejected) {
  const RadioCodec c(table_of(testing::chain_world(3)));
  const Bytes b = c.encode(ReportMessage{9, 2, 9000, {{101, 1, 0}, {104, 3, 2}}}, 100);
  for (std::size_t i = 0; i < b.size() * 8; ++i) {
    Bytes f = b;
    f[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
    EXPECT_FALSE(c.decode(f).has_value()) << "bit " << i;
  }
  for (std::size_t n = 0; n < b.size(); ++n) {
    EXPECT_FALSE(c.decode(std::span<const std::uint8_t>(b).first(n)).has_value()) << "truncated to " << n;
  }
}

TEST(RadioCodec, RandomBytesNeverCrashAndDecodedOnesAreInRange) {
  const RadioCodec c(table_of(testing::chain_world(3)));
  const unsigned seed = 20240611;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  int accepted = 0;
  for (int i = 0; i < 50000; ++i) {
    Bytes b(rng() % 40);
    for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    if (!b.empty() && (rng() % 2) == 0)
      b[0] = static_cast<std::uint8_t>(0x10 | (rng() % 3));  // plausible header
    if (b.size() > 1 && (rng() % 2) == 0) b[1] = c.fingerprint();
    const auto d = c.decode(b);
    if (!d) continue;
    ++accepted;
    if (const auto* r = std::get_if<ReportMessage>(&*d)) {
      for (const auto& f : r->fires) {
        EXPECT_GE(f.building, 101);
        EXPECT_LE(f.fieryness, 8);
      }
    }
  }
  EXPECT_LT(accepted, 50000 / 100);  // CRC-8 + structure: random bytes are almost never accepted
}

TEST(RadioCodec, ReportsCarryTemperatureAndTheImmobileFlag) {
  const RadioCodec codec(table_of(testing::chain_world(3)));
  ReportMessage r{7, 2, 9000, {{103, 1, 0, 240}, {104, 2, 3, -1}}, true};
  const auto got = codec.decode(codec.encode(r, 100));
  ASSERT_TRUE(got.has_value());
  const auto& m = std::get<ReportMessage>(*got);
  EXPECT_TRUE(m.immobile);
  ASSERT_EQ(m.fires.size(), 2u);
  EXPECT_EQ(m.fires[0].temperature, 240);
  EXPECT_EQ(m.fires[1].temperature, -1);
  r.immobile = false;
  EXPECT_FALSE(std::get<ReportMessage>(*codec.decode(codec.encode(r, 100))).immobile);
}

TEST(RadioCodec, ReportsCarryTheOutOfPlayFlagBesideTheOthers) {
  const RadioCodec codec(table_of(testing::chain_world(3)));
  for (const bool immobile : {false, true}) {
    for (const bool out : {false, true}) {
      for (const EntityId sprayed : {0, 105}) {
        ReportMessage r{7, 2, 9000, {{103, 1, 0, 240}}, immobile, sprayed, sprayed != 0 ? 3000 : 0, out};
        const auto got = codec.decode(codec.encode(r, 100));
        ASSERT_TRUE(got.has_value());
        EXPECT_EQ(std::get<ReportMessage>(*got), r);
      }
    }
  }
}

TEST(RadioCodec, ReportsCarryTheSendersSprayOfTheCycle) {
  const RadioCodec codec(table_of(testing::chain_world(3)));
  ReportMessage r{7, 2, 9000, {{103, 1, 0, 240}}, false, 105, 3050};
  const Bytes b = codec.encode(r, 100);
  const auto got = codec.decode(b);
  ASSERT_TRUE(got.has_value());
  const auto& m = std::get<ReportMessage>(*got);
  EXPECT_EQ(m.sprayed, 105);
  EXPECT_EQ(m.sprayed_water, 3000);  // rounded down to 100
  ASSERT_EQ(m.fires.size(), 1u);
  EXPECT_EQ(m.fires[0], r.fires[0]);
  for (std::size_t i = 0; i < b.size() * 8; ++i) {  // the spray is under the CRC too
    Bytes f = b;
    f[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
    EXPECT_FALSE(codec.decode(f).has_value()) << "bit " << i;
  }
  // No spray, or a spray onto something that is not a building of the map: not sent, the rest still is.
  for (const EntityId target : {EntityId{0}, EntityId{3}, EntityId{999}}) {
    r.sprayed = target;
    const auto d = codec.decode(codec.encode(r, 100));
    ASSERT_TRUE(d.has_value()) << target;
    EXPECT_EQ(std::get<ReportMessage>(*d).sprayed, 0) << target;
    EXPECT_EQ(std::get<ReportMessage>(*d).sprayed_water, 0) << target;
  }
}

// The fire a brigade works on travels only when it says it (dsa_distributed): as index + 1 behind flag 8, 0
// for "none". A report that does not say it is byte for byte what it was before the flag. A target that is
// not a building of the map is not said; a target index past the map's buildings is garbage.
TEST(RadioCodec, ReportsSayTheFireTheSenderWorksOnOnlyWhenAsked) {
  const RadioCodec codec(table_of(testing::chain_world(3)));
  ReportMessage quiet{7, 2, 9000, {{103, 1, 0, 240}}, false, 105, 3000};
  const Bytes plain = codec.encode(quiet, 100);
  ASSERT_FALSE(plain.empty());
  EXPECT_EQ(plain[5] & 8, 0);  // header, fingerprint, time, area, water: then the flags
  const auto q = codec.decode(plain);
  ASSERT_TRUE(q.has_value());
  EXPECT_FALSE(std::get<ReportMessage>(*q).says_target);
  for (const EntityId target : {EntityId{104}, EntityId{0}}) {
    ReportMessage r = quiet;
    r.says_target = true;
    r.target = target;
    const Bytes b = codec.encode(r, 100);
    EXPECT_EQ(b.size(), plain.size() + 1) << target;
    EXPECT_NE(b[5] & 8, 0) << target;
    const auto got = codec.decode(b);
    ASSERT_TRUE(got.has_value()) << target;
    EXPECT_EQ(std::get<ReportMessage>(*got), r) << target;
  }
  ReportMessage foreign = quiet;
  foreign.says_target = true;
  foreign.target = 3;  // a road
  EXPECT_EQ(codec.encode(foreign, 100), plain);
  // Index 8 (+1) past the map's eight buildings (101-106, the refuge, the station): the decoder refuses it.
  ReportMessage r = quiet;
  r.says_target = true;
  r.target = 106;
  Bytes bad = codec.encode(r, 100);
  const std::size_t at = bad.size() - 1 - 1 - 3 - 1;  // before crc, the entry (3 bytes) and the count
  ASSERT_EQ(bad[at], 6);                              // 106 is the sixth building: index 5, said as 6
  bad[at] = 9;
  bad.back() = crc8(std::span<const std::uint8_t>(bad).first(bad.size() - 1));
  EXPECT_FALSE(codec.decode(bad).has_value());
}

}  // namespace
}  // namespace rcrs::agent
