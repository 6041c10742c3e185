// The brigade and station agents over an in-memory kernel link: the session rules (nothing before
// ignore-until, one stamped action per cycle first among... see base_agent.h), following and falling back
// from assignments, ignoring forged or garbled radio, and the ways a session ends.

#include <gtest/gtest.h>
#include <time.h>

#include <chrono>
#include <latch>
#include <map>
#include <thread>
#include <utility>

#include <boost/asio/io_context.hpp>

#include "agent/fire_brigade_agent.h"
#include "agent/fire_station_agent.h"
#include "rcrs_protocol/kernel_link.h"
#include "rcrs_protocol/urn.h"
#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

using testing::chain_world;
using testing::see_building;
using testing::see_self;

Config kernel_config() {
  Config c;
  c.load_text(R"(kernel.agents.ignoreuntil: 3
kernel.agents.think-time: 200
fire.extinguish.max-sum: 3000
fire.extinguish.max-distance: 50000
fire.tank.maximum: 15000
comms.channels.count: 2
comms.channels.0.type: voice
comms.channels.1.type: radio
comms.channels.1.bandwidth: 1024
comms.channels.max.platoon: 1
)",
              "KAConnectOK");
  return c;
}

template <typename A>
struct Harness {
  explicit Harness(EntityId id, std::string mode = "centre", int brigades = 2) : id(id) {
    ctx->settings.mode = mode;
    ctx->settings.planner = "greedy";
    ctx->settings.assignment_timeout = 3;
    link = InMemoryLink::create(io);
    agent = std::make_unique<A>(link, ctx, nullptr, 1);
    world = chain_world(brigades);
    for (const auto& e : world) table.insert(e);
    codec = RadioCodec(table);
  }
  void run() {
    io.restart();
    io.poll();
  }
  void connect(const Config& config = kernel_config()) {
    agent->start();
    run();
    link->take_sent();
    link->deliver(KAConnectOK{1, id, world, config});
    run();
  }
  std::vector<Message> sense(int t, ChangeSet cs = {}, std::vector<AKSpeak> hearing = {}) {
    link->take_sent();
    link->deliver(KASense{id, t, std::move(cs), std::move(hearing)});
    run();
    return link->take_sent();
  }
  EntityId id;
  boost::asio::io_context io;
  std::shared_ptr<TeamContext> ctx = std::make_shared<TeamContext>();
  std::shared_ptr<InMemoryLink> link;
  std::unique_ptr<A> agent;
  std::vector<Entity> world;
  EntityTable table;
  RadioCodec codec;
};

int actions_in(const std::vector<Message>& ms) {
  int n = 0;
  for (const auto& m : ms) n += is_action_command(m) ? 1 : 0;
  return n;
}

TEST(FireBrigadeAgent, NothingBeforeIgnoreUntilThenOneStampedActionPerCycle) {
  Harness<FireBrigadeAgent> h(301);
  h.agent->start();
  h.run();
  ASSERT_EQ(h.link->sent().size(), 1u);
  const auto& c = std::get<AKConnect>(h.link->sent()[0]);
  EXPECT_EQ(c.requested_entity_types, std::vector<std::int32_t>{urn::entity::kFireBrigade});
  h.link->take_sent();
  h.link->deliver(KAConnectOK{1, 301, h.world, kernel_config()});
  h.run();
  ASSERT_EQ(h.link->sent().size(), 1u);
  EXPECT_EQ(std::get<AKAcknowledge>(h.link->sent()[0]).agent_id, 301);
  EXPECT_TRUE(h.sense(1).empty());
  EXPECT_TRUE(h.sense(2).empty());
  for (int t = 3; t <= 8; ++t) {
    ChangeSet cs;
    cs.changes = {see_self(301, 1, 0, 0, 15000), see_building(102, 1)};
    const auto out = h.sense(t, cs);
    ASSERT_FALSE(out.empty()) << "cycle " << t;
    EXPECT_EQ(actions_in(out), 1) << "cycle " << t;
    EXPECT_TRUE(is_action_command(out.back())) << "the action closes the cycle's commands";
    int subscribes = 0;
    for (const auto& m : out) {
      EXPECT_EQ(agent_id_of(m), std::optional<EntityId>(301));
      EXPECT_EQ(time_of(m), std::optional<std::int32_t>(t));
      if (const auto* s = std::get_if<AKSubscribe>(&m)) {
        ++subscribes;
        EXPECT_EQ(s->channels, std::vector<std::int32_t>{1});
      }
      if (const auto* x = std::get_if<AKExtinguish>(&m)) {
        EXPECT_EQ(x->target, 102);
        EXPECT_EQ(x->water, 3000);
      }
    }
    EXPECT_EQ(subscribes, t == 3 ? 1 : 0) << "subscribe once, at ignore-until";
  }
}

TEST(FireBrigadeAgent, FollowsStationAssignmentsAndIgnoresForgedOrGarbledRadio) {
  Harness<FireBrigadeAgent> h(301);
  h.connect();
  // The brigade keeps to road 1 but its position changes by 3 m a cycle: its moves make progress (a brigade
  // that does not budge after a move takes the next area for blocked, see FireExecutor's tests).
  auto at = [](int t) {
    ChangeSet c;
    c.changes = {see_self(301, 1, (t % 2) * 3000, 0, 15000)};
    return c;
  };
  h.sense(3, at(3));
  // A forged assignment from a brigade, an empty message and random bytes: all ignored.
  const Bytes forged = h.codec.encode(AssignmentMessage{3, {{301, 106}}}, 100);
  std::vector<AKSpeak> noise = {AKSpeak{302, 3, 1, forged}, AKSpeak{400, 3, 1, {}},
                                AKSpeak{400, 3, 1, {0x11, 0x22}}};
  auto out = h.sense(4, at(4), noise);
  EXPECT_EQ(actions_in(out), 1);
  EXPECT_EQ(h.agent->assigned_cycles(), 0);
  // The station's assignment is followed: target 105 is 81 m away → the brigade moves towards it.
  const Bytes real = h.codec.encode(AssignmentMessage{4, {{301, 105}, {302, 0}}}, 100);
  out = h.sense(5, at(5), {AKSpeak{400, 4, 1, real}});
  EXPECT_EQ(h.agent->assigned_cycles(), 1);
  const AKMove* mv = nullptr;
  for (const auto& m : out) {
    if (std::holds_alternative<AKMove>(m)) mv = &std::get<AKMove>(m);
  }
  ASSERT_NE(mv, nullptr);
  ASSERT_FALSE(mv->path.empty());
  EXPECT_EQ(mv->path.front(), 1);
  EXPECT_GE(mv->path.back(), 3);  // a road from which 105 is within range
  // No newer assignment: followed for the timeout (3 cycles after its time 4), then the brigade falls back.
  const int before = h.agent->fallback_cycles();
  h.sense(6, at(6));
  h.sense(7, at(7));
  EXPECT_EQ(h.agent->assigned_cycles(), 3);
  h.sense(8, at(8));
  h.sense(9, at(9));
  EXPECT_EQ(h.agent->fallback_cycles(), before + 2);
}

TEST(FireBrigadeAgent, DecentralisedBrigadesShareReportsAndPlanForTheTeam) {
  Harness<FireBrigadeAgent> h(302, "decentralised");
  h.connect();
  auto at = [](int t) {
    ChangeSet c;
    c.changes = {see_self(302, 2, 20000 + (t % 2) * 3000, 0, 15000)};
    return c;
  };
  h.sense(3, at(3));
  // 301 reports a fire at 106 that 302 cannot see: 302's model takes it, and the plan sends 302 there.
  const Bytes report = h.codec.encode(ReportMessage{3, 1, 15000, {{106, 1, 0}}}, 100);
  const auto out = h.sense(4, at(4), {AKSpeak{301, 3, 1, report}});
  ASSERT_EQ(actions_in(out), 1);
  EXPECT_EQ(h.agent->fallback_cycles(), 0);
  ASSERT_TRUE(h.agent->finished() == false);
  bool moved = false;
  for (const auto& m : out) moved |= std::holds_alternative<AKMove>(m);
  EXPECT_TRUE(moved);
  // Its own report goes out on radio and decodes.
  bool spoke = false;
  for (const auto& m : out) {
    if (const auto* s = std::get_if<AKSpeak>(&m)) {
      spoke = true;
      EXPECT_TRUE(h.codec.decode(s->message).has_value());
    }
  }
  EXPECT_TRUE(spoke);
}

