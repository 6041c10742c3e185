// The one config parser: value parsers (every boolean spelling, bad numbers, ranges), `key: value` text
// (comments, separators, duplicate keys, file:line in errors), overrides, and the typed getters.
#include "rcrs_protocol/config.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/value_parse.h"

namespace rcrs {
namespace {

/// The message of the ConfigError `f` throws ("" when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(ValueParse, EveryBooleanSpellingInAnyCase) {
  for (const char* t : {"true", "TRUE", "True", "yes", "YES", "on", "On", "1", "t", "T", "y", "Y", " true "}) {
    const auto b = values::parse_bool(t);
    ASSERT_TRUE(b) << t;
    EXPECT_TRUE(*b.value) << t;
  }
  for (const char* f : {"false", "FALSE", "no", "No", "off", "OFF", "0", "f", "F", "n", "N", "\toff\n"}) {
    const auto b = values::parse_bool(f);
    ASSERT_TRUE(b) << f;
    EXPECT_FALSE(*b.value) << f;
  }
  for (const char* bad : {"", "maybe", "2", "tru", "yess", "o", "-1", "enabled"}) {
    const auto b = values::parse_bool(bad);
    EXPECT_FALSE(b) << bad;
    EXPECT_NE(b.error.find("is not a boolean (true/false, yes/no, on/off, 1/0"), std::string::npos) << b.error;
  }
}

TEST(ValueParse, IntegersWholeTrimmedAndInRange) {
  EXPECT_EQ(*values::parse_int("42").value, 42);
  EXPECT_EQ(*values::parse_int("  -7 ").value, -7);
  EXPECT_EQ(*values::parse_int("+5").value, 5);
  for (const char* bad : {"", " ", "12x", "1.5", "1e3", "0x10", "abc", "--1", "+-1"}) {
    EXPECT_EQ(values::parse_int(bad).error, "is not an integer") << bad;
  }
  EXPECT_EQ(values::parse_int("99999999999999999999").error, "is outside the 64-bit integer range");
  EXPECT_EQ(values::parse_int("0", 1, 65535).error, "is outside [1, 65535]");
  EXPECT_EQ(values::parse_int("65536", 1, 65535).error, "is outside [1, 65535]");
  EXPECT_EQ(*values::parse_int("65535", 1, 65535).value, 65535);
  EXPECT_EQ(*values::parse_int("1", 1, 65535).value, 1);
}

TEST(ValueParse, DoublesFiniteWholeAndInRange) {
  EXPECT_DOUBLE_EQ(*values::parse_double("0.25").value, 0.25);
  EXPECT_DOUBLE_EQ(*values::parse_double(" 1e3 ").value, 1000.0);
  EXPECT_DOUBLE_EQ(*values::parse_double("-2").value, -2.0);
  for (const char* bad : {"", "abc", "0.5x", "1,5", "nan", "0.5 0.6"}) {
    EXPECT_EQ(values::parse_double(bad).error, "is not a number") << bad;
  }
  EXPECT_EQ(values::parse_double("1e999").error, "is outside the double range");
  EXPECT_EQ(values::parse_double("inf").error, "is outside the double range");
  EXPECT_EQ(values::parse_double("0.95", 0.01, 0.9).error, "is outside [0.01, 0.9]");
  EXPECT_DOUBLE_EQ(*values::parse_double("0.9", 0.01, 0.9).value, 0.9);
}

TEST(ConfigText, CommentsBlankLinesSeparatorsAndDirectives) {
  const auto lines = parse_config_text(
      "# a comment\n\n  kernel.timesteps: 12 # trailing\n!include other.cfg\nfire.tank.maximum = 9000\n"
      "kernel.commandfilters +: kernel.WrongTimeCommandFilter\nempty.value:\n   \t\n",
      "a.cfg");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].key, "kernel.timesteps");
  EXPECT_EQ(lines[0].value, "12");
  EXPECT_EQ(lines[0].origin, "a.cfg:3");
  EXPECT_EQ(lines[1].key, "fire.tank.maximum");
  EXPECT_EQ(lines[1].value, "9000");
  EXPECT_EQ(lines[1].origin, "a.cfg:5");
  EXPECT_EQ(lines[2].key, "kernel.commandfilters");
  EXPECT_EQ(lines[2].value, "kernel.WrongTimeCommandFilter");
  EXPECT_EQ(lines[3].key, "empty.value");
  EXPECT_EQ(lines[3].value, "");
}

TEST(ConfigText, SyntaxErrorsNameFileAndLine) {
  EXPECT_EQ(error_of([] { parse_config_text("a: 1\njust words\n", "x.cfg"); }),
            "x.cfg:2: expected 'key: value', got 'just words'");
  EXPECT_EQ(error_of([] { parse_config_text("\n\n: 5\n", "x.cfg"); }), "x.cfg:3: empty key in ': 5'");
}

