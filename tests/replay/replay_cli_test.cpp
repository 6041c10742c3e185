// rcrs-replay as a program: a good game gives a page, bad input gives exit 2 naming the file and the record
// and no page; the mini kernel's --record is read back.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "replay_test_support.h"

namespace rcrs::replay {
namespace {

struct RunResult {
  int code = -1;
  std::string out, err;
};

RunResult run(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = test::slurp(out);
  r.err = test::slurp(err);
  return r;
}

const std::string kReplay = RCRS_REPLAY_EXE;

/// rcrs-replay on the fixture game with `options` (each with its leading space), writing `page`, run in `dir`.
RunResult replay_fixture(const std::string& options, const std::filesystem::path& page,
                         const std::filesystem::path& dir) {
  return run(kReplay + " --kernel-log " + test::fixture_log().string() + options + " --out " + page.string(),
             dir);
}

TEST(ReplayCli, WritesAPageOfTheRecordedGame) {
  const auto dir = test::scratch("ok");
  const auto page = dir / "game.html";
  const RunResult r =
      replay_fixture(" --decisions " + (test::fixture_dir() / "decisions.jsonl").string(), page, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(page.string()), std::string::npos) << "prints the page's path: " << r.out;
  const std::string html = test::slurp(page);
  EXPECT_NE(html.find("scores.tsv"), std::string::npos) << "the score comes from the kernel's file beside the log";
  EXPECT_NE(html.find("\"bf\":"), std::string::npos) << "the decisions' believed fires are in the page";
  EXPECT_FALSE(std::filesystem::exists(page.string() + ".tmp"));
}

TEST(ReplayCli, MalformedLogExitsTwoNamingFileAndRecordAndWritesNoPage) {
  const auto dir = test::scratch("bad");
  const auto log = test::repacked(dir, [](test::Record r) -> std::optional<test::Record> {
    if (r.name == "12/UPDATES") r.data = "\x0a\x05\x08";
    return r;
  });
  const auto page = dir / "game.html";
  const RunResult r = run(kReplay + " --kernel-log " + log.string() + " --out " + page.string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(log.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("12/UPDATES"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(page));
}

TEST(ReplayCli, TruncatedLogExitsTwo) {
  const auto dir = test::scratch("cut");
  const std::string bytes = test::slurp(test::fixture_log());
  const auto log = dir / "rescue.log.7z";
  std::ofstream(log, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 3 / 4));
  const RunResult r = run(kReplay + " --kernel-log " + log.string() + " --out " + (dir / "p.html").string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(log.string()), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "p.html"));
}

TEST(ReplayCli, TheGamesOwnMapIsAccepted) {
  const std::filesystem::path map = std::filesystem::path(RCRS_SHARED_DIR) / "rcrs-maps" / "test" / "map";
  if (!std::filesystem::exists(map / "map.gml")) GTEST_SKIP() << "needs the shared RCRS maps at " << map;
  const auto dir = test::scratch("ownmap");
  const RunResult r = replay_fixture(" --map " + map.string(), dir / "p.html", dir);
  EXPECT_EQ(r.code, 0) << "the project's GML reader and the kernel agree on the test map's areas: " << r.err;
}

TEST(ReplayCli, MapOfAnotherGameIsRefused) {
  const auto dir = test::scratch("map");
  const RunResult r =
      replay_fixture(std::string(" --map ") + RCRS_SOURCE_DIR + "/maps/small", dir / "p.html", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not the same map"), std::string::npos) << r.err;
}

TEST(ReplayCli, DecisionsOfAnotherGameAreRefused) {
  const auto dir = test::scratch("otherdecisions");
  std::ofstream(dir / "d.jsonl") << R"({"cycle":3,"agent":424242,"role":"brigade"})" << "\n";
  const RunResult r = replay_fixture(" --decisions " + (dir / "d.jsonl").string(), dir / "p.html", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("agent 424242 (cycle 3) is not in the game"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "p.html"));
  std::ofstream(dir / "late.jsonl") << R"({"cycle":61,"agent":254,"role":"station"})" << "\n";
  const RunResult late = replay_fixture(" --decisions " + (dir / "late.jsonl").string(), dir / "p.html", dir);
  EXPECT_EQ(late.code, 2);
  EXPECT_NE(late.err.find("cycle 61"), std::string::npos) << late.err;
}

TEST(ReplayCli, NeedsExactlyOneGame) {
  const auto dir = test::scratch("usage");
  EXPECT_EQ(run(kReplay + " --out " + (dir / "p.html").string(), dir).code, 2);
  EXPECT_NE(run(kReplay + " --kernel-log a --record b --out " + (dir / "p.html").string(), dir).code, 0);
}

TEST(ReplayCli, MiniKernelRecordReplays) {
  // The mini kernel on the project's small map with no agent (connect time 0): the fire model alone.
  const auto dir = test::scratch("mini");
  const auto record = dir / "record.jsonl";
  const RunResult k = run(std::string(RCRS_MINI_KERNEL_EXE) + " --map " + RCRS_SOURCE_DIR +
                        "/maps/small --port 0 --steps 30 --connect-time 0 --think-time 0 --record " +
                        record.string(),
                    dir);
  ASSERT_EQ(k.code, 0) << k.err;
  // The record's last line ends it; a step line says what burnt.
  std::ifstream in(record);
  std::string line, last;
  int lines = 0;
  bool burning = false;
  while (std::getline(in, line)) {
    ++lines;
    last = line;
    const auto j = nlohmann::json::parse(line);
    if (j.contains("t"))
      for (const auto& b : j["buildings"]) burning |= b[1].get<int>() >= 1 && b[1].get<int>() <= 3;
  }
  EXPECT_EQ(lines, 32);
  EXPECT_EQ(nlohmann::json::parse(last), (nlohmann::json{{"end", true}, {"steps", 30}}));
  EXPECT_TRUE(burning);
  const auto page = dir / "mini.html";
  const RunResult r = run(kReplay + " --record " + record.string() + " --out " + page.string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(test::slurp(page).find("mini kernel record"), std::string::npos);
  // Cut the record: refused, naming it.
  const std::string text = test::slurp(record);
  std::ofstream(dir / "cut.jsonl") << text.substr(0, text.size() / 2);
  const RunResult c = run(kReplay + " --record " + (dir / "cut.jsonl").string() + " --out " + (dir / "cut.html").string(), dir);
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("cut.jsonl"), std::string::npos) << c.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "cut.html"));
}

}  // namespace
}  // namespace rcrs::replay