TEST(FireBrigadeAgent, ABuriedBrigadeRestsWithoutPlanningAndPlansAgainOnceFree) {
  Harness<FireBrigadeAgent> h(301);  // centre mode, no assignment heard: a free brigade would plan itself
  h.connect();
  auto at = [](int t, int buriedness) {
    ChangeSet c;
    EntityChange self = see_self(301, 1, (t % 2) * 3000, 0, 15000);
    self.properties.push_back(Property{urn::prop::kBuriedness, buriedness});
    c.changes = {self, see_building(102, 1)};
    return c;
  };
  for (int t = 3; t <= 5; ++t) {
    const auto out = h.sense(t, at(t, 30));
    ASSERT_EQ(actions_in(out), 1) << "cycle " << t;
    EXPECT_TRUE(std::holds_alternative<AKRest>(out.back())) << "cycle " << t;
  }
  EXPECT_EQ(h.agent->fallback_cycles(), 0) << "no plan while buried";
  // Dug out: its own plan covers it again and sends it onto the fire it sees.
  const auto out = h.sense(6, at(6, 0));
  ASSERT_EQ(actions_in(out), 1);
  const auto* x = std::get_if<AKExtinguish>(&out.back());
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->target, 102);
}

TEST(FireBrigadeAgent, TrappedInABlockadeWithNothingInRangeItIsOutOfPlayAndSaysSo) {
  Harness<FireBrigadeAgent> h(301);  // on road 1 at (0, 0); the extinguish range is 50 m
  h.connect();
  const auto at = [](int t, EntityId fire) {
    ChangeSet c = testing::blockade_around(1, 901, 0, 0);
    c.changes.push_back(see_self(301, 1, 0, 0, 15000));
    c.changes.push_back(see_building(fire, 1));
    return c;
  };
  const auto report_in = [&](const std::vector<Message>& out) -> std::optional<ReportMessage> {
    for (const auto& m : out) {
      if (const auto* s = std::get_if<AKSpeak>(&m)) {
        if (const auto d = h.codec.decode(s->message)) {
          if (const auto* r = std::get_if<ReportMessage>(&*d)) return *r;
        }
      }
    }
    return std::nullopt;
  };
  // 106 burns 101 m away: out of reach for good. It rests without planning and its report says so.
  for (int t = 3; t <= 4; ++t) {
    const auto out = h.sense(t, at(t, 106));
    ASSERT_EQ(actions_in(out), 1) << "cycle " << t;
    bool rested = false;
    for (const auto& m : out) rested |= std::holds_alternative<AKRest>(m);
    EXPECT_TRUE(rested) << "cycle " << t;
    const auto r = report_in(out);
    ASSERT_TRUE(r.has_value()) << "cycle " << t;
    EXPECT_TRUE(r->out_of_play);
    EXPECT_FALSE(r->immobile);
  }
  EXPECT_EQ(h.agent->fallback_cycles(), 0) << "no plan while out of play";
  // 102 catches fire 25 m away: in play again, it plans and sprays it, and says it is back.
  const auto out = h.sense(5, at(5, 102));
  const AKExtinguish* x = nullptr;
  for (const auto& m : out) {
    if (const auto* e = std::get_if<AKExtinguish>(&m)) x = e;
  }
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->target, 102);
  const auto r = report_in(out);
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->out_of_play);
}

TEST(FireBrigadeAgent, OnAChannelTooNarrowForEveryoneEachCycleTheBrigadesTakeTurns) {
  Config narrow = kernel_config();
  narrow.set("comms.channels.1.bandwidth", "20");  // two brigades: 10 bytes each, less than one fire's report
  for (const EntityId self : {301, 302}) {
    Harness<FireBrigadeAgent> h(self, "decentralised");
    h.connect(narrow);
    std::vector<int> spoke_at;
    for (int t = 3; t <= 8; ++t) {
      ChangeSet cs;
      cs.changes = {see_self(self, self == 301 ? 1 : 2, (t % 2) * 3000, 0, 15000), see_building(104, 1)};
      const auto out = h.sense(t, cs);
      ASSERT_EQ(actions_in(out), 1) << "cycle " << t;
      for (const auto& m : out) {
        const auto* s = std::get_if<AKSpeak>(&m);
        if (s == nullptr) continue;
        spoke_at.push_back(t);
        EXPECT_LE(s->message.size(), 20u);
        const auto back = h.codec.decode(s->message);
        ASSERT_TRUE(back.has_value());
        ASSERT_EQ(std::get<ReportMessage>(*back).fires.size(), 1u) << "a turn is wide enough for the fire";
        EXPECT_EQ(std::get<ReportMessage>(*back).fires[0].building, 104);
      }
    }
    // The first brigade (ascending ids) speaks in even cycles, the second in odd ones.
    EXPECT_EQ(spoke_at, self == 301 ? std::vector<int>({4, 6, 8}) : std::vector<int>({3, 5, 7}));
  }
}

TEST(FireBrigadeAgent, SessionEnds) {
  {
    Harness<FireBrigadeAgent> h(301);
    h.agent->start();
    h.run();
    h.link->deliver(KAConnectError{1, "No more agents"});
    h.run();
    ASSERT_TRUE(h.agent->finished());
    EXPECT_EQ(h.agent->exit().end, AgentEnd::kNoMoreAgents);
    EXPECT_NE(h.agent->exit().reason.find("No more agents"), std::string::npos);
  }
  {
    Harness<FireBrigadeAgent> h(301);
    h.connect();
    h.sense(3);
    // A frame with a valid length and a body that is not a MessageProto: the agent stops.
    h.link->deliver_bytes(Bytes{0, 0, 0, 4, 0xFF, 0xFF, 0xFF, 0xFF});
    h.run();
    ASSERT_TRUE(h.agent->finished());
    EXPECT_EQ(h.agent->exit().end, AgentEnd::kGarbage);
    EXPECT_EQ(h.agent->exit().cycle, 3);
  }
  {
    Harness<FireBrigadeAgent> h(301);
    h.connect();
    h.sense(3);
    h.link->deliver_eof();
    h.run();
    EXPECT_EQ(h.agent->exit().end, AgentEnd::kKernelGone);
  }
  {
    Harness<FireBrigadeAgent> h(301);
    h.connect();
    h.sense(3);
    h.link->deliver(Shutdown{});
    h.run();
    EXPECT_EQ(h.agent->exit().end, AgentEnd::kShutdown);
  }
}

TEST(FireStationAgent, MergesReportsAndSpeaksAssignments) {
  Harness<FireStationAgent> h(400);
  h.connect();
  EXPECT_TRUE(h.sense(2).empty());
  h.sense(3);
  const Bytes report = h.codec.encode(ReportMessage{3, 2, 15000, {{103, 1, 0}}}, 100);
  const auto out = h.sense(4, {}, {AKSpeak{301, 3, 1, report}});
  ASSERT_EQ(actions_in(out), 1);
  EXPECT_TRUE(std::holds_alternative<AKRest>(out.back()));
  EXPECT_EQ(h.agent->reports_heard(), 1);
  const AKSpeak* speak = nullptr;
  for (const auto& m : out) {
    if (std::holds_alternative<AKSpeak>(m)) speak = &std::get<AKSpeak>(m);
  }
  ASSERT_NE(speak, nullptr);
  const auto msg = h.codec.decode(speak->message);
  ASSERT_TRUE(msg.has_value());
  const auto& a = std::get<AssignmentMessage>(*msg);
  EXPECT_EQ(a.time, 4);
  bool someone_on_103 = false;
  for (const auto& x : a.assignments) someone_on_103 |= x.target == 103;
  EXPECT_TRUE(someone_on_103);
}

TEST(FireStationAgent, DecentralisedStationOnlyRestsAndDoesNotListen) {
  Harness<FireStationAgent> h(400, "decentralised");
  h.connect();
  const Bytes report = h.codec.encode(ReportMessage{3, 2, 15000, {{103, 1, 0}}}, 100);
  const auto out = h.sense(3, {}, {AKSpeak{301, 3, 1, report}});
  ASSERT_EQ(out.size(), 1u) << "no Subscribe, no Speak";
  EXPECT_TRUE(std::holds_alternative<AKRest>(out.front()));
  EXPECT_EQ(h.agent->assignments_sent(), 0);
}

