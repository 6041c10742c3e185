// The mini kernel's record: a hand-written record on the project's own map, and its defects named by line.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>

#include "replay/decisions_reader.h"
#include "replay/mini_record_reader.h"
#include "replay_test_support.h"

namespace rcrs::replay {
namespace {

const std::filesystem::path kSmallMap = std::filesystem::path(RCRS_SOURCE_DIR) / "maps" / "small";

// A first building and road id of maps/small, read from the map itself.
std::pair<EntityId, EntityId> first_building_and_road() {
  // The probe lives in the calling test's own scratch folder: tests of this file run in parallel.
  Game g = read_mini_record(
      [] {
        const auto file = test::scratch("probe") / "probe.jsonl";
        std::ofstream(file)
            << R"({"format":"rcrs-mini-kernel-record","version":1,"map":"","steps":0,"types":[],"buildings":[],"humans":[]})"
            << "\n"
            << R"({"end":true,"steps":0})"
            << "\n";
        return file;
      }(),
      kSmallMap);
  EntityId b = 0, r = 0;
  for (const Area& a : g.areas) {
    if (b == 0 && a.urn == 4356) b = a.id;
    if (r == 0 && a.urn == 4354) r = a.id;
  }
  return {b, r};
}

std::filesystem::path write(const std::filesystem::path& dir, const std::vector<std::string>& lines) {
  const auto file = dir / "record.jsonl";
  std::ofstream out(file);
  for (const auto& l : lines) out << l << '\n';
  return file;
}

std::string header(EntityId b, EntityId road) {
  return fmt::format(
      R"({{"format":"rcrs-mini-kernel-record","version":1,"map":"{}","steps":2,"types":[[{},4358]],)"
      R"("buildings":[[{},0,20]],"humans":[[9001,4364,{},1000,2000,15000,10000]]}})",
      kSmallMap.string(), road, b, road);
}

TEST(MiniRecordReader, ReadsARecord) {
  const auto [b, road] = first_building_and_road();
  ASSERT_NE(b, 0);
  const auto file = write(test::scratch("ok"),
                          {header(b, road),
                           fmt::format(R"({{"t":1,"score":0.99,"buildings":[[{},1,150]],"humans":[],"actions":[]}})", b),
                           fmt::format(R"({{"t":2,"score":0.98,"buildings":[[{},2,400]],"humans":[[9001,4364,{},1500,2000,14000,10000]],"actions":[[9001,"extinguish",{},1000]]}})", b, road, b),
                           R"({"end":true,"steps":2})"});
  const Game g = read_mini_record(file);  // the header's map
  EXPECT_EQ(g.kind, "mini kernel record");
  ASSERT_EQ(g.frames.size(), 2u);
  EXPECT_EQ(g.frames[1].buildings.at(0).fieryness, 2);
  EXPECT_EQ(g.frames[1].humans.at(0).water, 14000);
  ASSERT_EQ(g.frames[1].actions.size(), 1u);
  EXPECT_EQ(g.frames[1].actions[0].target, b);
  EXPECT_DOUBLE_EQ(*g.frames[0].score, 0.99);
  const auto hydrant = std::find_if(g.areas.begin(), g.areas.end(), [&](const Area& a) { return a.id == road; });
  ASSERT_NE(hydrant, g.areas.end());
  EXPECT_EQ(hydrant->urn, 4358);
}

void expect_error(const std::filesystem::path& file, const std::string& part) {
  try {
    read_mini_record(file);
    FAIL() << "no error";
  } catch (const ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(MiniRecordReader, TruncatedRecordIsAnError) {
  const auto [b, road] = first_building_and_road();
  const auto dir = test::scratch("cut");
  expect_error(write(dir, {header(b, road), R"({"t":1,"score":0.99,"buildings":[],"humans":[],"actions":[]})"}),
               "no end line");
  expect_error(write(dir, {header(b, road), R"({"t":1,"score":0.99,"buildings":[],"hum)"}), "line 2");
}

TEST(MiniRecordReader, DefectsNameTheLine) {
  const auto [b, road] = first_building_and_road();
  const auto dir = test::scratch("bad");
  expect_error(write(dir, {header(b, road), R"({"t":2,"score":0.9,"buildings":[],"humans":[],"actions":[]})"}),
               "line 2: step 2 after step 0");
  expect_error(write(dir, {header(b, road), R"({"t":1,"score":"x","buildings":[],"humans":[],"actions":[]})"}),
               "line 2: 'score'");
  expect_error(write(dir, {header(b, road), R"({"t":1,"score":1,"buildings":[[1,2]],"humans":[],"actions":[]})"}),
               "line 2: 'buildings' entry");
  expect_error(write(dir, {R"({"format":"something else"})"}), "line 1: not a mini kernel record");
  expect_error(write(dir, {fmt::format(R"({{"format":"rcrs-mini-kernel-record","version":1,"map":"{}","steps":0,"types":[[424242,4357]],"buildings":[],"humans":[]}})", kSmallMap.string())}),
               "area 424242 is not in the map");
}

TEST(DecisionsReader, ReadsTheAgentsFields) {
  const auto dir = test::scratch("dec");
  std::ofstream(dir / "d.jsonl")
      << R"({"cycle":3,"agent":7,"role":"brigade","mode":"assigned","action":"move","target":0,"why":"to target","targets":{"7":[956,940]},"believed_fires":[250,956],"water":15000,"position":256})"
      << "\n"
      << R"({"cycle":3,"agent":254,"role":"station","targets":{"7":[956],"8":[]}})" << "\n";
  Game g;
  read_decisions(dir / "d.jsonl", g);
  ASSERT_EQ(g.decisions.size(), 2u);
  EXPECT_EQ(g.decisions[0].targets.at(7), (std::vector<EntityId>{956, 940}));
  EXPECT_EQ(*g.decisions[0].believed_fires, (std::vector<EntityId>{250, 956}));
  EXPECT_EQ(*g.decisions[0].water, 15000);
  EXPECT_FALSE(g.decisions[1].believed_fires.has_value());
  EXPECT_TRUE(g.decisions[1].targets.at(8).empty());
}

TEST(DecisionsReader, BadLinesAreNamed) {
  const auto dir = test::scratch("decbad");
  const auto file = dir / "d.jsonl";
  for (const auto& [line, part] : std::vector<std::pair<std::string, std::string>>{
           {R"({"cycle":3,"agent":7,"targ)", "line 2: not JSON"},
           {R"({"agent":7})", "line 2: 'cycle' missing"},
           {R"({"cycle":3,"agent":7,"targets":{"x":[1]}})", "line 2: 'targets' key 'x'"},
           {R"({"cycle":3,"agent":7,"believed_fires":[1,"a"]})", "line 2: 'believed_fires'"}}) {
    std::ofstream(file) << R"({"cycle":2,"agent":7})" << "\n" << line << "\n";
    Game g;
    try {
      read_decisions(file, g);
      FAIL() << "no error for " << line;
    } catch (const ReplayError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string() + ": " + part), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace rcrs::replay