TEST(ConfigText, ADuplicateKeyInOneTextIsAnErrorNamingBothLines) {
  try {
    parse_config_text("a: 1\nb: 2\n# c: 3\na: 4\n", "dup.cfg");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "a");
    EXPECT_EQ(std::string(e.what()), "dup.cfg:4: config key 'a' is given again (first at dup.cfg:1)");
  }
  // A later text (another file, an override) replaces the value: that is not a duplicate.
  Config c;
  c.load_text("a: 1\n", "first.cfg");
  c.load_text("a: 2\n", "second.cfg");
  EXPECT_EQ(c.get_int("a", 0), 2);
  EXPECT_EQ(c.origin("a"), "second.cfg:1");
}

TEST(ConfigText, OverridesReplaceFileValuesAndNameTheirSource) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("rcrs_config_test_" + std::to_string(::getpid()) + ".cfg");
  {
    std::ofstream(file) << "# test\nkernel.port: 4000\nteam.mode: centre\n";
  }
  Config c;
  c.load_file(file.string());
  EXPECT_EQ(c.get_int("kernel.port", 0), 4000);
  EXPECT_EQ(c.origin("kernel.port"), file.string() + ":2");
  c.apply_override(" kernel.port = 5000 ");
  EXPECT_EQ(c.get_int("kernel.port", 0), 5000);
  EXPECT_EQ(c.origin("kernel.port"), "--set");
  EXPECT_EQ(c.get_string("team.mode"), "centre");
  c.apply_override("team.planner-params=k=3,gamma=0.9");  // the first '=' separates
  EXPECT_EQ(c.get_string("team.planner-params"), "k=3,gamma=0.9");
  EXPECT_EQ(error_of([&] { c.apply_override("team.mode"); }), "--set: 'team.mode' is not key=value");
  EXPECT_EQ(error_of([&] { c.apply_override("=3"); }), "--set: '=3' is not key=value");
  std::filesystem::remove(file);
  EXPECT_EQ(error_of([&] { c.load_file(file.string()); }), file.string() + ": cannot open config file");
}

TEST(Config, TypedGettersNameKeyValueAndOrigin) {
  Config c;
  c.load_text("kernel.port: 12ab\nratio: 0.25\nflag: maybe\nbig: 99999999999\nspaced:   42  \n", "agent.cfg");
  EXPECT_EQ(error_of([&] { (void)c.get_int("kernel.port", 0); }),
            "agent.cfg:1: config key 'kernel.port': value '12ab' is not an integer");
  EXPECT_EQ(error_of([&] { (void)c.get_double("flag", 0); }),
            "agent.cfg:3: config key 'flag': value 'maybe' is not a number");
  EXPECT_NE(error_of([&] { (void)c.get_bool("flag", false); })
                .find("agent.cfg:3: config key 'flag': value 'maybe' is not a boolean"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { (void)c.get_int("big", 0); }),
            "agent.cfg:4: config key 'big': value '99999999999' is outside [-2147483648, 2147483647]");
  EXPECT_EQ(c.get_int64("big", 0), 99999999999);
  EXPECT_EQ(error_of([&] { (void)c.get_double("ratio", 0, 0.5, 1); }),
            "agent.cfg:2: config key 'ratio': value '0.25' is outside [0.5, 1]");
  EXPECT_EQ(c.get_int("spaced", 0), 42);
  EXPECT_DOUBLE_EQ(c.get_double("ratio", 0), 0.25);
  EXPECT_EQ(c.get_int("absent", 7), 7);
  EXPECT_TRUE(c.get_bool("absent", true));
  try {
    (void)c.get_int("kernel.port", 0);
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "kernel.port");
  }
  EXPECT_EQ(error_of([&] { (void)c.require_int("kernel.timesteps"); }), "config key 'kernel.timesteps' is missing");
  EXPECT_THROW((void)c.require_bool("absent"), ConfigError);
  EXPECT_THROW((void)c.require_string("absent"), ConfigError);
}

TEST(Config, KernelConfigValuesNameTheirSource) {
  Config c(Config::Map{{"kernel.agents.think-time", "soon"}}, "KAConnectOK");
  EXPECT_EQ(error_of([&] { (void)c.get_int("kernel.agents.think-time", 0); }),
            "KAConnectOK: config key 'kernel.agents.think-time': value 'soon' is not an integer");
  c.set("flag.t", "T");
  c.set("flag.on", "ON");
  EXPECT_TRUE(c.get_bool("flag.t", false));
  EXPECT_TRUE(c.get_bool("flag.on", false));
  Config d = c;
  d.set("flag.t", "T", "elsewhere");
  EXPECT_EQ(d, c) << "origins are not compared";
  EXPECT_TRUE(d.erase("flag.t"));
  EXPECT_FALSE(d.contains("flag.t"));
  EXPECT_EQ(d.origin("flag.t"), "");
  EXPECT_NE(d, c);
  EXPECT_EQ(c.get_string("name", "dflt"), "dflt");
}

}  // namespace
}  // namespace rcrs
