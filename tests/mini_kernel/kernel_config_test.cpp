// The mini kernel's .cfg parsing and the filtered agent config (rcrs-protocol.md §9).
#include "mini_kernel/kernel_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "mini_kernel/kernel_fire_model.h"

namespace rcrs::kernel {
namespace {

TEST(KernelConfig, ParsesCfgStyleWithComments) {
  KernelConfig c;
  c.parse(
      "# a comment\nkernel.timesteps: 12 # trailing\n!include other.cfg\n\nfire.tank.maximum=9000\n"
      "kernel.commandfilters +: kernel.WrongTimeCommandFilter\n");
  EXPECT_EQ(c.get_int("kernel.timesteps", 0), 12);
  EXPECT_EQ(c.get_int("fire.tank.maximum", 0), 9000);
  EXPECT_EQ(c.get("kernel.commandfilters"), "kernel.WrongTimeCommandFilter");
}

TEST(KernelConfig, ErrorsNameTheKeyOrLine) {
  KernelConfig c;
  EXPECT_THROW(c.parse("no separator here", "x.cfg"), std::runtime_error);
  c.set("kernel.timesteps", "abc");
  try {
    (void)c.get_int("kernel.timesteps", 0);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("kernel.timesteps"), std::string::npos);
  }
  c.parse("kernel.agents.think-time: soon\n", "k.cfg");
  try {
    (void)c.get_int("kernel.agents.think-time", 0);
    FAIL() << "expected a throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "k.cfg:1: config key 'kernel.agents.think-time': value 'soon' is not an integer");
  }
  EXPECT_THROW(c.parse("a: 1\na: 2\n", "dup.cfg"), ConfigError);
  c.set("flag", "ON");
  EXPECT_TRUE(c.get_bool("flag", false));
  c.set("flag", "maybe");
  EXPECT_THROW((void)c.get_bool("flag", false), std::runtime_error);
  EXPECT_THROW(c.load_file("/nonexistent/kernel.cfg"), std::runtime_error);
}

TEST(KernelConfig, AgentConfigHasThe35KeysAndActualCounts) {
  KernelConfig c;
  c.set("comms.channels.1.noise.input.failure.p", "0.1");  // never sent
  auto m = c.agent_config(AgentCounts{.fb = 8, .fs = 1});
  EXPECT_EQ(m.size(), 35u);
  EXPECT_EQ(m.at("scenario.agents.fb"), "8");
  EXPECT_EQ(m.at("scenario.agents.fs"), "1");
  EXPECT_EQ(m.at("scenario.agents.pf"), "0");
  EXPECT_EQ(m.at("kernel.perception"), "rescuecore2.standard.kernel.LineOfSightPerception");
  EXPECT_EQ(m.at("comms.channels.3.bandwidth"), "1024");
  EXPECT_EQ(m.count("kernel.timesteps"), 0u);
  EXPECT_EQ(m.count("random.seed"), 0u);
  EXPECT_EQ(m.count("perception.los.ray-count"), 0u);
  EXPECT_EQ(m.count("comms.channels.1.noise.input.failure.p"), 0u);
}

TEST(KernelConfig, ShippedConfigFilesStateTheDefaults) {
  const std::filesystem::path dir = std::filesystem::path(RCRS_SOURCE_DIR) / "config";
  KernelConfig from_files;
  from_files.load_file(dir / "kernel.cfg");
  from_files.load_file(dir / "fire-model.cfg");
  // Every fire-model key of the file equals the built-in default, and every key is read.
  EXPECT_EQ(FireParams::from_config(from_files), FireParams{});
  FireParams changed = FireParams::from_config([] {
    KernelConfig c;
    c.set("fire-model.radiation-coefficient", "2.5");
    return c;
  }());
  EXPECT_DOUBLE_EQ(changed.radiation_coefficient, 2.5);
  // kernel.cfg restates the built-in defaults.
  const KernelConfig defaults;
  for (const auto& [k, v] : from_files.values()) {
    if (k.rfind("fire-model.", 0) == 0 || k.rfind("resq-fire.", 0) == 0) continue;  // kernel_resq_fire_test
    EXPECT_EQ(defaults.get(k, "<absent>"), v) << k;
  }
}

}  // namespace
}  // namespace rcrs::kernel