TEST(TeamPlanner, TheTeamsHorizonCapAppliesUnlessThePlannersOwnIsSet) {
  WorldModel w(301, chain_world(2));
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;  // spatap_ext
  s.horizon_cap = 7;
  EXPECT_EQ(TeamPlanner(graph, s, FireRules{}).planner_params().get_int("horizon_cap"), 7);
  s.params = {{"horizon_cap", "9"}};  // team.planner-params wins
  EXPECT_EQ(TeamPlanner(graph, s, FireRules{}).planner_params().get_int("horizon_cap"), 9);
  s.params.clear();
  s.horizon_cap = 0;  // the planner's own
  EXPECT_EQ(TeamPlanner(graph, s, FireRules{}).planner_params().get_int("horizon_cap"), 100);
  s.planner = "greedy";  // a planner without the parameter is left as it is
  s.horizon_cap = 7;
  EXPECT_FALSE(TeamPlanner(graph, s, FireRules{}).planner_params().has("horizon_cap"));
  // The team's default is 50.
  EXPECT_EQ(AgentSettings{}.horizon_cap, 50);
}

TEST(TeamPlanner, FiniteWaterGoesWhereItSavesTheMostArea) {
  // No refuge: the 2 brigades' 12000 water cannot cover every fire; the big ones (more area per water) win.
  auto entities = chain_world(2, /*refuge=*/false, true, 6000);
  WorldModel w(301, entities);
  ChangeSet cs;
  for (EntityId b = 101; b <= 106; ++b) cs.changes.push_back(see_building(b, 1));
  w.apply_sense(3, cs);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;
  s.planner = "greedy";
  TeamPlanner tp(graph, s, FireRules{});
  std::vector<EntityId> order;
  int left = 0;
  const planner::State st = tp.build_state(w, {301, 302}, order, left);
  EXPECT_EQ(order, (std::vector<EntityId>{301, 302}));
  EXPECT_GT(left, 0);
  EXPECT_TRUE(st.is_burning(graph->index_of(106)));
  EXPECT_FALSE(st.is_burning(graph->index_of(101)));
  double need = 0;
  for (const int v : st.burning_vertices()) need += st.need(v);
  EXPECT_LE(need, 12000.0);
  // With a refuge every known fire is planned.
  WorldModel w2(301, chain_world(2, true, true, 6000));
  w2.apply_sense(3, cs);
  auto graph2 = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w2.table()));
  TeamPlanner tp2(graph2, s, FireRules{});
  const planner::State st2 = tp2.build_state(w2, {301, 302}, order, left);
  EXPECT_EQ(left, 0);
  EXPECT_EQ(st2.burning_vertices().size(), 6u);
  const TeamPlan p = tp2.plan(w2, {301, 302}, planner::Deadline::in(std::chrono::milliseconds(50)));
  EXPECT_NE(p.target_of(301), 0);
}

// A planner that carries an allocation over (dsa_distributed) gets every brigade's last said fire in its
// state: the own one noted last cycle, a team mate's heard; one said too long ago, or never, is -1. Other
// planners get none, and the brigades of such a team say nothing.
TEST(TeamPlanner, SaidTargetsBecomeTheStatesCommitmentsForADistributedPlanner) {
  auto entities = chain_world(3);
  WorldModel w(301, entities);
  ChangeSet cs;
  cs.changes = {see_building(103, 1), see_building(105, 1)};
  w.apply_sense(3, cs);
  w.note_own_target(105);
  w.apply_teammate(302, TeammateReport{3, 2, 15000, false, {}, {}, false, true, 103}, 3);
  w.apply_teammate(303, TeammateReport{0, 3, 15000, false, {}, {}, false, true, 105}, 3);
  w.apply_sense(4, ChangeSet{});
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;
  s.planner = "dsa_distributed";
  TeamPlanner tp(graph, s, FireRules{});
  EXPECT_TRUE(tp.reads_commitments());
  std::vector<EntityId> order;
  int left = 0;
  planner::State st = tp.build_state(w, {301, 302, 303}, order, left);
  ASSERT_EQ(order, (std::vector<EntityId>{301, 302, 303}));
  EXPECT_EQ(st.agent_commitment, (std::vector<int>{graph->index_of(105), graph->index_of(103), -1}));
  w.apply_sense(8, ChangeSet{});
  st = tp.build_state(w, {301, 302, 303}, order, left);
  EXPECT_EQ(st.agent_commitment, (std::vector<int>{-1, -1, -1}));  // all said more than 3 cycles ago
  s.planner = "dsa";
  TeamPlanner plain(graph, s, FireRules{});
  EXPECT_FALSE(plain.reads_commitments());
  EXPECT_TRUE(plain.build_state(w, {301, 302, 303}, order, left).agent_commitment.empty());
}

TEST(TeamPlanner, CommonKnowledgeGivesBrigadesThatDifferOnlyInTheirOwnFreshSightsOneState) {
  // Cycle 3: brigade 301 (road 1) sees 103 burning at 300 degrees and reports it with its position; 302
  // (road 2) reports its position. Cycle 4: both reports are heard (each its own back too); 301 has moved to
  // road 3 and sees 103 again (age 0), 302 knows 103 from the report (age 1, so a lower confidence).
  auto entities = chain_world(2, /*refuge=*/true, true, 15000);
  WorldModel w1(301, entities);
  WorldModel w2(302, entities);
  EntityChange hot = see_building(103, 1);
  hot.properties[1] = Property{urn::prop::kTemperature, 300};
  ChangeSet at3;
  at3.changes = {hot};
  w1.apply_sense(3, at3);
  w2.apply_sense(3, {});
  const TeammateReport from301{3, 1, 15000, false, {{103, 1, 3, 300}}, {}};
  const TeammateReport from302{3, 2, 15000, false, {}, {}};
  ChangeSet at4;
  at4.changes = {hot, see_self(301, 3, 40000, 0, 15000)};
  w1.apply_sense(4, at4);
  w2.apply_sense(4, {});
  w1.apply_teammate(302, from302, 4);
  w1.apply_own_report(from301, 4);
  w2.apply_teammate(301, from301, 4);
  w2.apply_own_report(from302, 4);
  ASSERT_EQ(w1.brigade(301)->heard_position, 1);
  ASSERT_EQ(w1.brigade(301)->heard_at, 3);
  EXPECT_EQ(w1.brigade(302)->heard_position, 2);
  EXPECT_LT(w2.confidence(103), w1.confidence(103));
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w1.table()));
  auto state_of = [&](const WorldModel& w, bool common) {
    TeamPlannerSettings s;
    s.planner = "greedy";
    s.common_knowledge = common;
    TeamPlanner tp(graph, s, FireRules{});
    std::vector<EntityId> order;
    int left = 0;
    return tp.build_state(w, {301, 302}, order, left);
  };
  // Each from its own knowledge: 301 where it is now, 103 at a higher confidence for 301.
  const planner::State own1 = state_of(w1, false), own2 = state_of(w2, false);
  EXPECT_NE(own1.agent_vertex, own2.agent_vertex);
  EXPECT_EQ(own1.agent_vertex[0], graph->index_of(3));
  const int v103 = graph->index_of(103);
  EXPECT_NE(own1.fire_weight[static_cast<std::size_t>(v103)], own2.fire_weight[static_cast<std::size_t>(v103)]);
  // From what the team knows alike: the same state, 301 where its report put it.
  const planner::State c1 = state_of(w1, true), c2 = state_of(w2, true);
  EXPECT_EQ(c1.agent_vertex, c2.agent_vertex);
  EXPECT_EQ(c1.agent_vertex[0], graph->index_of(1));
  EXPECT_EQ(c1.burning, c2.burning);
  EXPECT_TRUE(c1.is_burning(v103));
  EXPECT_EQ(c1.fire_weight, c2.fire_weight);
  EXPECT_EQ(c1.water_need, c2.water_need);
  // 103 as reported at cycle 3 (what 302 knows), its need in steps of 2^(1/8): within 4.5 % of that estimate.
  EXPECT_NEAR(c1.need(v103), own2.need(v103), 0.045 * own2.need(v103));
  EXPECT_NE(own1.need(v103), own2.need(v103));
  // A fire only 301 has seen (not reported yet) is planned by 301 as it knows it.
  ChangeSet at5;
  at5.changes = {see_building(105, 1)};
  w1.apply_sense(5, at5);
  EXPECT_TRUE(state_of(w1, true).is_burning(graph->index_of(105)));
  EXPECT_EQ(w1.common_fieryness(105), 1);
  EXPECT_EQ(w1.common_fieryness(103), 1);
}

