// The page: its data is valid JSON that says what the game held, delta-encoded, and cannot break out of its
// script element; the page needs nothing from the network.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "replay/kernel_log_reader.h"
#include "replay/page_writer.h"
#include "replay_test_support.h"

namespace rcrs::replay {
namespace {

Game tiny_game() {
  Game g;
  g.source = "tiny";
  g.kind = "test";
  g.areas = {{.id = 1, .urn = 4356, .apexes = {0, 0, 1000, 0, 1000, 1000}, .x = 600, .y = 300, .total_area = 10},
             {.id = 2, .urn = 4354, .apexes = {2000, 0, 3000, 0, 3000, 1000}}};
  g.initial_buildings = {{1, 0, 20}};
  g.initial_humans = {{5, 4364, 2, 2500, 500, 15000, 10000}};
  Frame f1;
  f1.time = 1;
  f1.buildings = {{1, 1, 300}};
  f1.score = 0.9;
  Frame f2;
  f2.time = 2;
  f2.actions = {{5, "extinguish", 1, 500}, {5, "rest", 0, 0}};
  f2.score = 0.8;
  g.frames = {f1, f2};
  Decision d1{.cycle = 1, .agent = 5, .role = "brigade", .why = "</script><b>x</b>", .targets = {{5, {1}}},
              .believed_fires = std::vector<EntityId>{1}};
  Decision d2 = d1;
  d2.cycle = 2;
  g.decisions = {d1, d2};
  return g;
}

TEST(PageWriter, DataSaysWhatTheGameHeld) {
  const std::string text = page_data_json(tiny_game(), "title </script>");
  EXPECT_EQ(text.find("</"), std::string::npos) << "a '</' would end the script element";
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["meta"]["steps"], 2);
  EXPECT_EQ(j["meta"]["title"], "title </script>");
  EXPECT_EQ(j["areas"]["id"], (nlohmann::json{1, 2}));
  EXPECT_EQ(j["f0"]["b"], (nlohmann::json{1, 0, 20}));
  ASSERT_EQ(j["frames"].size(), 2u);
  EXPECT_EQ(j["frames"][0]["b"], (nlohmann::json{1, 1, 300}));
  EXPECT_FALSE(j["frames"][1].contains("b")) << "an unchanged step carries no buildings";
  EXPECT_EQ(j["frames"][1]["x"], (nlohmann::json::array({nlohmann::json{5, "extinguish", 1, 500}})))
      << "rests are not drawn";
  EXPECT_DOUBLE_EQ(j["frames"][1]["s"].get<double>(), 0.8);
  // Believed fires are written when they change, not again.
  EXPECT_EQ(j["frames"][0]["d"][0]["bf"], (nlohmann::json{1}));
  EXPECT_FALSE(j["frames"][1]["d"][0].contains("bf"));
  EXPECT_EQ(j["frames"][0]["d"][0]["own"], 1);
  EXPECT_EQ(j["frames"][0]["d"][0]["why"], "</script><b>x</b>");
}

TEST(PageWriter, PageIsSelfContained) {
  const std::string page = render_page(tiny_game(), "t");
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find(" href="), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  // The only "http://" is the SVG namespace name, which is never fetched.
  std::size_t at = 0, n = 0;
  while ((at = page.find("http://", at)) != std::string::npos) {
    EXPECT_EQ(page.compare(at, 26, "http://www.w3.org/2000/svg"), 0) << page.substr(at, 40);
    ++at;
    ++n;
  }
  EXPECT_GT(n, 0u);
  // One data element, one script.
  EXPECT_NE(page.find("<script type=\"application/json\" id=\"replay-data\">"), std::string::npos);
  EXPECT_NE(page.find("window.replay"), std::string::npos);
}

TEST(PageWriter, RecordedGameIsSmall) {
  Game g = read_kernel_log(test::fixture_log());
  const std::string page = render_page(g, "t");
  EXPECT_LT(page.size(), 1'000'000u) << "60 steps of the test map should be well under 1 MB";
  const auto start = page.find("id=\"replay-data\">") + 17;
  const auto j = nlohmann::json::parse(page.substr(start, page.find("</script>", start) - start));
  EXPECT_EQ(j["frames"].size(), 60u);
}

}  // namespace
}  // namespace rcrs::replay
