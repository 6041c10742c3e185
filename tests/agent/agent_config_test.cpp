#include "agent/agent_config.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace rcrs::agent {
namespace {

TEST(AgentConfig, DefaultsComeFromTheTable) {
  ConfigTable t;
  const AgentSettings s = t.settings();
  EXPECT_EQ(s.mode, "centre");
  EXPECT_EQ(s.planner, "spatap_ext");
  EXPECT_DOUBLE_EQ(s.think_share, 0.5);
  EXPECT_EQ(s.assignment_timeout, 5);
  for (const auto& k : config_keys()) EXPECT_EQ(t.get(k.name), k.default_value) << k.name;
}

TEST(AgentConfig, FileAndOverridesSetValues) {
  ConfigTable t;
  t.load_text("# comment\n\nteam.mode: decentralised  # trailing\nteam.think-share: 0.3\n", "mem.cfg");
  t.apply_override("centre.assignment-timeout=9");
  const AgentSettings s = t.settings();
  EXPECT_EQ(s.mode, "decentralised");
  EXPECT_DOUBLE_EQ(s.think_share, 0.3);
  EXPECT_EQ(s.assignment_timeout, 9);
}

TEST(AgentConfig, ErrorsNameKeyFileAndLine) {
  ConfigTable t;
  try {
    t.load_text("team.mode: centre\nteam.think-share: 2.0\n", "x.cfg");
    FAIL() << "no error";
  } catch (const ConfigFileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("x.cfg:2"), std::string::npos) << m;
    EXPECT_NE(m.find("team.think-share"), std::string::npos) << m;
  }
  EXPECT_THROW(t.load_text("no.such.key: 1\n", "y.cfg"), ConfigFileError);
  EXPECT_THROW(t.load_text("just words\n", "y.cfg"), ConfigFileError);
  EXPECT_THROW(t.set("team.mode", "sideways"), ConfigFileError);
  EXPECT_THROW(t.set("kernel.port", "12ab"), ConfigFileError);
  EXPECT_THROW(t.apply_override("team.mode"), ConfigFileError);
  try {
    t.apply_override("bogus=1");
    FAIL() << "no error";
  } catch (const ConfigFileError& e) {
    EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos);
  }
  EXPECT_THROW(t.load_file("/nonexistent/agent.cfg"), ConfigFileError);
}

TEST(AgentConfig, RenderedDefaultFileParsesBackToDefaults) {
  const std::string text = ConfigTable::render_default_file();
  ConfigTable t;
  t.set("team.mode", "decentralised");
  t.load_text(text, "rendered");
  EXPECT_EQ(t.get("team.mode"), "centre");
  for (const auto& k : config_keys()) EXPECT_NE(text.find(k.name + ":"), std::string::npos) << k.name;
}

TEST(AgentConfig, ShippedConfigFileIsValid) {
  ConfigTable t;
  EXPECT_NO_THROW(t.load_file(std::string(RCRS_SOURCE_DIR) + "/config/agent.cfg"));
}

TEST(AgentConfig, PlannerParamsAreParsed) {
  const auto m = parse_param_list("k=3, gamma = 0.9", "team.planner-params");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.at("k"), "3");
  EXPECT_EQ(m.at("gamma"), "0.9");
  EXPECT_THROW(parse_param_list("k3", "team.planner-params"), ConfigFileError);
}

}  // namespace
}  // namespace rcrs::agent