TEST(TeamPlanner, FromCommonKnowledgeABrigadeStaysOnWhatTheTeamHeardItSpray) {
  // 101 (100 m²) and 106 (600 m²) burn; brigades 301 and 302 stand on roads 1 and 2. At cycle 4 brigade 302
  // sprayed 101 and said so: from common knowledge every planner keeps 302 on 101 at cycle 5 (the commitment
  // is what the team heard, not a planner's own history), and two fresh planners of two brigades agree.
  auto entities = chain_world(2, /*refuge=*/true, true, 15000);
  ChangeSet fires;
  fires.changes = {see_building(101, 1), see_building(106, 1)};
  auto make_world = [&](EntityId self) {
    auto w = std::make_unique<WorldModel>(self, entities);
    w->apply_sense(4, fires);
    TeammateReport r{4, 2, 14000, false, {{101, 1, 4, 100}, {106, 1, 4, 100}}, Spray{101, 1000}};
    if (self == 302) {
      w->note_own_spray(Spray{101, 1000});  // its own spray of cycle 4, known at once
      w->apply_sense(5, fires);
      w->apply_own_report(r, 5);
    } else {
      w->apply_sense(5, fires);
      w->apply_teammate(302, r, 5);
    }
    return w;
  };
  const auto w301 = make_world(301);
  const auto w302 = make_world(302);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w301->table()));
  TeamPlannerSettings s;
  s.planner = "greedy";
  s.common_knowledge = true;
  TeamPlanner a(graph, s, FireRules{}), b(graph, s, FireRules{});
  const TeamPlan pa = a.plan(*w301, {301, 302}, planner::Deadline::never());
  const TeamPlan pb = b.plan(*w302, {301, 302}, planner::Deadline::never());
  EXPECT_EQ(pa.target_of(302), 101);
  EXPECT_EQ(pa.targets, pb.targets);
  // The heard commitment alone (own knowledge otherwise) keeps 302 on 101 too.
  TeamPlannerSettings heard = s;
  heard.common_knowledge = false;
  heard.heard_commitment = true;
  TeamPlanner h(graph, heard, FireRules{});
  EXPECT_EQ(h.plan(*w301, {301, 302}, planner::Deadline::never()).target_of(302), 101);
  // Without a heard spray the plan alone decides: 302 goes to the big fire.
  s.common_knowledge = false;
  TeamPlanner c(graph, s, FireRules{});
  WorldModel quiet(301, entities);
  quiet.apply_sense(5, fires);
  EXPECT_EQ(c.plan(quiet, {301, 302}, planner::Deadline::never()).target_of(302), 106);
}

TEST(TeamPlanner, WaterNeedGrowsWithAreaAndTemperatureAndHopelessFiresAreLeftAlone) {
  auto entities = chain_world(2, /*refuge=*/false, true, 15000);
  WorldModel w(301, entities);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;
  s.planner = "greedy";
  TeamPlanner tp(graph, s, FireRules{});
  KnownFire young{106, 1, 0, 0, 1.0, 100, 0};  // 600 m² at 100 degrees
  KnownFire hot = young;
  hot.temperature = 400;
  EXPECT_NEAR(tp.water_need(w, young), 0.18 * 600 * 100, 1e-6);
  EXPECT_NEAR(tp.water_need(w, hot), 0.18 * 600 * 400, 1e-6);
  KnownFire small{101, 1, 0, 0, 1.0, 100, 0};
  EXPECT_EQ(tp.water_need(w, small), 3000.0);  // never below one spray
  KnownFire unseen{106, 1, 0, 4, 1.0, -1, 0};  // temperature unknown: estimated from 4 cycles of burning
  EXPECT_NEAR(tp.water_need(w, unseen), 0.18 * 600 * (100 + 4 * 25), 1e-6);
  // Two brigades deliver 6000 a cycle: 106 at 400 degrees needs 43200 > 2 x 6000, so it is left alone and the
  // water goes to 101.
  ChangeSet cs;
  EntityChange c106 = see_building(106, 1);
  c106.properties[1] = Property{urn::prop::kTemperature, 400};
  cs.changes = {c106, see_building(101, 1)};
  w.apply_sense(3, cs);
  std::vector<EntityId> order;
  int left = 0, hopeless = 0;
  const planner::State st = tp.build_state(w, {301, 302}, order, left, &hopeless);
  EXPECT_EQ(hopeless, 1);
  EXPECT_FALSE(st.is_burning(graph->index_of(106)));
  EXPECT_TRUE(st.is_burning(graph->index_of(101)));
}

TEST(TeamPlanner, WaterSinceIsThePerCycleSumOfTheLargerOfHeardAndOwnWater) {
  // 301 stands 15 m from 101 and sees it burning every cycle, so every plan books its spray onto 101 (cycles
  // 3, 4, 6, 7); team mate 302 reports sprays onto 101 of its own in cycles 4, 5 and 7, of other sizes.
  auto entities = chain_world(2, /*refuge=*/false, true, 15000);
  WorldModel w(301, entities);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;
  s.planner = "greedy";
  TeamPlanner tp(graph, s, FireRules{});
  const std::map<int, int> heard = {{4, 1000}, {5, 2500}, {7, 9000}};
  for (int t = 3; t <= 8; ++t) {
    ChangeSet cs;
    cs.changes = {see_building(101, 1)};
    w.apply_sense(t, cs);
    if (const auto it = heard.find(t - 1); it != heard.end()) {
      w.apply_teammate(302, TeammateReport{t - 1, 2, 14000, false, {}, Spray{101, it->second}}, t);
    }
    if (t != 5 && t != 8) (void)tp.plan(w, {301, 302}, planner::Deadline::never());
  }
  // Both sources hold water, in some cycles both (4: own 3000 or more against 1000 heard; 7: 9000 heard).
  ASSERT_GT(tp.water_sent(101, 3, 4), 0.0);
  ASSERT_GT(tp.water_sent(101, 4, 5), 1000.0);
  ASSERT_EQ(tp.water_sent(101, 5, 6), 0.0);
  ASSERT_EQ(w.sprays().water(101, 7, 8), 9000.0);
  ASSERT_LT(tp.water_sent(101, 7, 8), 9000.0);
  for (int from = 0; from <= 9; ++from) {
    for (int to = from; to <= 9; ++to) {
      double with_own = 0, heard_only = 0;
      for (int c = from; c < to; ++c) {
        const double h = w.sprays().water(101, c, c + 1);
        with_own += std::max(h, tp.water_sent(101, c, c + 1));
        heard_only += h;
      }
      EXPECT_EQ(tp.water_since(w, 101, from, to, false), with_own) << from << ".." << to;
      EXPECT_EQ(tp.water_since(w, 101, from, to, true), heard_only) << from << ".." << to;
    }
  }
  EXPECT_EQ(tp.water_since(w, 106, 0, 9, false), 0.0);  // a building nobody sprayed
}

namespace {

/// Brigade 301's chain world (two brigades, no refuge) in cycle 3, seeing building 101 burning: 100 m² at 100
/// degrees, 15 m from 301 (one spray of 3000 puts it out); and its planning graph.
struct Fire101Seen {
  static ChangeSet sighting() {
    ChangeSet cs;
    cs.changes = {see_building(101, 1)};
    return cs;
  }
  Fire101Seen() : w(301, chain_world(2, /*refuge=*/false, true, 15000)) {
    w.apply_sense(3, sighting());
    graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  }
  WorldModel w;
  std::shared_ptr<const map::PlanningGraph> graph;
};

}  // namespace

TEST(TeamPlanner, AFireTheSentWaterCoversIsPresumedOutUntilSeenBurningAgain) {
  Fire101Seen f;
  WorldModel& w = f.w;
  const auto& graph = f.graph;
  TeamPlannerSettings s;
  s.planner = "greedy";
  TeamPlanner tp(graph, s, FireRules{});
  const auto deadline = [] { return planner::Deadline::in(std::chrono::milliseconds(50)); };
  const TeamPlan p3 = tp.plan(w, {301, 302}, deadline());
  ASSERT_EQ(p3.target_of(301), 101);  // both brigades stand within 50 m: each spray is booked
  EXPECT_EQ(p3.fires, 1);
  // Booked is what the sized shots carry: each crew member's shot as shot_for sizes it, well below the two
  // full shots of 3000 (the need of a 100 m² fire at 100 degrees is far less).
  const bool both = p3.target_of(302) == 101;
  const TeamTargets t3(p3.targets.begin(), p3.targets.end());
  const double booked =
      tp.shot_for(w, 301, 101, &t3, 3000) + (both ? tp.shot_for(w, 302, 101, &t3, 3000) : 0);
  EXPECT_LT(booked, 3000.0);
  EXPECT_GE(booked, s.shot_min);
  EXPECT_DOUBLE_EQ(tp.water_sent(101, 3, 4), booked);
  EXPECT_DOUBLE_EQ(tp.water_sent(101, 4, 5), 0.0);
  // Replanning in the same cycle books afresh instead of adding the same sprays twice, and this cycle's own
  // sprays (not yet made) do not count against the fire.
  const TeamPlan again = tp.plan(w, {301, 302}, deadline());
  EXPECT_EQ(again.target_of(301), 101);
  EXPECT_DOUBLE_EQ(tp.water_sent(101, 3, 4), booked);
  // Cycle 4: nobody has seen 101 since the spray; the 3000 sent cover its need, so it is not planned for.
  w.apply_sense(4, ChangeSet{});
  ASSERT_EQ(w.fires(0.0).size(), 1u);  // the world model still believes it burns
  const TeamPlan p4 = tp.plan(w, {301, 302}, deadline());
  EXPECT_EQ(p4.fires, 0);
  EXPECT_EQ(p4.fires_presumed_out, 1);
  EXPECT_EQ(p4.target_of(301), 0);
  // Cycle 5: seen burning after the water landed: it is planned for again, with its whole need.
  w.apply_sense(5, Fire101Seen::sighting());
  const TeamPlan p5 = tp.plan(w, {301, 302}, deadline());
  EXPECT_EQ(p5.fires, 1);
  EXPECT_EQ(p5.fires_presumed_out, 0);
  EXPECT_EQ(p5.target_of(301), 101);
}

