// End-to-end tests of rcrs-mini-kernel's server with scripted clients over loopback (ephemeral ports,
// --fast).
#include <gtest/gtest.h>

#include <set>

#include "kernel_test_client.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel::test {
namespace {

namespace u = rcrs::urn;

#define REQUIRE_TEST_MAP()                                       \
  if (!std::filesystem::exists(shared_test_map() / "map.gml")) { \
    GTEST_SKIP() << "needs ../shared (rcrs-maps/test)";          \
  }

KernelConfig fast_config(int steps) {
  KernelConfig c;
  c.set("kernel.timesteps", std::to_string(steps));
  c.set("kernel.agents.think-time", "3000");
  c.set("kernel.startup.connect-time", "10000");
  return c;
}

ServerOptions fast() {
  ServerOptions o;
  o.fast = true;
  return o;
}

TEST(KernelSession, FullSessionOnTheTestMapAndNoMoreAgents) {
  REQUIRE_TEST_MAP();
  KernelRun run(shared_test_map(), fast_config(5), fast());
  ScriptedClient fb(run.port());
  KAConnectOK ok;
  auto id = fb.handshake({u::entity::kFireBrigade}, nullptr, &ok);
  ASSERT_TRUE(id);
  // §7.2: 58 roads, 37 buildings (2 refuges), FB, PF, AT; civilians left out; 35 config keys.
  EXPECT_EQ(ok.entities.size(), 98u);
  EXPECT_EQ(ok.config.size(), 35u);
  EXPECT_EQ(ok.config.get_string("scenario.agents.fb"), "1");
  EXPECT_EQ(ok.config.get_string("scenario.agents.pf"), "1");
  std::set<std::int32_t> types;
  for (const auto& e : ok.entities) types.insert(e.urn());
  EXPECT_EQ(types.count(u::entity::kCivilian), 0u);
  EXPECT_EQ(types.count(u::entity::kRefuge), 1u);
  // A second brigade: "No more agents".
  ScriptedClient extra(run.port());
  std::string reason;
  EXPECT_FALSE(extra.handshake({u::entity::kFireBrigade}, &reason));
  EXPECT_EQ(reason, "No more agents");
  for (int t = 1; t <= 5; ++t) {
    auto s = fb.expect<KASense>();
    ASSERT_TRUE(s);
    EXPECT_EQ(s->time, t);
    EXPECT_EQ(s->agent_id, *id);
    EXPECT_TRUE(sensed(*s, *id, u::prop::kWaterQuantity));
    fb.send(AKRest{.agent_id = *id, .time = t});
  }
  EXPECT_TRUE(fb.expect<Shutdown>());
  EXPECT_TRUE(fb.at_eof());
  const RunSummary& sum = run.wait();
  EXPECT_EQ(sum.steps_run, 5);
  EXPECT_EQ(sum.connect_errors, 1);
  EXPECT_DOUBLE_EQ(sum.final_score, 1.0);  // no fire in the stock scenario
  EXPECT_EQ(sum.scores.size(), 5u);
}

/// Test map, fire at 949; brigades 1..3 on road 921 next to it, brigade 4 on road 256 (82 m away).
std::string filters_scenario() {
  return scenario_xml(
      "<scenario:fire scenario:location=\"949\"/>\n"
      "<scenario:firebrigade scenario:location=\"921\"/>\n<scenario:firebrigade scenario:location=\"921\"/>\n"
      "<scenario:firebrigade scenario:location=\"921\"/>\n<scenario:firebrigade "
      "scenario:location=\"256\"/>\n");
}

/// Connects `n` scripted clients to `run` as fire brigades: the clients into `c`, their ids into `id` (0 for one
/// the kernel refused).
void connect_brigades(KernelRun& run, int n, std::vector<std::unique_ptr<ScriptedClient>>& c,
                      std::vector<EntityId>& id) {
  for (int i = 0; i < n; ++i) {
    c.push_back(std::make_unique<ScriptedClient>(run.port()));
    id.push_back(c.back()->handshake({u::entity::kFireBrigade}).value_or(0));
  }
}

/// The filters scenario on the test map, run with fast_config(`steps`) and `settings` (key, value), with four
/// scripted fire brigades connected.
struct FiltersGame {
  explicit FiltersGame(int steps, const std::vector<std::pair<std::string, std::string>>& settings = {})
      : map(shared_test_map() / "map.gml", filters_scenario()), run(map.dir(), config(steps, settings), fast()) {
    connect_brigades(run, 4, clients, ids);
  }
  static KernelConfig config(int steps, const std::vector<std::pair<std::string, std::string>>& settings) {
    KernelConfig cfg = fast_config(steps);
    for (const auto& [key, value] : settings) cfg.set(key, value);
    return cfg;
  }
  TempMap map;
  KernelRun run;
  std::vector<std::unique_ptr<ScriptedClient>> clients;
  std::vector<EntityId> ids;
};

TEST(KernelSession, CommandFiltersAndExtinguishRejections) {
  REQUIRE_TEST_MAP();
  FiltersGame game(4, {{"fire.tank.maximum", "2500"}});
  auto& [map, run, c, id] = game;
  for (const EntityId i : id) ASSERT_NE(i, 0);
  for (int t = 1; t <= 4; ++t) {
    for (auto& cl : c) ASSERT_TRUE(cl->expect<KASense>());
    if (t == 1) {  // frozen: everything dropped, also the subscribe
      c[0]->send(AKSubscribe{.agent_id = id[0], .time = 1, .channels = {1}});
      c[0]->send(AKExtinguish{.agent_id = id[0], .time = 1, .target = 949, .water = 1000});
      for (int i = 1; i < 4; ++i) c[i]->send(AKRest{.agent_id = id[i], .time = 1});
    } else if (t == 3) {
      c[0]->send(AKExtinguish{.agent_id = id[0], .time = 3, .target = 949, .water = 3001});  // over max-sum
      c[0]->send(AKRest{.agent_id = id[0], .time = 3});                                      // second action
      c[1]->send(AKExtinguish{.agent_id = id[1], .time = 3, .target = 949, .water = 3000});  // over tank 2500
      c[2]->send(AKExtinguish{.agent_id = id[2], .time = 3, .target = 921, .water = 1000});  // a road
      c[3]->send(AKExtinguish{.agent_id = id[3], .time = 3, .target = 949, .water = 1000});  // 82 m away
    } else if (t == 4) {
      c[0]->send(AKExtinguish{.agent_id = id[0], .time = 4, .target = 949, .water = 2500});  // accepted
      c[1]->send(AKRest{.agent_id = id[1], .time = 3});                                      // wrong time
      c[1]->send(AKRest{.agent_id = id[1], .time = 4});
      c[2]->send(AKRest{.agent_id = id[3], .time = 4});  // another agent's id on this connection
      for (int i = 2; i < 4; ++i) c[i]->send(AKRest{.agent_id = id[i], .time = 4});
    } else {
      for (int i = 0; i < 4; ++i) c[i]->send(AKRest{.agent_id = id[i], .time = t});
    }
  }
  for (auto& cl : c) EXPECT_TRUE(cl->expect<Shutdown>());
  const RunSummary& s = run.wait();
  const RejectCounters& rc = run.engine().counters();
  EXPECT_EQ(rc.count(reason::kFrozen), 2 + 3 + 4);  // t = 1: 5 commands, t = 2: 4 rests
  EXPECT_EQ(rc.count(reason::kExtinguishOverMaxSum, id[0]), 1);
  EXPECT_EQ(rc.count(reason::kExtraAction, id[0]), 1);
  EXPECT_EQ(rc.count(reason::kExtinguishOverTank, id[1]), 1);
  EXPECT_EQ(rc.count(reason::kExtinguishNotBuilding, id[2]), 1);
  EXPECT_EQ(rc.count(reason::kExtinguishOutOfRange, id[3]), 1);
  EXPECT_EQ(rc.count(reason::kWrongTime, id[1]), 1);
  EXPECT_EQ(rc.count(reason::kWrongAgent, id[2]), 1);
  EXPECT_EQ(rc.count(reason::kExtraAction, id[3]), 0);  // the foreign Rest did not count as 3's action
  EXPECT_EQ(s.rejected.at(std::string(reason::kExtinguishOutOfRange)), 1);
  EXPECT_EQ(run.engine().world().find(id[0])->water(), 0);
  EXPECT_TRUE(run.engine().subscriptions(id[0]).empty());  // the frozen subscribe never took effect
}

TEST(KernelSession, RefillAtARefuge) {
  REQUIRE_TEST_MAP();
  TempMap map(shared_test_map() / "map.gml",
              scenario_xml("<scenario:refuge scenario:location=\"298\"/>\n"
                           "<scenario:firebrigade scenario:location=\"298\"/>\n"));
  KernelRun run(map.dir(), fast_config(5), fast());
  ScriptedClient fb(run.port());
  auto id = fb.handshake({u::entity::kFireBrigade});
  ASSERT_TRUE(id);
  std::vector<int> water;
  for (int t = 1; t <= 5; ++t) {
    auto s = fb.expect<KASense>();
    ASSERT_TRUE(s);
    water.push_back(sensed_int(*s, *id, u::prop::kWaterQuantity).value_or(-1));
    if (t == 3) {
      fb.send(AKExtinguish{.agent_id = *id, .time = 3, .target = 938, .water = 3000});  // 25 m away
    } else {
      fb.send(AKRest{.agent_id = *id, .time = t});
    }
  }
  // Sense t shows the state after step t−1: extinguish at 3 (refill first, capped), +1500 at step 4.
  EXPECT_EQ(water, (std::vector<int>{15000, 15000, 15000, 12000, 13500}));
  run.wait();
}

TEST(KernelSession, RadioHeardNextStepBandwidthAndVoiceRange) {
  REQUIRE_TEST_MAP();
  // Without the radio's noise (the defaults are comms-05-medium's): this test is about delivery.
  FiltersGame game(5, {{"comms.channels.1.bandwidth", "10"},
                       {"comms.channels.0.noise.input.dropout.use", "no"},
                       {"comms.channels.1.noise.input.failure.use", "no"},
                       {"comms.channels.1.noise.output.dropout.use", "no"}});
  auto& [map, run, c, id] = game;
  for (const EntityId i : id) ASSERT_NE(i, 0);
  std::vector<std::vector<KASense>> senses(4);
  // Speak/Subscribe go out before each agent's action (the fast step ends once every agent has acted).
  for (int t = 1; t <= 5; ++t) {
    for (int i = 0; i < 4; ++i) {
      auto s = c[i]->expect<KASense>();
      ASSERT_TRUE(s);
      senses[i].push_back(*s);
    }
    if (t == 3) {
      c[0]->send(AKSubscribe{.agent_id = id[0], .time = 3, .channels = {1}});
      c[1]->send(AKSubscribe{.agent_id = id[1], .time = 3, .channels = {1}});
      c[0]->send(
          AKSpeak{.agent_id = id[0], .time = 3, .channel = 1, .message = Bytes{'r', 'a', 'd', 'i', 'o'}});
      c[3]->send(AKSpeak{.agent_id = id[3], .time = 3, .channel = 0, .message = Bytes{'v'}});  // 82 m away
    } else if (t == 4) {  // 8 + 8 bytes on a 10-byte channel: the lower id gets through
      c[1]->send(AKSpeak{.agent_id = id[1], .time = 4, .channel = 1, .message = Bytes(8, 'b')});
      c[0]->send(AKSpeak{.agent_id = id[0], .time = 4, .channel = 1, .message = Bytes(8, 'a')});
    }
    for (int i = 0; i < 4; ++i) c[i]->send(AKRest{.agent_id = id[i], .time = t});
  }
  for (auto& cl : c) EXPECT_TRUE(cl->expect<Shutdown>());
  run.wait();
  // Heard in KASense(4) (index 3): brigades 0 and 1 hear the radio (0 hears itself); 3 hears its own voice;
  // 0..2 (82 m away) do not hear 3's voice.
  ASSERT_EQ(senses[0][3].hearing.size(), 1u);
  EXPECT_EQ(senses[0][3].hearing[0].agent_id, id[0]);
  EXPECT_EQ(senses[0][3].hearing[0].time, 3);
  EXPECT_EQ(senses[1][3].hearing.size(), 1u);
  EXPECT_TRUE(senses[2][3].hearing.empty());
  ASSERT_EQ(senses[3][3].hearing.size(), 1u);
  EXPECT_EQ(senses[3][3].hearing[0].channel, 0);
  EXPECT_TRUE(senses[0][2].hearing.empty());  // nothing before it was spoken
  // KASense(5): bandwidth — only the lower id's 8 bytes.
  const EntityId low = std::min(id[0], id[1]);
  ASSERT_EQ(senses[1][4].hearing.size(), 1u);
  EXPECT_EQ(senses[1][4].hearing[0].agent_id, low);
  EXPECT_EQ(run.engine().counters().count(reason::kRadioBandwidth), 1);
}

/// The body of an AKRest with the Time component left out (a missing component, §4).
Bytes rest_without_time(EntityId agent) {
  Bytes v;  // varint of the agent id
  for (std::uint32_t x = static_cast<std::uint32_t>(agent);; x >>= 7) {
    if (x < 0x80) {
      v.push_back(static_cast<std::uint8_t>(x));
      break;
    }
    v.push_back(static_cast<std::uint8_t>(x | 0x80));
  }
  Bytes comp = {0x28};
  comp.insert(comp.end(), v.begin(), v.end());
  Bytes entry = {0x08, 0x82, 0x04, 0x12, static_cast<std::uint8_t>(comp.size())};
  entry.insert(entry.end(), comp.begin(), comp.end());
  Bytes body = {0x08, 0x81, 0x26, 0x12, static_cast<std::uint8_t>(entry.size())};
  body.insert(body.end(), entry.begin(), entry.end());
  return make_frame(body);
}

TEST(KernelSession, BadClientsAreDroppedAndTheOthersFinish) {
  REQUIRE_TEST_MAP();
  FiltersGame game(4);
  auto& [map, run, c, id] = game;
  for (const EntityId i : id) ASSERT_NE(i, 0);
  for (int t = 1; t <= 4; ++t) {
    for (int i = 0; i < 4; ++i) {
      if (t >= 3 && i >= 1) continue;  // dropped at t = 2
      ASSERT_TRUE(c[i]->expect<KASense>()) << "agent " << i << " t " << t;
    }
    if (t == 2) {
      c[1]->send_raw(Bytes{0, 0, 0, 5, 0xff, 0xff, 0xff, 0xff, 0xff});  // not a MessageProto
      c[2]->send_raw(rest_without_time(id[2]));                         // a missing component
      Bytes unknown = encode_body(AKRest{.agent_id = id[3], .time = 2});
      unknown[1] = 0x8d;  // URN 4865 → 4877: an unknown command
      c[3]->send_raw(make_frame(unknown));
    }
    if (t == 1) {
      for (int i = 1; i < 4; ++i) c[i]->send(AKRest{.agent_id = id[i], .time = 1});
    }
    c[0]->send(AKRest{.agent_id = id[0], .time = t});
  }
  EXPECT_TRUE(c[0]->expect<Shutdown>());
  for (int i = 1; i < 4; ++i) EXPECT_TRUE(c[i]->at_eof()) << "agent " << i;
  const RunSummary& s = run.wait();
  EXPECT_EQ(s.steps_run, 4);
  EXPECT_EQ(s.dropped.size(), 3u);
  EXPECT_EQ(run.engine().counters().count(reason::kDroppedAgent), 3);
  for (const auto& d : s.dropped) EXPECT_FALSE(d.reason.empty());
}

/// Runs `k` brigades on road 314 next to the burning 500 m² building 249 (test map), each spraying 3000 a
/// step from step 10 while its tank allows; returns 249's fieryness as the first brigade sees it at the end.
int fight_249(int k, int steps) {
  std::string entries = "<scenario:fire scenario:location=\"249\"/>\n";
  for (int i = 0; i < k; ++i) entries += "<scenario:firebrigade scenario:location=\"314\"/>\n";
  TempMap map(shared_test_map() / "map.gml", scenario_xml(entries));
  KernelRun run(map.dir(), fast_config(steps), fast());
  std::vector<std::unique_ptr<ScriptedClient>> c;
  std::vector<EntityId> id;
  connect_brigades(run, k, c, id);
  int fieryness = -1;
  for (int t = 1; t <= steps; ++t) {
    for (int i = 0; i < k; ++i) {
      auto s = c[i]->expect<KASense>();
      if (!s) return -2;
      if (i == 0) fieryness = sensed_int(*s, 249, u::prop::kFieryness).value_or(-1);
      const int water = sensed_int(*s, id[i], u::prop::kWaterQuantity).value_or(0);
      if (t >= 10 && water >= 3000 && fieryness >= 1 && fieryness <= 3) {
        c[i]->send(AKExtinguish{.agent_id = id[i], .time = t, .target = 249, .water = 3000});
      } else {
        c[i]->send(AKRest{.agent_id = id[i], .time = t});
      }
    }
  }
  for (auto& cl : c) cl->expect<Shutdown>();
  run.wait();
  return fieryness;
}

TEST(KernelSession, OneBrigadeCannotPutOutTheBigFireFourCan) {
  REQUIRE_TEST_MAP();
  const int one = fight_249(1, 24);
  const int four = fight_249(4, 24);
  EXPECT_GE(one, 1);
  EXPECT_LE(one, 3) << "one brigade (15000 tank) must not put out 249";
  EXPECT_GE(four, 5) << "four brigades must put out 249";
  EXPECT_LE(four, 7);
}

}  // namespace
}  // namespace rcrs::kernel::test

