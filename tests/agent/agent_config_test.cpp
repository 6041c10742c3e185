#include "agent/agent_config.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "agent/launcher.h"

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

TEST(AgentConfig, FireRewardTakesItsThreeNamesAndNothingElse) {
  ConfigTable t;
  EXPECT_EQ(t.settings().fire_reward, FireReward::kArea);
  t.set("fire.reward", "threat");
  EXPECT_EQ(t.settings().fire_reward, FireReward::kThreat);
  t.set("fire.reward", "saved");
  EXPECT_EQ(t.settings().fire_reward, FireReward::kSaved);
  EXPECT_THROW(t.set("fire.reward", "volume"), ConfigError);
  EXPECT_EQ(t.settings().fire_reward, FireReward::kSaved);  // the bad value changed nothing
}

TEST(AgentConfig, ErrorsNameKeyFileAndLine) {
  ConfigTable t;
  try {
    t.load_text("team.mode: centre\nteam.think-share: 2.0\n", "x.cfg");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("x.cfg:2"), std::string::npos) << m;
    EXPECT_NE(m.find("team.think-share"), std::string::npos) << m;
  }
  EXPECT_THROW(t.load_text("no.such.key: 1\n", "y.cfg"), ConfigError);
  EXPECT_THROW(t.load_text("just words\n", "y.cfg"), ConfigError);
  EXPECT_THROW(t.set("team.mode", "sideways"), ConfigError);
  EXPECT_THROW(t.set("kernel.port", "12ab"), ConfigError);
  EXPECT_THROW(t.apply_override("team.mode"), ConfigError);
  try {
    t.apply_override("bogus=1");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos);
  }
  EXPECT_THROW(t.load_file("/nonexistent/agent.cfg"), ConfigError);
}