TEST(TeamPlanner, FullShotsAreBookedWhenSizingIsOffOrBookingFull) {
  // The same fire as above: without sizing (water.shot full), or with water.book-shots false, each crew
  // member in range is booked a full shot, min(tank, max-sum).
  for (const bool size : {false, true}) {
    Fire101Seen f;
    const WorldModel& w = f.w;
    TeamPlannerSettings s;
    s.planner = "greedy";
    s.size_shots = size;
    s.book_shots = !size;  // sizing on but booking full, or sizing off (booking then has nothing to size)
    TeamPlanner tp(f.graph, s, FireRules{});
    const TeamPlan p = tp.plan(w, {301, 302}, planner::Deadline::in(std::chrono::milliseconds(50)));
    ASSERT_EQ(p.target_of(301), 101);
    const TeamTargets targets(p.targets.begin(), p.targets.end());
    EXPECT_DOUBLE_EQ(tp.water_sent(101, 3, 4), 3000.0 * ((p.target_of(302) == 101) ? 2 : 1)) << size;
    // The sprays themselves stay sized when only the booking is full.
    if (size) {
      EXPECT_LT(tp.shot_for(w, 301, 101, &targets, 3000), 3000);
    } else {
      EXPECT_EQ(tp.shot_for(w, 301, 101, &targets, 3000), 3000);
    }
  }
}

namespace {

/// Building `b` seen burning (fieryness 1) at `temperature` degrees.
EntityChange see_hot(EntityId b, int temperature) {
  EntityChange c = see_building(b, 1);
  c.properties.back() = Property{urn::prop::kTemperature, temperature};
  return c;
}

/// The chain world seen by brigade 301 in cycle 3 with building 102 (200 m², wood unless `code`) burning at
/// `temperature`; `sprays[i]` units heard sprayed onto it by team mate 302 in cycle 3 + i, the world moved on
/// to the cycle after the last. Returns 102 as the world now knows it.
KnownFire hot_fire_after(WorldModel& w, int temperature, const std::vector<int>& sprays) {
  ChangeSet cs;
  cs.changes = {see_hot(102, temperature)};
  w.apply_sense(3, cs);
  int t = 3;
  for (const int water : sprays) {
    w.apply_sense(t + 1, ChangeSet{});
    w.apply_teammate(302, TeammateReport{t, 2, 15000, false, {}, Spray{102, water}}, t + 1);
    ++t;
  }
  for (const KnownFire& f : w.fires(0.0)) {
    if (f.building == 102) return f;
  }
  return KnownFire{};
}

TeamPlanner model_planner(const WorldModel& w, WaterModel m) {
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;
  s.planner = "greedy";
  s.water_model = m;
  return TeamPlanner(graph, s, FireRules{});
}

}  // namespace

TEST(TeamPlanner, TheResqModelNeedsWhatTakesAFreshFireBelowIgnitionInTheComingStep) {
  WorldModel w(301, chain_world(2, /*refuge=*/false, true, 15000));
  const KnownFire f = hot_fire_after(w, 150, {});
  ASSERT_EQ(f.building, 102);
  ASSERT_EQ(f.temperature, 150);
  const TeamPlanner resq = model_planner(w, WaterModel::kResq);
  const FireNeed n = resq.need_now(w, f, false);
  EXPECT_FALSE(n.presumed_out);
  EXPECT_NEAR(n.need, water_to_put_out(Material::kWood, 1, 150, 200), 1e-9);
  EXPECT_GT(n.need, 3000.0);  // more than one brigade's spray
  // The same building of steel needs less: less heat per degree, and it burns more slowly.
  auto steel = chain_world(2, false, true, 15000);
  for (Entity& e : steel) {
    if (e.id() == 102) e.set(urn::prop::kBuildingCode, 1);
  }
  WorldModel ws(301, steel);
  const KnownFire fs = hot_fire_after(ws, 150, {});
  EXPECT_NEAR(model_planner(ws, WaterModel::kResq).need_now(ws, fs, false).need,
              water_to_put_out(Material::kSteel, 1, 150, 200), 1e-9);
  EXPECT_LT(water_to_put_out(Material::kSteel, 1, 150, 200), n.need);
}

TEST(TeamPlanner, TheResqModelKeepsAHotFireThatThinSpraysOnlySlowedPlanned) {
  // 102 at 300 degrees took 3000 a cycle for six cycles: the linear model's sum of sent water passes its
  // need (6 x 3000 >= 0.18 x 200 x (300 + 6 x 25)), so it presumes the fire out; the fire gained more than
  // a third of the water back every cycle, and by resq-fire's physics it still burns.
  WorldModel w(301, chain_world(2, /*refuge=*/false, true, 15000));
  const KnownFire f = hot_fire_after(w, 300, {3000, 3000, 3000, 3000, 3000, 3000});
  ASSERT_EQ(f.building, 102);
  ASSERT_EQ(f.temperature_age, 6);
  EXPECT_TRUE(model_planner(w, WaterModel::kLinear).need_now(w, f, false).presumed_out);
  const FireNeed resq = model_planner(w, WaterModel::kResq).need_now(w, f, false);
  EXPECT_FALSE(resq.presumed_out);
  EXPECT_GT(resq.need, 3000.0);
  // Twice the water a cycle puts it out within three cycles, and the resq model knows it.
  WorldModel w2(301, chain_world(2, false, true, 15000));
  const KnownFire f2 = hot_fire_after(w2, 300, {6000, 6000, 6000});
  EXPECT_TRUE(model_planner(w2, WaterModel::kResq).need_now(w2, f2, false).presumed_out);
  // Heard only from common knowledge, or not counted at all (water.presume-out off): the same sprays.
  EXPECT_TRUE(model_planner(w2, WaterModel::kResq).need_now(w2, f2, true).presumed_out);
}

TEST(TeamPlanner, TheResqModelGrowsAnUnwateredFireByAShareOfItselfNotByFixedDegrees) {
  // Seen at 300 degrees four cycles ago: the linear model adds 4 x 25 degrees; resq-fire's wood grows by a
  // fifth a cycle at that heat, so the need now is a third more than the linear one.
  WorldModel w(301, chain_world(2, /*refuge=*/false, true, 15000));
  const KnownFire f = hot_fire_after(w, 300, {0, 0, 0, 0});
  ASSERT_EQ(f.temperature_age, 4);
  const double linear = model_planner(w, WaterModel::kLinear).need_now(w, f, false).need;
  const double resq = model_planner(w, WaterModel::kResq).need_now(w, f, false).need;
  EXPECT_NEAR(linear, 0.18 * 200 * 400, 1e-6);
  const FireEstimate grown = carry_forward(Material::kWood, 1, 300, 200, {0, 0, 0, 0});
  EXPECT_NEAR(resq, water_to_put_out(Material::kWood, 1, grown.temperature, 200), 1e-6);
  EXPECT_GT(resq, 1.3 * linear);
}

TEST(TeamPlanner, TheAutoModelIsResqWithFiniteWaterAndLinearWhereBrigadesRefill) {
  for (const bool refuge : {false, true}) {
    WorldModel w(301, chain_world(2, refuge, true, 15000));
    const KnownFire f = hot_fire_after(w, 300, {0, 0});
    ASSERT_EQ(f.building, 102);
    const double automatic = model_planner(w, WaterModel::kAuto).need_now(w, f, false).need;
    const double resq = model_planner(w, WaterModel::kResq).need_now(w, f, false).need;
    const double linear = model_planner(w, WaterModel::kLinear).need_now(w, f, false).need;
    ASSERT_NE(resq, linear);
    EXPECT_EQ(automatic, refuge ? linear : resq) << (refuge ? "refuge" : "no refuge");
  }
  EXPECT_EQ(TeamPlannerSettings{}.water_model, WaterModel::kAuto);
}

