// The real kernel's game log: the recorded test-map game read back, and every kind of damage named.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "rcrs_protocol/urn.h"
#include "replay/kernel_log_reader.h"
#include "replay_test_support.h"

namespace rcrs::replay {
namespace {

using test::Record;

// Fieryness of every building at step t, replayed from the deltas.
std::map<EntityId, int> fieryness_at(const Game& g, int t) {
  std::map<EntityId, int> f;
  for (const auto& b : g.initial_buildings) f[b.id] = b.fieryness;
  for (int s = 1; s <= t; ++s)
    for (const auto& b : g.frames[static_cast<std::size_t>(s - 1)].buildings) f[b.id] = b.fieryness;
  return f;
}

TEST(KernelLogReader, ReadsTheRecordedGame) {
  const Game g = read_kernel_log(test::fixture_log());
  EXPECT_EQ(g.kind, "rcrs-server kernel log");
  ASSERT_EQ(g.frames.size(), 60u);
  for (int t = 1; t <= 60; ++t) EXPECT_EQ(g.frames[static_cast<std::size_t>(t - 1)].time, t);
  // The test map: 37 buildings (2 refuges, one turned into the fire station) and 58 roads (one hydrant).
  const auto count = [&](auto pred) { return std::count_if(g.areas.begin(), g.areas.end(), pred); };
  EXPECT_EQ(count([](const Area& a) { return urn::is_building_type(a.urn); }), 37);
  EXPECT_EQ(count([](const Area& a) { return a.urn == urn::entity::kRoad || a.urn == urn::entity::kHydrant; }), 58);
  EXPECT_EQ(count([](const Area& a) { return a.urn == urn::entity::kRefuge; }), 2);
  EXPECT_EQ(count([](const Area& a) { return a.urn == urn::entity::kFireStation; }), 1);
  EXPECT_EQ(count([](const Area& a) { return a.urn == urn::entity::kHydrant; }), 1);
  for (const Area& a : g.areas) EXPECT_GE(a.apexes.size(), 6u) << "area " << a.id << " has no polygon";
  // Four brigades with full tanks at frame 0.
  int brigades = 0;
  for (const auto& h : g.initial_humans)
    if (h.urn == urn::entity::kFireBrigade) {
      ++brigades;
      EXPECT_GT(h.water, 0);
    }
  EXPECT_EQ(brigades, 4);
  // The scenario's seven fires burn early on; nothing burns at frame 0.
  for (const auto& [id, f] : fieryness_at(g, 0)) EXPECT_EQ(f, 0) << id;
  const auto f5 = fieryness_at(g, 5);
  for (EntityId id : {956, 940, 250, 944, 936, 905, 247}) EXPECT_GE(f5.at(id), 1) << "building " << id;
  // Brigades moved and sent extinguish commands at some point, aimed at buildings.
  std::set<EntityId> extinguished;
  bool moved = false;
  for (const Frame& f : g.frames) {
    for (const Action& a : f.actions)
      if (a.kind == "extinguish") extinguished.insert(a.target);
    for (const auto& h : f.humans) moved |= h.urn == urn::entity::kFireBrigade;
  }
  EXPECT_TRUE(moved);
  EXPECT_FALSE(extinguished.empty());
  const std::set<EntityId> buildings = [&] {
    std::set<EntityId> s;
    for (const Area& a : g.areas)
      if (urn::is_building_type(a.urn)) s.insert(a.id);
    return s;
  }();
  for (EntityId b : extinguished) EXPECT_TRUE(buildings.count(b)) << b;
}

TEST(KernelLogReader, FramesHoldOnlyChanges) {
  const Game g = read_kernel_log(test::fixture_log());
  auto prev = fieryness_at(g, 0);
  std::map<EntityId, int> temp;
  for (const auto& b : g.initial_buildings) temp[b.id] = b.temperature;
  for (const Frame& f : g.frames) {
    for (const auto& b : f.buildings) {
      EXPECT_TRUE(prev[b.id] != b.fieryness || temp[b.id] != b.temperature)
          << "step " << f.time << " repeats building " << b.id;
      prev[b.id] = b.fieryness;
      temp[b.id] = b.temperature;
    }
  }
}

TEST(KernelLogReader, ScoresFromTheKernelsFile) {
  Game g = read_kernel_log(test::fixture_log());
  read_scores_tsv(test::fixture_dir() / "scores.tsv", g);
  ASSERT_TRUE(g.frames.back().score);
  EXPECT_GT(*g.frames.back().score, 0.0);
  EXPECT_LT(*g.frames.back().score, 1.0);
  // The kernel's own score and the formula over the replayed truth agree (the same function).
  Game computed = g;
  compute_building_damage_scores(computed);
  for (std::size_t i = 0; i < g.frames.size(); ++i)
    EXPECT_NEAR(*computed.frames[i].score, *g.frames[i].score, 1e-9) << "step " << i + 1;
}

TEST(KernelLogReader, MissingFileIsNamed) {
  try {
    read_kernel_log("/nonexistent/rescue.log.7z");
    FAIL() << "no error";
  } catch (const ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rescue.log.7z"), std::string::npos) << e.what();
  }
}

/// The fixture log repacked into `dir` without the record `name`.
std::filesystem::path without_record(const std::filesystem::path& dir, const std::string& name) {
  return test::repacked(dir, [&](Record r) -> std::optional<Record> {
    if (r.name == name) return std::nullopt;
    return r;
  });
}

void expect_error(const std::filesystem::path& file, const std::vector<std::string>& parts) {
  try {
    read_kernel_log(file);
    FAIL() << "no error for " << file;
  } catch (const ReplayError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

TEST(KernelLogReader, TruncatedArchiveNamesTheFile) {
  const auto dir = test::scratch("cut");
  const std::string bytes = test::slurp(test::fixture_log());
  for (std::size_t keep : {bytes.size() / 2, bytes.size() - 100, std::size_t{10}, std::size_t{0}}) {
    const auto file = dir / ("cut-" + std::to_string(keep) + ".7z");
    std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(keep));
    expect_error(file, {"7z"});
  }
}

TEST(KernelLogReader, CorruptRecordIsNamed) {
  const auto file = test::repacked(test::scratch("corrupt"), [](Record r) -> std::optional<Record> {
    if (r.name == "10/UPDATES") r.data = "\x32\xff\xff\xff\x0f garbage";
    return r;
  });
  expect_error(file, {"record '10/UPDATES'", "not a valid LogProto"});
}

TEST(KernelLogReader, CutRecordIsNamed) {
  const auto file = test::repacked(test::scratch("cutrec"), [](Record r) -> std::optional<Record> {
    if (r.name == "INITIAL_CONDITIONS") r.data.resize(r.data.size() / 3);
    return r;
  });
  expect_error(file, {"record 'INITIAL_CONDITIONS'"});
}

TEST(KernelLogReader, RecordOfTheWrongKindIsNamed) {
  std::string end;
  for (const Record& r : test::read_records(test::fixture_log()))
    if (r.name == "END_OF_LOG") end = r.data;
  const auto file = test::repacked(test::scratch("kind"), [&](Record r) -> std::optional<Record> {
    if (r.name == "3/UPDATES") r.data = end;
    return r;
  });
  expect_error(file, {"record '3/UPDATES'", "not an updates record"});
}

TEST(KernelLogReader, MissingStepIsNamed) {
  const auto file = without_record(test::scratch("gap"), "7/UPDATES");
  expect_error(file, {"'7/UPDATES' missing"});
}

TEST(KernelLogReader, NoEndRecordIsAnError) {
  const auto file = without_record(test::scratch("noend"), "END_OF_LOG");
  expect_error(file, {"END_OF_LOG"});
}

TEST(KernelLogReader, NoInitialConditionsIsAnError) {
  const auto file = without_record(test::scratch("noinit"), "INITIAL_CONDITIONS");
  expect_error(file, {"INITIAL_CONDITIONS"});
}

TEST(KernelLogReader, ScoresFileErrorsNameTheLine) {
  const auto dir = test::scratch("scores");
  std::ofstream(dir / "scores.tsv") << "1\t0.9\n2\tpotato\n";
  Game g = read_kernel_log(test::fixture_log());
  try {
    read_scores_tsv(dir / "scores.tsv", g);
    FAIL() << "no error";
  } catch (const ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rcrs::replay

namespace rcrs::replay {
namespace {

TEST(KernelLogReader, ReadsBlockades) {
  const Game g = read_kernel_log(std::filesystem::path(RCRS_REPLAY_DATA) / "test-map-blockades" / "rescue.log.7z");
  ASSERT_EQ(g.frames.size(), 20u);
  EXPECT_TRUE(g.initial_blockades.empty());
  // The collapse simulator blocks the roads at step 1; every blockade lies on a road and has a polygon.
  ASSERT_EQ(g.frames[0].blockades.size(), 89u);
  std::set<EntityId> roads;
  for (const Area& a : g.areas)
    if (a.urn == urn::entity::kRoad || a.urn == urn::entity::kHydrant) roads.insert(a.id);
  for (const Blockade& b : g.frames[0].blockades) {
    EXPECT_TRUE(roads.count(b.position)) << "blockade " << b.id << " on " << b.position;
    EXPECT_GE(b.apexes.size(), 6u) << "blockade " << b.id;
    EXPECT_GT(b.repair_cost, 0) << "blockade " << b.id;
  }
}

}  // namespace
}  // namespace rcrs::replay