namespace rcrs::kernel::test {
namespace {

// Issue 14: eight connects that never acknowledge took every brigade slot of maps/small forever. Now each
// loses its slot and its socket after kernel.startup.connect-time, a silent connection too, and a brigade
// connecting afterwards gets a slot and plays.
TEST(KernelSession, UnacknowledgedConnectsAndSilentConnectionsLoseTheirSlotAtTheConnectTime) {
  KernelConfig c;
  c.set("kernel.timesteps", "8");
  c.set("kernel.agents.think-time", "200");
  c.set("kernel.startup.connect-time", "500");
  KernelRun run(std::filesystem::path(RCRS_SOURCE_DIR) / "maps/small/map", c, ServerOptions{});
  ScriptedClient silent(run.port());
  std::vector<std::unique_ptr<ScriptedClient>> hogs;
  for (int i = 0; i < 8; ++i) {
    hogs.push_back(std::make_unique<ScriptedClient>(run.port()));
    hogs.back()->send(AKConnect{
        .request_id = i + 1, .version = 2, .name = "hog", .requested_entity_types = {u::entity::kFireBrigade}});
    ASSERT_TRUE(hogs.back()->expect<KAConnectOK>()) << "hog " << i;
  }
  ScriptedClient late(run.port());
  std::string reason;
  EXPECT_FALSE(late.handshake({u::entity::kFireBrigade}, &reason));
  EXPECT_EQ(reason, "No more agents");  // every brigade slot is taken by the hogs
  for (auto& h : hogs) EXPECT_TRUE(h->at_eof());
  EXPECT_TRUE(silent.at_eof());
  ScriptedClient player(run.port());
  auto id = player.handshake({u::entity::kFireBrigade});
  ASSERT_TRUE(id) << "the freed slots were not offered again";
  auto s = player.expect<KASense>();
  ASSERT_TRUE(s);
  for (int t = s->time;; ++t) {
    player.send(AKRest{.agent_id = *id, .time = t});
    auto m = player.receive();
    ASSERT_TRUE(m);
    if (std::holds_alternative<Shutdown>(*m)) break;
  }
  const RunSummary& sum = run.wait();
  int unacked = 0, never = 0;
  for (const auto& d : sum.dropped) {
    if (d.reason.find("no AKAcknowledge within 500 ms of KAConnectOK") != std::string::npos) ++unacked;
    if (d.agent == 0 && d.reason.find("no AKConnect within 500 ms") != std::string::npos &&
        d.reason.find("(no agent yet)") != std::string::npos && !d.remote.empty())
      ++never;
  }
  EXPECT_EQ(unacked, 8);
  EXPECT_GE(never, 1);  // `silent` (and `late`, rejected then silent)
  EXPECT_EQ(sum.agents_acknowledged, 1);
}

}  // namespace
}  // namespace rcrs::kernel::test