/// The team state of brigades 301 and 302 (no refuge, `water` each) in cycle 3, with 105 (500 m²) burning at
/// `hot_temperature` and 104 (400 m², 12 m from 105) and 101 (100 m², far from it) at 100 degrees, planned
/// with water.doomed-within `doomed_within_m`.
struct DoomedState {
  bool b104 = false, b101 = false, b105 = false;  // planned for (burning in the state)
  int hopeless = 0, left = 0;
};
DoomedState doomed_state(int water, int hot_temperature, double doomed_within_m) {
  WorldModel w(301, chain_world(2, /*refuge=*/false, true, water));
  ChangeSet cs;
  cs.changes = {see_hot(105, hot_temperature), see_building(104, 1), see_building(101, 1)};
  w.apply_sense(3, cs);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;
  s.planner = "greedy";
  s.doomed_within_m = doomed_within_m;
  TeamPlanner tp(graph, s, FireRules{});
  std::vector<EntityId> order;
  DoomedState d;
  const planner::State st = tp.build_state(w, {301, 302}, order, d.left, &d.hopeless);
  d.b104 = st.is_burning(graph->index_of(104));
  d.b101 = st.is_burning(graph->index_of(101));
  d.b105 = st.is_burning(graph->index_of(105));
  return d;
}

TEST(TeamPlanner, AFireNextToOneTheTeamCannotPutOutLosesTheWaterToAFireThatStaysOut) {
  // Two brigades with 4000 each. 105 at 900 degrees: its need is far beyond two cycles of the team's 6000 a
  // cycle, so it is left to burn. The water covers one of 104 and 101. 104 saves more area per unit of water
  // and is funded, unless a fire next to 105 counts as doomed (water.doomed-within): 105 would light it again.
  for (const double within : {0.0, 15.0, 5.0}) {
    const DoomedState d = doomed_state(4000, 900, within);
    EXPECT_EQ(d.hopeless, 1) << within;
    EXPECT_EQ(d.left, 1) << within;
    // 104 is 12 m from 105: out of a 5 m reach.
    EXPECT_EQ(std::make_pair(d.b104, d.b101),
              within == 15.0 ? std::make_pair(false, true) : std::make_pair(true, false))
        << within;
  }
}

TEST(TeamPlanner, AFireNeedingMoreThanAllTheTeamsWaterDoomsItsNeighboursToo) {
  // Two brigades with 3500 each (7000 in all, 6000 a cycle). 105 at 110 degrees needs about 8300: within two
  // cycles of the team's rate, so not hopeless by water.max-rounds, but more than all the water the team has
  // left, so never funded, and 104 beside it would light again from it.
  for (const double within : {0.0, 15.0}) {
    const DoomedState d = doomed_state(3500, 110, within);
    EXPECT_EQ(d.hopeless, 0) << within;
    EXPECT_FALSE(d.b105) << within;
    EXPECT_EQ(d.left, 2) << within;  // 105, and one of 104 and 101
    EXPECT_EQ(std::make_pair(d.b104, d.b101),
              within == 15.0 ? std::make_pair(false, true) : std::make_pair(true, false))
        << within;
  }
}

TEST(TeamPlanner, AFiresRewardIsWhatPuttingItOutSaves) {
  // 102 (200 m²) an inferno, 105 (500 m²) heating; each has two unburnt neighbours 12 m away (101 and 103:
  // 100 and 300 m²; 104 and 106: 400 and 600 m²).
  WorldModel w(301, chain_world(2));
  ChangeSet cs;
  cs.changes = {see_building(102, 3), see_building(105, 1)};
  w.apply_sense(3, cs);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  const auto value_of = [&](FireReward reward) {
    TeamPlannerSettings s;
    s.planner = "greedy";
    s.fire_reward = reward;
    TeamPlanner tp(graph, s, FireRules{});
    std::vector<EntityId> order;
    int left = 0;
    const planner::State st = tp.build_state(w, {301, 302}, order, left);
    EXPECT_TRUE(st.validate(*graph->world()).empty());
    return std::make_pair(st.value(*graph->world(), graph->index_of(102)),
                          st.value(*graph->world(), graph->index_of(105)));
  };
  // Today's reward: the fire's own area.
  EXPECT_EQ(value_of(FireReward::kArea), std::make_pair(200.0, 500.0));
  // Its area and half its unburnt neighbours'.
  EXPECT_EQ(value_of(FireReward::kThreat), std::make_pair(400.0, 1000.0));
  // The inferno's own area counts a quarter (put out, it is severely damaged), heating three quarters.
  EXPECT_EQ(value_of(FireReward::kSaved), std::make_pair(250.0, 875.0));
  EXPECT_EQ(saved_share(1), 0.75);
  EXPECT_EQ(saved_share(2), 0.5);
  EXPECT_EQ(saved_share(3), 0.25);
  EXPECT_EQ(saved_share(0), 0.75);  // not known: as heating
}

TEST(TeamPlanner, WaterSentOnABigFireLowersItsNeedWithoutDroppingIt) {
  // Building 106: 600 m² at 100 degrees needs 10800; one spray of 3000 from 302 does not cover it.
  auto entities = chain_world(2, /*refuge=*/true, true, 15000);
  entities.back().set(urn::prop::kPosition, EntityId{6});  // 302 on road 6, 15 m from 106
  entities.back().set(urn::prop::kX, 100000);
  WorldModel w(301, entities);
  ChangeSet cs;
  cs.changes = {see_building(106, 1)};
  w.apply_sense(3, cs);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;
  s.planner = "greedy";
  s.hold_thin = false;  // (one brigade's 3000 a cycle is a thin attack on it: see the next test)
  s.water_model = WaterModel::kLinear;  // (the resq model applies the water cycle by cycle: tests above)
  TeamPlanner tp(graph, s, FireRules{});
  std::vector<EntityId> order;
  int left = 0;
  const double full = tp.build_state(w, {301, 302}, order, left).need(graph->index_of(106));
  const TeamPlan p3 = tp.plan(w, {301, 302}, planner::Deadline::in(std::chrono::milliseconds(50)));
  ASSERT_EQ(p3.target_of(302), 106);
  const double sent = tp.water_sent(106, 3, 4);
  EXPECT_GE(sent, 3000.0);
  EXPECT_LT(sent, full);
  w.apply_sense(4, ChangeSet{});
  int presumed = 0;
  const planner::State st = tp.build_state(w, {301, 302}, order, left, nullptr, &presumed);
  EXPECT_EQ(presumed, 0);
  ASSERT_TRUE(st.is_burning(graph->index_of(106)));
  KnownFire f = w.fires(0.0).front();
  EXPECT_NEAR(st.need(graph->index_of(106)), tp.water_need(w, f) - sent, 1e-6);
}

TEST(TeamPlanner, ConcentratedWaterFundsOnlyFiresTheFreeBrigadesCanPutOut) {
  // Three brigades, no refuge (45000 water): 105 (500 m², need 9000) and 106 (600 m², 10800) each need two
  // brigades' water over water.max-rounds = 2 cycles; the water covers both, the brigades only one.
  auto entities = chain_world(3, /*refuge=*/false, true, 15000);
  WorldModel w(301, entities);
  ChangeSet cs;
  cs.changes = {see_building(105, 1), see_building(106, 1)};
  w.apply_sense(3, cs);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  for (const bool concentrate : {false, true}) {
    SCOPED_TRACE(concentrate ? "concentrated" : "as far as the water goes");
    TeamPlannerSettings s;
    s.planner = "greedy";
    s.concentrate = concentrate;
    TeamPlanner tp(graph, s, FireRules{});
    std::vector<EntityId> order;
    int left = 0;
    const planner::State st = tp.build_state(w, {301, 302, 303}, order, left);
    const bool b105 = st.is_burning(graph->index_of(105)), b106 = st.is_burning(graph->index_of(106));
    if (concentrate) {
      EXPECT_NE(b105, b106);  // exactly one
      EXPECT_EQ(left, 1);
    } else {
      EXPECT_TRUE(b105 && b106);
      EXPECT_EQ(left, 0);
    }
  }
}

