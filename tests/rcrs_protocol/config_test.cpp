// Config: typed getters, defaults, errors naming the key, §9 booleans.
#include "rcrs_protocol/config.h"

#include <gtest/gtest.h>

namespace rcrs {
namespace {

Config sample() {
  Config c;
  c.set("fire.tank.maximum", "15000");
  c.set("spaced", "  42 ");
  c.set("neg", "-3");
  c.set("bad.int", "12x");
  c.set("huge", "99999999999");
  c.set("ratio", "0.25");
  c.set("flag.t", "T");
  c.set("flag.yes", "yes");
  c.set("flag.y", "y");
  c.set("flag.1", "1");
  c.set("flag.true", "true");
  c.set("flag.no", "No");
  c.set("flag.bad", "maybe");
  c.set("name", "rescuecore2.standard.kernel.LineOfSightPerception");
  return c;
}

TEST(Config, Ints) {
  const Config c = sample();
  EXPECT_EQ(c.get_int("fire.tank.maximum", 0), 15000);
  EXPECT_EQ(c.get_int("spaced", 0), 42);
  EXPECT_EQ(c.get_int("neg", 0), -3);
  EXPECT_EQ(c.get_int("absent", 7), 7);
  EXPECT_EQ(c.try_int("bad.int"), std::nullopt);
  EXPECT_EQ(c.try_int("huge"), std::nullopt);
  EXPECT_EQ(c.try_int("absent"), std::nullopt);
  EXPECT_EQ(c.require_int("neg"), -3);
  try {
    (void)c.get_int("bad.int", 0);
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "bad.int");
    EXPECT_NE(std::string(e.what()).find("bad.int"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("12x"), std::string::npos);
  }
  try {
    (void)c.require_int("kernel.timesteps");
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "config key 'kernel.timesteps' is missing");
  }
}

TEST(Config, BoolsAsSection9) {
  const Config c = sample();
  for (const char* k : {"flag.t", "flag.yes", "flag.y", "flag.1", "flag.true"})
    EXPECT_TRUE(c.get_bool(k, false)) << k;
  EXPECT_FALSE(c.get_bool("flag.no", true));
  EXPECT_TRUE(c.get_bool("absent", true));
  EXPECT_EQ(c.try_bool("flag.bad"), std::nullopt);
  EXPECT_THROW((void)c.get_bool("flag.bad", false), ConfigError);
  EXPECT_THROW((void)c.require_bool("absent"), ConfigError);
}

TEST(Config, DoublesAndStrings) {
  const Config c = sample();
  EXPECT_DOUBLE_EQ(c.get_double("ratio", 0), 0.25);
  EXPECT_DOUBLE_EQ(c.get_double("fire.tank.maximum", 0), 15000.0);
  EXPECT_THROW((void)c.get_double("name", 0), ConfigError);
  EXPECT_EQ(c.try_double("bad.int"), std::nullopt);
  EXPECT_EQ(c.get_string("name"), "rescuecore2.standard.kernel.LineOfSightPerception");
  EXPECT_EQ(c.get_string("absent", "dflt"), "dflt");
  EXPECT_THROW((void)c.require_string("absent"), ConfigError);
  EXPECT_TRUE(c.contains("ratio"));
  Config d = c;
  EXPECT_TRUE(d.erase("ratio"));
  EXPECT_FALSE(d.contains("ratio"));
  EXPECT_NE(d, c);
}

}  // namespace
}  // namespace rcrs
