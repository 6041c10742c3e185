#include <gtest/gtest.h>

#include <utility>

#include "planner/parameters.h"
#include "planner/registry.h"
#include "test_worlds.h"

namespace rcrs::planner {
namespace {

TEST(ParameterSet, TypedSetAndGetFromStrings) {
  ParameterSet p;
  p.declare_double("gamma", 0.95, 0, 1, "discount");
  p.declare_int("k", 3, 1, 100, "tasks");
  p.declare_bool("pruning", true, "switch");
  p.set("gamma", "0.5");
  p.set("k", "7");
  p.set("pruning", "off");
  EXPECT_DOUBLE_EQ(p.get_double("gamma"), 0.5);
  EXPECT_EQ(p.get_int("k"), 7);
  EXPECT_FALSE(p.get_bool("pruning"));
  EXPECT_EQ(p.get_string("pruning"), "false");
  EXPECT_EQ(p.list().size(), 3u);
}

TEST(ParameterSet, StringsGoThroughTheSharedValueParser) {
  ParameterSet p;
  p.declare_bool("pruning", false, "switch");
  p.declare_double("gamma", 0.95, 0, 1, "discount");
  for (const char* on : {"true", "YES", "On", "1", "t", "y"}) {
    p.set("pruning", "off");
    p.set("pruning", on);
    EXPECT_TRUE(p.get_bool("pruning")) << on;
  }
  p.set("gamma", " 0.25 ");
  EXPECT_DOUBLE_EQ(p.get_double("gamma"), 0.25);
  EXPECT_THROW(p.set("gamma", "0.5x"), std::invalid_argument);
}

TEST(ParameterSet, ErrorsNameTheParameter) {
  ParameterSet p;
  p.declare_double("gamma", 0.95, 0, 1, "discount");
  p.declare_int("k", 3, 1, 100, "tasks");
  p.declare_bool("pruning", true, "switch");
  auto message = [&](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message([&] { p.set("gamma", "1.5"); }).find("'gamma'"), std::string::npos);
  EXPECT_NE(message([&] { p.set("k", "2.5"); }).find("'k'"), std::string::npos);
  EXPECT_NE(message([&] { p.set("k", "abc"); }).find("'k'"), std::string::npos);
  EXPECT_NE(message([&] { p.set("pruning", "maybe"); }).find("'pruning'"), std::string::npos);
  EXPECT_NE(message([&] { p.set("horizon", "3"); }).find("'horizon'"), std::string::npos);
  EXPECT_NE(message([&] { p.set_bool("k", true); }).find("'k'"), std::string::npos);
  EXPECT_DOUBLE_EQ(p.get_double("gamma"), 0.95);  // failed sets change nothing
}

TEST(Registry, KnowsTheBuiltinPlannersAndTheirParameters) {
  const auto& r = PlannerRegistry::builtin();
  EXPECT_EQ(r.names(),
            (std::vector<std::string>{"random", "greedy", "sa", "spatap", "spatap_ext", "optimal",
                                      "dcop_greedy", "dsa", "dsa_distributed", "max_sum", "binary_max_sum"}));
  auto w = testing::drawn_world({testing::road(0, 0), testing::building(10, 0, 100)}, {{0, 1}});
  for (const std::string& name : r.names()) {
    auto p = r.create(name, w);
    EXPECT_EQ(p->name(), name);
    EXPECT_TRUE(p->params().has("seed")) << name;
  }
  auto ext = r.create("spatap_ext", w,
                      {{"k", "5"},
                       {"d_c", "20"},
                       {"gamma", "0.9"},
                       {"tau", "0.2"},
                       {"horizon_cap", "50"},
                       {"clustering", "false"},
                       {"pruning", "false"},
                       {"dynamic_horizon", "false"},
                       {"presence_mass", "false"},
                       {"priority_order", "false"},
                       {"multi_agent_targets", "false"}});
  EXPECT_EQ(ext->params().get_int("k"), 5);
  EXPECT_FALSE(ext->params().get_bool("clustering"));
  auto opt = r.create("optimal", w, {{"d", "40"}, {"p", "0.1"}, {"horizon", "5"}});
  EXPECT_DOUBLE_EQ(opt->params().get_double("p"), 0.1);
  auto dsa = r.create("dsa", w, {{"variant", "2"}, {"activation", "0.3"}, {"domain_size", "4"}});
  EXPECT_EQ(dsa->params().get_int("variant"), 2);
  EXPECT_THROW(r.create("dsa", w, {{"variant", "3"}}), std::invalid_argument);
  auto bms = r.create("binary_max_sum", w, {{"damping", "0.7"}, {"run_to_deadline", "true"}});
  EXPECT_DOUBLE_EQ(bms->params().get_double("damping"), 0.7);
}

TEST(Registry, UnknownPlannerOrParameterThrowsNamingIt) {
  auto w = testing::drawn_world({testing::road(0, 0)}, {});
  try {
    make_planner("dcop", w);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'dcop'"), std::string::npos);
  }
  try {
    make_planner("greedy", w, {{"k", "3"}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'k'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("greedy"), std::string::npos);
  }
  EXPECT_THROW(make_planner("spatap_ext", w, {{"gamma", "2"}}), std::invalid_argument);
  EXPECT_THROW(make_planner("optimal", w, {{"p", "-0.1"}}), std::invalid_argument);
  EXPECT_THROW(make_planner("greedy", nullptr), std::invalid_argument);
  PlannerRegistry mine;
  mine.add("x", "test", [](std::shared_ptr<const World> world) {
    return PlannerRegistry::builtin().create("greedy", std::move(world));
  });
  EXPECT_THROW(mine.add("x", "again", nullptr), std::logic_error);
  EXPECT_EQ(mine.create("x", w)->name(), "greedy");
}

}  // namespace
}  // namespace rcrs::planner