TEST(TeamPlanner, AThinAttackOnABigFireWaitsForItsCrew) {
  // Building 106: 600 m² at 100 degrees needs 10800 and gains 0.18 x 600 x 25 = 2700 a cycle; with a margin of
  // 1.5 a crew must bring 4050 a cycle.
  for (const int in_range : {1, 2}) {
    SCOPED_TRACE(std::to_string(in_range) + " brigade(s) within reach");
    auto entities = chain_world(2, /*refuge=*/true, true, 15000);
    for (int i = 0; i < in_range; ++i) {  // the last `in_range` brigades stand on road 6, 15 m from 106
      Entity& fb = entities[entities.size() - 1 - static_cast<std::size_t>(i)];
      fb.set(urn::prop::kPosition, EntityId{6});
      fb.set(urn::prop::kX, 100000);
    }
    WorldModel w(301, entities);
    ChangeSet cs;
    cs.changes = {see_building(106, 1)};
    w.apply_sense(3, cs);
    auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
    TeamPlannerSettings s;
    s.planner = "greedy";
    s.hold_thin = true;
    TeamPlanner tp(graph, s, FireRules{});
    TeamPlan p = tp.plan(w, {301, 302}, planner::Deadline::in(std::chrono::milliseconds(50)));
    ASSERT_EQ(p.target_of(302), 106);
    if (in_range == 1) {  // 3000 now would only slow it: held, and no water booked
      EXPECT_EQ(p.held, (std::vector<EntityId>{106}));
      EXPECT_DOUBLE_EQ(tp.water_sent(106, 3, 4), 0.0);
      // Kept to the next cycle, when 301 has come within reach as well: refreshed, the crew sprays.
      ASSERT_EQ(p.target_of(301), 106);
      ChangeSet moved;
      moved.changes = {see_self(301, 6, 100000, 0, 15000)};
      w.apply_sense(4, moved);
      tp.refresh(w, {301, 302}, tp.team_state(w, {301, 302}).state, p);
      EXPECT_TRUE(p.held.empty());
      EXPECT_DOUBLE_EQ(tp.water_sent(106, 4, 5), 6000.0);
    } else {  // 6000 ≥ 4050: the crew sprays
      EXPECT_TRUE(p.held.empty());
      EXPECT_DOUBLE_EQ(tp.water_sent(106, 3, 4), 6000.0);
    }
  }
}

TEST(TeamPlanner, WithFiniteWaterAnEmptyTankDropsOutOfThePlanWhenAsked) {
  // 302's tank is empty. Without a refuge it stays empty: with water.drop-empty the team plans without it.
  // With a refuge it will refill, so it stays in.
  for (const bool refuge : {false, true}) {
    for (const bool drop : {false, true}) {
      SCOPED_TRACE(std::string(refuge ? "refuge" : "no refuge") + (drop ? ", drop empty" : ""));
      WorldModel w(301, chain_world(2, refuge, true, 15000));
      ChangeSet cs;
      cs.changes = {see_self(301, 1, 0, 0, 15000), see_building(104, 1)};
      w.apply_sense(3, cs);
      TeammateReport empty{3, 2, 0, false, {}, {}};
      w.apply_teammate(302, empty, 3);
      auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
      TeamPlannerSettings s;
      s.planner = "greedy";
      s.drop_empty = drop;
      TeamPlanner tp(graph, s, FireRules{});
      const TeamState in = tp.team_state(w, {301, 302});
      const bool dropped = drop && !refuge;
      EXPECT_EQ(in.order, dropped ? std::vector<EntityId>{301} : (std::vector<EntityId>{301, 302}));
      const TeamPlan p = tp.plan(w, in, planner::Deadline::in(std::chrono::milliseconds(50)));
      EXPECT_EQ(p.target_of(301), 104);
      if (dropped) {
        EXPECT_EQ(p.target_of(302), 0);
      }
    }
  }
}

TEST(TeamPlanner, EarlyScoutsSearchWhereNobodyHasLooked) {
  // 301 and 302 stand within 50 m of the fire at 101 (they spray); 303 stands on road 5, 81 m away and 15 m
  // from building 105, which nobody has seen.
  auto entities = chain_world(3, /*refuge=*/false, true, 15000);
  entities.back().set(urn::prop::kPosition, EntityId{5});
  entities.back().set(urn::prop::kX, 80000);
  WorldModel w(301, entities);
  ChangeSet cs;
  cs.changes = {see_building(101, 1)};
  w.apply_sense(3, cs);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  const auto deadline = [] { return planner::Deadline::in(std::chrono::milliseconds(50)); };
  TeamPlannerSettings s;
  s.planner = "greedy";
  s.scouts = 1;
  s.scout_until = 10;
  TeamPlanner tp(graph, s, FireRules{});
  const TeamPlan p = tp.plan(w, {301, 302, 303}, deadline());
  EXPECT_EQ(p.scouts, 1);
  EXPECT_EQ(p.target_of(301), 101);  // in range of its fire: it sprays, it does not scout
  EXPECT_EQ(p.target_of(302), 101);
  ASSERT_EQ(p.targets.count(303), 1u);
  EXPECT_TRUE(p.targets.at(303).empty());
  // No scouts when switched off, after scout_until, or once (nearly) every building has been seen.
  s.scouts = 0;
  EXPECT_EQ(TeamPlanner(graph, s, FireRules{}).plan(w, {301, 302, 303}, deadline()).scouts, 0);
  s.scouts = 1;
  WorldModel late(301, entities);
  late.apply_sense(11, cs);
  EXPECT_EQ(TeamPlanner(graph, s, FireRules{}).plan(late, {301, 302, 303}, deadline()).scouts, 0);
  ChangeSet all = cs;
  for (const EntityId b : w.buildings()) {
    if (b != 101) all.changes.push_back(see_building(b, 0));
  }
  WorldModel seen(301, entities);
  seen.apply_sense(3, all);
  const TeamPlan q = TeamPlanner(graph, s, FireRules{}).plan(seen, {301, 302, 303}, deadline());
  EXPECT_EQ(q.scouts, 0);
  EXPECT_EQ(q.target_of(301), 101);
}

TEST(TeamPlanner, BuriedBrigadesDropOutOfThePlan) {
  auto entities = chain_world(3, true, true, 15000);
  WorldModel w(301, entities);
  ChangeSet cs;
  EntityChange buried;
  buried.id = 302;
  buried.urn = urn::entity::kFireBrigade;
  buried.properties.push_back(Property{urn::prop::kBuriedness, 30});
  cs.changes = {buried, see_building(103, 1)};
  w.apply_sense(3, cs);
  EXPECT_EQ(w.active_brigades(), (std::vector<EntityId>{301, 303}));
  EXPECT_FALSE(w.self_immobile());
  // A report from 303 saying it is buried takes it out too; a later report that it can act brings it back.
  TeammateReport r{3, 3, 15000, true, {}, {}};
  w.apply_teammate(303, r, 4);
  EXPECT_EQ(w.active_brigades(), (std::vector<EntityId>{301}));
  r.time = 4;
  r.immobile = false;
  w.apply_teammate(303, r, 5);
  EXPECT_EQ(w.active_brigades(), (std::vector<EntityId>{301, 303}));
}

TEST(TeamPlanner, BrigadesOutOfPlayDropOutOfThePlanWhileTheySaySo) {
  WorldModel w(301, chain_world(3, true, true, 15000));
  ChangeSet cs;
  cs.changes = {see_self(301, 1, 0, 0, 15000), see_building(103, 1)};
  w.apply_sense(3, cs);
  ASSERT_EQ(w.active_brigades(), (std::vector<EntityId>{301, 302, 303}));
  // 303 reports itself trapped with nothing in range; 301 finds the same of itself.
  TeammateReport r{3, 3, 15000, false, {}, {}, true};
  w.apply_teammate(303, r, 3);
  w.set_self_out_of_play(true);
  EXPECT_TRUE(w.self_out_of_play());
  EXPECT_FALSE(w.self_immobile());
  EXPECT_EQ(w.active_brigades(), (std::vector<EntityId>{302}));
  // Both back in play.
  r.time = 4;
  r.out_of_play = false;
  w.apply_teammate(303, r, 4);
  w.set_self_out_of_play(false);
  EXPECT_EQ(w.active_brigades(), (std::vector<EntityId>{301, 302, 303}));
  // A station's model has no own brigade to take out.
  WorldModel station(400, chain_world(3, true, true, 15000));
  station.set_self_out_of_play(true);
  EXPECT_FALSE(station.self_out_of_play());
  EXPECT_EQ(station.active_brigades(), (std::vector<EntityId>{301, 302, 303}));
}

