// Performance: the mini kernel on Sakae (626 buildings, 1182 roads, 48 brigades) for 100 steps with dummy
// agents over loopback. The kernel thread's CPU per step is the figure quoted in the README.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "rcrs_map/gml_map.h"
#include "kernel_test_client.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel::test {
namespace {

namespace u = rcrs::urn;

TEST(KernelSakaePerf, HundredStepsWith48DummyBrigades) {
  const auto sakae = std::filesystem::path(RCRS_SHARED_DIR) / "rcrs-maps/sakae/map";
  if (!std::filesystem::exists(sakae / "map.gml")) GTEST_SKIP() << "needs ../shared (rcrs-maps/sakae)";
  // Sakae's scenario plus 10 fires, so that the fire model has work to do.
  std::ifstream in(sakae / "scenario.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const auto gml = map::load_gml_map(sakae / "map.gml");
  std::string fires;
  for (std::size_t i = 0; i < gml.buildings.size() && i < 600; i += 60) {
    fires += "<scenario:fire scenario:location=\"" + std::to_string(gml.buildings[i]) + "\"/>\n";
  }
  xml.insert(xml.rfind("</scenario:scenario>"), fires);
  TempMap map(sakae / "map.gml", xml);

  const int steps = 100;
  KernelConfig cfg;
  cfg.set("kernel.timesteps", std::to_string(steps));
  cfg.set("kernel.agents.think-time", "5000");
  cfg.set("kernel.startup.connect-time", "60000");
  ServerOptions opt;
  opt.fast = true;
  KernelRun run(map.dir(), cfg, opt);
  ASSERT_EQ(run.engine().agents().size(), 48u);

  std::vector<std::unique_ptr<ScriptedClient>> c;
  std::vector<EntityId> id;
  std::map<EntityId, std::vector<EntityId>> neighbours;  // from the first KAConnectOK
  for (int i = 0; i < 48; ++i) {
    c.push_back(std::make_unique<ScriptedClient>(run.port()));
    KAConnectOK ok;
    auto a = c.back()->handshake({u::entity::kFireBrigade}, nullptr, i == 0 ? &ok : nullptr);
    ASSERT_TRUE(a);
    id.push_back(*a);
    if (i == 0) {
      for (const auto& e : ok.entities) {
        if (u::is_area_type(e.urn())) neighbours[e.id()] = e.neighbours();
      }
    }
  }
  int moves = 0;
  for (int t = 1; t <= steps; ++t) {
    for (int i = 0; i < 48; ++i) {
      auto s = c[i]->expect<KASense>();
      ASSERT_TRUE(s) << "t " << t;
      const auto pos = sensed_int(*s, id[i], u::prop::kPosition).value_or(0);
      const auto& nb = neighbours[pos];
      if (t % 2 == 0 && !nb.empty()) {  // wander: one area further, (t + i) picks the exit
        c[i]->send(AKMove{.agent_id = id[i], .time = t, .path = {pos, nb[(t + i) % nb.size()]}});
        ++moves;
      } else {
        c[i]->send(AKRest{.agent_id = id[i], .time = t});
      }
    }
  }
  for (auto& cl : c) EXPECT_TRUE(cl->expect<Shutdown>());
  const RunSummary& sum = run.wait();
  EXPECT_EQ(sum.steps_run, steps);
  EXPECT_GT(moves, 1000);
  EXPECT_EQ(run.engine().counters().count(reason::kMoveInvalidPath), 0);
  std::printf(
      "Sakae, 48 brigades, %d steps: kernel thread CPU per step mean %.3f ms, max %.3f ms; wall per step "
      "%.2f ms; handshakes %.1f ms CPU in all\n",
      steps, sum.timing.cpu_ms_mean, sum.timing.cpu_ms_max, sum.timing.wall_ms_mean,
      sum.timing.connect_cpu_ms);
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(sum.timing.cpu_ms_mean, 50.0) << "kernel CPU per step beyond think time";
#endif
}

}  // namespace
}  // namespace rcrs::kernel::test