TEST(AgentConfig, ErrorsNameTheValueAndWhereItCameFrom) {
  ConfigTable t;
  auto error = [&](auto&& f) -> std::string {
    try {
      f();
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error([&] { t.load_text("team.mode: centre\nteam.think-share: 2.0\n", "x.cfg"); }),
            "x.cfg:2: config key 'team.think-share': value '2.0' is outside [0.01, 0.9]");
  EXPECT_EQ(error([&] { t.apply_override("kernel.port=12ab"); }),
            "--set: config key 'kernel.port': value '12ab' is not an integer");
  EXPECT_EQ(error([&] { t.set("team.mode", "sideways", "--mode"); }),
            "--mode: config key 'team.mode': value 'sideways' is not one of centre|decentralised");
  EXPECT_EQ(error([&] { t.load_text("no.such.key: 1\n", "y.cfg"); }), "y.cfg:1: unknown config key 'no.such.key' (see --help)");
  EXPECT_EQ(error([&] { t.load_text("team.seed: 1\nteam.seed: 2\n", "z.cfg"); }),
            "z.cfg:2: config key 'team.seed' is given again (first at z.cfg:1)");
  EXPECT_EQ(t.get("team.mode"), "centre") << "a rejected value leaves the table unchanged";
  EXPECT_EQ(t.get_double("team.think-share"), 0.5);
}

TEST(AgentConfig, BooleanKeysTakeEverySpelling) {
  ConfigTable t;
  for (const char* v : {"false", "No", "OFF", "0", "f", "n"}) {
    t.set("radio.speak-first", "true");
    t.set("radio.speak-first", v);
    EXPECT_FALSE(t.settings().speak_first) << v;
  }
  for (const char* v : {"TRUE", "yes", "On", "1", "t", "Y"}) {
    t.set("radio.speak-first", "false");
    t.set("radio.speak-first", v);
    EXPECT_TRUE(t.settings().speak_first) << v;
  }
  EXPECT_THROW(t.set("radio.speak-first", "sometimes"), ConfigError);
}

TEST(AgentConfig, OverrideBeatsTheFile) {
  ConfigTable t;
  t.load_text("team.think-share: 0.3\nteam.mode: decentralised\n", "f.cfg");
  t.apply_override("team.think-share=0.7");
  EXPECT_DOUBLE_EQ(t.settings().think_share, 0.7);
  EXPECT_EQ(t.config().origin("team.think-share"), "--set");
  EXPECT_EQ(t.config().origin("team.mode"), "f.cfg:2");
  EXPECT_EQ(t.config().origin("team.seed"), "default");
}

/// The launcher's command line read with a logger writing into `log`.
CommandLine read(std::vector<std::string> args, std::ostringstream& log) {
  auto logger = std::make_shared<spdlog::logger>("t", std::make_shared<spdlog::sinks::ostream_sink_mt>(log));
  args.insert(args.begin(), "rcrs-fire-agent");
  return read_command_line(args, *logger);
}

TEST(LauncherFlags, EveryFlagOfTheTableSetsItsKey) {
  std::ostringstream log;
  const CommandLine c =
      read({"-c", "/dev/null", "-h", "10.0.0.7", "-p", "4000", "--fire-brigades", "-1", "--fire-stations", "2",
            "--mode", "decentralised", "--planner", "greedy", "--start-time", "7", "--log-level", "warn",
            "--decision-log", "/tmp/d.jsonl"},
           log);
  ASSERT_TRUE(c.run) << log.str();
  EXPECT_EQ(c.settings.host, "10.0.0.7");
  EXPECT_EQ(c.settings.port, 4000);
  EXPECT_EQ(c.settings.fire_brigades, -1);
  EXPECT_EQ(c.settings.fire_stations, 2);
  EXPECT_EQ(c.settings.mode, "decentralised");
  EXPECT_EQ(c.settings.planner, "greedy");
  EXPECT_EQ(c.settings.start_time, 7);
  EXPECT_EQ(c.settings.log_level, "warn");
  EXPECT_EQ(c.settings.decision_log, "/tmp/d.jsonl");
  const CommandLine long_forms = read({"--config=/dev/null", "--host", "h", "--port=4001"}, log);
  ASSERT_TRUE(long_forms.run) << log.str();
  EXPECT_EQ(long_forms.settings.host, "h");
  EXPECT_EQ(long_forms.settings.port, 4001);
  EXPECT_EQ(long_forms.settings.fire_brigades, -1) << "the table's default";
}

TEST(LauncherFlags, FlagsBeatSetWhichBeatsTheFile) {
  const std::string file = std::string(::testing::TempDir()) + "launcher_flags_test.cfg";
  std::ofstream(file) << "kernel.port: 3000\nteam.start-time: 4\nkernel.timesteps: 50\n";
  std::ostringstream log;
  const CommandLine c = read({"-c", file, "--set", "kernel.port=3500", "--set", "team.start-time=5", "-p", "3600"}, log);
  ASSERT_TRUE(c.run) << log.str();
  EXPECT_EQ(c.settings.port, 3600);
  EXPECT_EQ(c.settings.start_time, 5);
  EXPECT_EQ(c.settings.timesteps, 50);
  std::remove(file.c_str());
}

TEST(LauncherFlags, ABadFlagValueIsABadUsageNamingFlagKeyAndValue) {
  std::ostringstream log;
  const CommandLine port = read({"-c", "/dev/null", "--port", "0"}, log);
  EXPECT_FALSE(port.run);
  EXPECT_EQ(port.exit_code, kExitBadUsage);
  EXPECT_NE(log.str().find("--port: config key 'kernel.port': value '0' is outside [1, 65535]"), std::string::npos)
      << log.str();
  const CommandLine mode = read({"-c", "/dev/null", "--mode", "sideways"}, log);
  EXPECT_EQ(mode.exit_code, kExitBadUsage);
  EXPECT_NE(log.str().find("--mode: config key 'team.mode': value 'sideways' is not one of"), std::string::npos);
  const CommandLine planner = read({"-c", "/dev/null", "--planner", "nonesuch"}, log);
  EXPECT_EQ(planner.exit_code, kExitBadUsage);
  EXPECT_NE(log.str().find("--planner: config key 'team.planner': value 'nonesuch' is not a registered planner (known: "), std::string::npos);
  const CommandLine missing = read({"-c", "/nonexistent/agent.cfg"}, log);
  EXPECT_EQ(missing.exit_code, kExitBadUsage);
  EXPECT_NE(log.str().find("/nonexistent/agent.cfg: cannot open config file"), std::string::npos);
  const CommandLine set = read({"-c", "/dev/null", "--set", "kernel.timesteps"}, log);
  EXPECT_EQ(set.exit_code, kExitBadUsage);
  EXPECT_NE(log.str().find("--set: 'kernel.timesteps' is not key=value"), std::string::npos);
}

TEST(LauncherFlags, HelpListsEveryFlagOfTheTableWithItsKey) {
  std::ostringstream log;
  ::testing::internal::CaptureStdout();
  const CommandLine c = read({"--help"}, log);
  const std::string help = ::testing::internal::GetCapturedStdout();
  EXPECT_FALSE(c.run);
  EXPECT_EQ(c.exit_code, kExitNormal);
  int flagged = 0;
  for (const auto& k : config_keys()) {
    EXPECT_NE(help.find(k.name), std::string::npos) << k.name;  // the footer lists every key
    if (k.flags.empty()) continue;
    ++flagged;
    const std::string long_flag = k.flags.substr(k.flags.find("--"));
    EXPECT_NE(help.find(long_flag), std::string::npos) << long_flag << "\n" << help;
    EXPECT_NE(help.find("[" + k.name + ", default '" + k.default_value + "']"), std::string::npos) << k.name;
  }
  EXPECT_EQ(flagged, 11) << "host, port, brigades, stations, log level, decision log, threads, agents per "
                            "connection, mode, planner, start time";
  for (const char* f : {"-c,--config", "--set", "--list-planners", "--print-config"})
    EXPECT_NE(help.find(f), std::string::npos) << f;
}

TEST(AgentConfig, RenderedDefaultFileParsesBackToDefaults) {
  const std::string text = ConfigTable::render_default_file();
  ConfigTable t;
  t.set("team.mode", "decentralised");
  t.load_text(text, "rendered");
  EXPECT_EQ(t.get("team.mode"), "centre");
  for (const auto& k : config_keys()) EXPECT_NE(text.find(k.name + ":"), std::string::npos) << k.name;
}

TEST(AgentConfig, ShippedConfigFileIsValidAndGeneratedFromTheTable) {
  ConfigTable t;
  const std::string path = std::string(RCRS_SOURCE_DIR) + "/config/agent.cfg";
  EXPECT_NO_THROW(t.load_file(path));
  EXPECT_EQ(read_config_file(path), ConfigTable::render_default_file())
      << "regenerate it: rcrs-fire-agent --print-config > config/agent.cfg";
}

TEST(AgentConfig, PlannerParamsAreParsed) {
  const auto m = parse_param_list("k=3, gamma = 0.9", "team.planner-params");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.at("k"), "3");
  EXPECT_EQ(m.at("gamma"), "0.9");
  EXPECT_THROW(parse_param_list("k3", "team.planner-params"), ConfigError);
}

}  // namespace
}  // namespace rcrs::agent

namespace rcrs::agent {
namespace {

TEST(AgentConfig, ATypedReadOfAKeyNotInTheTableIsAnErrorNotAZero) {
  // settings() reads every key through the typed views; a key missing from the table (a typo in the code)
  // once read as 0 without a word.
  ConfigTable t;
  EXPECT_THROW((void)t.get_double("water.no-such-key"), ConfigError);
  EXPECT_THROW((void)t.get_int("water.no-such-key"), ConfigError);
  EXPECT_THROW((void)t.get_bool("water.no-such-key"), ConfigError);
  EXPECT_DOUBLE_EQ(t.get_double("water.doomed-share"), 0.25);
  EXPECT_NO_THROW((void)t.settings());
}

}  // namespace
}  // namespace rcrs::agent