TEST(CycleBudget, SplitsTheCycleOverThePlanners) {
  // Bounds are taken from clock readings around the calls, so a thread preempted between them (a loaded
  // machine) cannot fail the test: the first planner gets a quarter of the 100 ms from when it asks, and no
  // planner's deadline passes the cycle's 100 ms from its start.
  CycleBudget b;
  b.configure(100, 4);
  const auto t0 = std::chrono::steady_clock::now();
  b.begin(5);
  const auto after_begin = std::chrono::steady_clock::now();
  const auto d1 = b.next(5);
  const auto after_next = std::chrono::steady_clock::now();
  EXPECT_LE(d1.when() - after_next, std::chrono::milliseconds(26));
  EXPECT_GE(d1.when() - t0, std::chrono::milliseconds(24));
  b.next(5);
  b.next(5);
  const auto d4 = b.next(5);
  EXPECT_LE(d4.when() - after_begin, std::chrono::milliseconds(101));
  b.end();
  b.begin(6);
  EXPECT_GT(b.next(6).when() - t0, std::chrono::milliseconds(10));  // a new cycle starts a new budget
}

TEST(CycleBudget, ChargesOnlyTheProcesssOwnHandlingTime) {
  // The gap between two agents' senses of one cycle (the kernel's time) is not charged: the second agent
  // still gets its share, so a plan does not depend on when the kernel sends.
  CycleBudget b;
  b.configure(20, 2);
  b.begin(7);
  (void)b.next(7);
  b.end();
  std::this_thread::sleep_for(std::chrono::milliseconds(40));  // longer than the whole budget
  b.begin(7);
  EXPECT_FALSE(b.exhausted(7));
  EXPECT_LT(b.spent_ms(7), 20.0);
  EXPECT_FALSE(b.next(7).is_expired());
  b.end();
  // Handling itself is charged: spending past the budget exhausts the cycle.
  b.begin(7);
  std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_TRUE(b.exhausted(7));
  EXPECT_TRUE(b.next(7).is_expired());
  b.end();
}

TEST(CycleBudget, CountsAHandlingsOwnCpuTimeApartFromItsWallTime) {
  // A handling that computes for at least 5 ms of its thread's CPU time and then waits 50 ms off the CPU (as
  // a thread does that waits for a core): its CPU time counts the first, its wall time both.
  const auto thread_cpu_ms = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
  };
  CycleBudget b;
  b.configure(1000, 1);
  b.begin(9);
  const double start = thread_cpu_ms();
  volatile std::uint64_t spin = 0;
  while (thread_cpu_ms() - start < 5.0) spin = spin + 1;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  b.end();
  const CycleTimes c = b.times().at(9);
  EXPECT_GE(c.cpu_ms, 5.0);
  EXPECT_LE(c.cpu_ms, c.handling_ms);
  EXPECT_GE(c.handling_ms - c.cpu_ms, 40.0) << "the 50 ms asleep are no CPU time";
  // Another cycle starts from zero.
  b.begin(10);
  b.end();
  EXPECT_LT(b.times().at(10).cpu_ms, 5.0);
}

TEST(CycleBudget, AHandlingsCpuTimeIsNeverAboveItsWallTime) {
  // Many short handlings on one thread, as the agents of a shared connection handle a step: in every cycle the
  // CPU time summed stays at or below the wall time (the summary's CPU median is compared with its wall median).
  // With the two clocks read in the wrong order a few microseconds of CPU fall outside the wall interval.
  CycleBudget b;
  b.configure(1000, 1);
  volatile std::uint64_t spin = 0;
  for (int cycle = 1; cycle <= 400; ++cycle) {
    for (int agent = 0; agent < 9; ++agent) {
      b.begin(cycle);
      for (int k = 0; k < (cycle * 7 + agent * 13) % 40 * 50; ++k) spin = spin + 1;
      b.end();
    }
  }
  const std::map<int, CycleTimes> times = b.times();
  ASSERT_EQ(times.size(), 400U);
  int above = 0;
  for (const auto& [t, c] : times) {
    above += c.cpu_ms > c.busy_ms || c.cpu_ms > c.handling_ms;
    EXPECT_GT(c.busy_ms, 0) << "cycle " << t;
  }
  EXPECT_EQ(above, 0) << "cycles whose CPU time is above their wall time";
}

TEST(CycleBudget, ChargesTheHandlingsOfSeveralThreadsSummedAndTheirWallTimeOnce) {
  // Two agents handle cycle 4 at once on two threads: both handlings are charged (the budget binds as on one
  // thread), and the cycle's wall time counts their overlap once.
  CycleBudget b;
  b.configure(1000, 2);
  std::latch both_begun(2);
  std::vector<double> charged(2, 0.0);
  std::vector<std::thread> threads;
  for (int i = 0; i < 2; ++i) {
    threads.emplace_back([&, i] {
      b.begin(4);
      both_begun.arrive_and_wait();
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      EXPECT_GE(b.spent_ms(4), 60.0);  // both running handlings count, the other's too
      charged[static_cast<std::size_t>(i)] = b.end();
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(b.end(), 0.0);  // this thread began nothing
  const auto times = b.times();
  ASSERT_EQ(times.count(4), 1u);
  const CycleTimes c = times.at(4);
  EXPECT_DOUBLE_EQ(c.handling_ms, charged[0] + charged[1]);
  EXPECT_GE(c.handling_ms, 60.0);
  EXPECT_GE(c.busy_ms, 30.0);
  EXPECT_LE(c.busy_ms, c.handling_ms - 29.0);  // they overlapped by at least the 30 ms both slept
  // On one thread the wall time is the handling time.
  b.begin(5);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  b.end();
  EXPECT_DOUBLE_EQ(b.times().at(5).busy_ms, b.times().at(5).handling_ms);
}

}  // namespace

TEST(TeamPlanner, SizedShotsCarryTheCrewMembersShareOfAYoungFiresNeedAndAFullShotForAHotOne) {
  WorldModel w(301, chain_world(2, /*refuge=*/false, true, 15000));
  const KnownFire young = hot_fire_after(w, 50, {});
  ASSERT_EQ(young.building, 102);
  auto graph = std::make_shared<const map::PlanningGraph>(map::PlanningGraph::build(w.table()));
  TeamPlannerSettings s;
  s.planner = "greedy";
  s.water_model = WaterModel::kResq;
  // Sizing off (water.shot full): a full shot whatever the fire.
  s.size_shots = false;
  EXPECT_EQ(TeamPlanner(graph, s, FireRules{}).shot_for(w, 301, 102, nullptr, 3000), 3000);
  s.size_shots = true;
  const TeamPlanner tp(graph, s, FireRules{});
  // 102 (200 m² of wood) at 50 degrees: all its energy after the coming step's burning, with the margin.
  const double need = s.shot_margin * water_to_put_out(Material::kWood, 1, 50, 200, 0);
  ASSERT_LT(need, 3000.0);
  EXPECT_EQ(tp.shot_for(w, 301, 102, nullptr, 3000), static_cast<int>(std::ceil(need)));
  // Its last 800 units: never more than the tank's shot.
  EXPECT_EQ(tp.shot_for(w, 301, 102, nullptr, 800), 800);
  // Team mate 302 stands in range with 102 as its first target: each carries half.
  const TeamTargets both{{301, {102}}, {302, {102}}};
  EXPECT_EQ(tp.shot_for(w, 301, 102, &both, 3000),
            static_cast<int>(std::max(s.shot_min, std::ceil(need / 2))));
  // A team mate sent elsewhere does not share it.
  const TeamTargets apart{{301, {102}}, {302, {101}}};
  EXPECT_EQ(tp.shot_for(w, 301, 102, &apart, 3000), static_cast<int>(std::ceil(need)));
  // A fire the team does not know gets a full shot; so does a hot one whose need passes a shot.
  EXPECT_EQ(tp.shot_for(w, 301, 105, nullptr, 3000), 3000);
  WorldModel hot(301, chain_world(2, false, true, 15000));
  hot_fire_after(hot, 300, {});
  EXPECT_EQ(tp.shot_for(hot, 301, 102, nullptr, 3000), 3000);
  // With water.shot-isolation, a fire 20 m from another known fire gets a full shot (its neighbour's heat
  // relights a building cooled only to its need); one farther than the isolation distance is still sized.
  ChangeSet next;
  next.changes = {see_hot(101, 300), see_hot(102, 50)};
  w.apply_sense(4, next);
  s.shot_isolation_m = 30;
  EXPECT_EQ(TeamPlanner(graph, s, FireRules{}).shot_for(w, 301, 102, nullptr, 3000), 3000);
  s.shot_isolation_m = 15;
  EXPECT_LT(TeamPlanner(graph, s, FireRules{}).shot_for(w, 301, 102, nullptr, 3000), 3000);
}

}  // namespace rcrs::agent
