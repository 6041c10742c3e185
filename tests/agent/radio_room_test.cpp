// The radio room: radio reports to world-model updates and back, the station's assignments from a plan,
// hearing (what is trusted, what is kept) and speaking within a byte budget.

#include "agent/radio_room.h"

#include <gtest/gtest.h>

#include "agent/team_planner.h"
#include "tests/agent/fire_test_world.h"

namespace rcrs::agent {
namespace {

using testing::chain_world;
using testing::see_building;
using testing::see_self;

/// The chain world's table and its radio codec.
struct Radio {
  Radio() {
    for (const auto& e : chain_world(3)) table.insert(e);
    codec = RadioCodec(table);
  }
  AKSpeak from(EntityId sender, const RadioMessage& m, int channel = 1) const {
    const Bytes b = std::visit([&](const auto& x) { return codec.encode(x, 200); }, m);
    return AKSpeak{sender, 0, channel, b};
  }
  EntityTable table;
  RadioCodec codec;
};

TEST(RadioRoom, ReportAgesBecomeAbsoluteCycles) {
  const TeammateReport r =
      to_teammate_report(ReportMessage{10, 2, 9000, {{104, 1, 2, 300}, {105, 6, 0}}, true});
  EXPECT_EQ(r.time, 10);
  EXPECT_EQ(r.position, 2);
  EXPECT_EQ(r.water, 9000);
  EXPECT_TRUE(r.immobile);
  ASSERT_EQ(r.sightings.size(), 2u);
  EXPECT_EQ(r.sightings[0].building, 104);
  EXPECT_EQ(r.sightings[0].seen_at, 8);
  EXPECT_EQ(r.sightings[0].temperature, 300);
  EXPECT_EQ(r.sightings[1].fieryness, 6);
  EXPECT_EQ(r.sightings[1].seen_at, 10);
}

TEST(RadioRoom, SpraysTravelFromTheSpeakersReportIntoTheListenersSprayLog) {
  WorldModel speaker(301, chain_world(3));
  speaker.apply_sense(6, ChangeSet{});
  EXPECT_EQ(report_of(speaker).sprayed, 0);  // nothing sprayed this cycle
  speaker.note_own_spray(Spray{104, 3000});
  const ReportMessage said = report_of(speaker);
  EXPECT_EQ(said.sprayed, 104);
  EXPECT_EQ(said.sprayed_water, 3000);
  WorldModel listener(302, chain_world(3));
  listener.apply_sense(7, ChangeSet{});
  listener.apply_teammate(301, to_teammate_report(said), 7);
  EXPECT_DOUBLE_EQ(listener.sprays().water(104, 6, 7), 3000.0);
  EXPECT_DOUBLE_EQ(listener.sprays().water(104, 7, 8), 0.0);
  EXPECT_DOUBLE_EQ(listener.sprays().water(105, 0, 100), 0.0);
  // Hearing the same report twice counts the spray once.
  listener.apply_teammate(301, to_teammate_report(said), 7);
  EXPECT_DOUBLE_EQ(listener.sprays().water(104, 0, 100), 3000.0);
  // Old sprays are forgotten as the cycles pass.
  listener.apply_sense(40, ChangeSet{});
  EXPECT_EQ(listener.sprays().size(), 0u);
}

TEST(RadioRoom, ReportEntriesPutFreshFiresFirst) {
  WorldModel w(301, chain_world(2));
  ChangeSet a;
  a.changes = {see_building(102, 1), see_building(104, 1)};
  w.apply_sense(3, a);
  ChangeSet b;
  b.changes = {see_building(105, 2), see_building(101, 1), see_building(104, 5)};
  w.apply_sense(5, b);
  const auto e = report_entries(w);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].building, 105);  // fresh and larger first
  EXPECT_EQ(e[0].age, 0);
  EXPECT_EQ(e[0].temperature, 100);
  EXPECT_EQ(e[1].building, 101);
  EXPECT_EQ(e[2].building, 102);
  EXPECT_EQ(e[2].age, 2);
  EXPECT_EQ(e[3].building, 104);  // seen put out two cycles ago: told too, after the fires
  EXPECT_EQ(e[3].fieryness, 5);
  // A team mate's newer word on 102 means ours is not worth the bytes any more.
  w.apply_teammate(302, TeammateReport{5, 2, 9000, false, {{102, 1, 4, -1}}, {}}, 5);
  for (const auto& x : report_entries(w)) EXPECT_NE(x.building, 102);
}

// dsa_distributed: a brigade says the fire it works on in its report; a team mate keeps the newest it heard
// for three cycles as the brigade's commitment; "none" is said too and clears it; an older report heard late
// changes nothing.
TEST(RadioRoom, ABrigadeSaysItsTargetAndATeamMateKeepsItAsItsCommitment) {
  WorldModel speaker(301, chain_world(3));
  speaker.apply_sense(6, ChangeSet{});
  speaker.note_own_target(105);
  EXPECT_FALSE(report_of(speaker).says_target);
  const ReportMessage said = report_of(speaker, true);
  EXPECT_TRUE(said.says_target);
  EXPECT_EQ(said.target, 105);
  EXPECT_EQ(speaker.said_target(301, 0), 105);
  speaker.apply_sense(7, ChangeSet{});
  EXPECT_EQ(report_of(speaker, true).target, 0);  // nothing noted this cycle: it says none
  EXPECT_EQ(speaker.said_target(301, 1), 105);    // but its own last word stands for its next plan

  WorldModel listener(302, chain_world(3));
  listener.apply_sense(7, ChangeSet{});
  EXPECT_EQ(listener.said_target(301, 3), 0);
  listener.apply_teammate(301, to_teammate_report(said), 7);
  EXPECT_EQ(listener.said_target(301, 3), 105);
  EXPECT_EQ(listener.said_target(301, 0), 0);  // said at 6
  ReportMessage older = said;
  older.time = 5;
  older.target = 103;
  listener.apply_teammate(301, to_teammate_report(older), 7);
  EXPECT_EQ(listener.said_target(301, 3), 105);
  listener.apply_sense(10, ChangeSet{});
  EXPECT_EQ(listener.said_target(301, 3), 0);  // four cycles old
  ReportMessage none = said;
  none.time = 9;
  none.target = 0;
  listener.apply_teammate(301, to_teammate_report(none), 10);
  EXPECT_EQ(listener.said_target(301, 3), 0);
  ReportMessage quiet = said;  // a report that does not say: the last word stands
  quiet.time = 10;
  quiet.says_target = false;
  quiet.target = 0;
  ReportMessage again = said;
  again.time = 10;
  listener.apply_teammate(301, to_teammate_report(again), 10);
  listener.apply_teammate(301, to_teammate_report(quiet), 10);
  EXPECT_EQ(listener.said_target(301, 3), 105);
}

TEST(RadioRoom, ReportOfCarriesOwnStateAndEntries) {
  WorldModel w(301, chain_world(2));
  ChangeSet cs;
  cs.changes = {see_self(301, 2, 20000, 0, 7000), see_building(102, 1)};
  w.apply_sense(6, cs);
  const ReportMessage r = report_of(w);
  EXPECT_EQ(r.time, 6);
  EXPECT_EQ(r.position, 2);
  EXPECT_EQ(r.water, 7000);
  EXPECT_FALSE(r.immobile);
  EXPECT_EQ(r.fires, report_entries(w));
}

TEST(RadioRoom, AssignmentsCoverPlannedBrigadesTargetsFirst) {
  TeamPlan p;
  p.targets[301] = {};
  p.targets[302] = {105, 106};
  p.targets[304] = {103};
  const AssignmentMessage a = assignments_of(p, {301, 302, 303, 304}, 9);
  EXPECT_EQ(a.time, 9);
  EXPECT_EQ(a.assignments, (std::vector<Assignment>{{302, 105}, {304, 103}, {301, 0}}));  // 303: not planned
}

TEST(RadioHearing, FoldsReportsAndKeepsTheNewestStationAssignment) {
  const Radio r;
  WorldModel w(301, chain_world(3));
  RadioHearing hearing(&r.codec, 1);
  KASense s{301, 6, {}, {}};
  s.hearing = {r.from(302, ReportMessage{5, 2, 9000, {{105, 2, 1}}}),
               r.from(400, AssignmentMessage{5, {{301, 104}}}),
               r.from(302, AssignmentMessage{6, {{301, 106}}}),     // a brigade cannot assign
               r.from(400, AssignmentMessage{9, {{301, 106}}}),     // from the future
               r.from(400, AssignmentMessage{6, {{301, 103}}}, 2),  // another channel
               r.from(301, ReportMessage{6, 3, 0, {{106, 1, 0}}}),  // itself
               AKSpeak{400, 0, 1, {0x11, 0x22}}};                   // garbled
  hearing.hear(s, w);
  EXPECT_EQ(hearing.reports_heard(), 1);
  ASSERT_TRUE(hearing.assignment().has_value());
  EXPECT_EQ(hearing.assignment()->assignments, (std::vector<Assignment>{{301, 104}}));
  EXPECT_EQ(w.building(105)->fieryness, 2);
  EXPECT_EQ(w.building(105)->observed_at, 4);
  EXPECT_EQ(w.brigade(302)->water, 9000);
  EXPECT_EQ(w.building(106)->observed_at, -1);
  // Its own report back enters only the common view: what the team heard of it and of 106.
  EXPECT_EQ(w.brigade(301)->heard_position, 3);
  EXPECT_EQ(w.brigade(301)->heard_at, 6);
  EXPECT_EQ(w.brigade(301)->position, 1);
  EXPECT_EQ(w.brigade(301)->water, 15000);
  EXPECT_EQ(w.building(106)->heard_at, 6);
  EXPECT_EQ(w.building(106)->heard_fieryness, 1);
  EXPECT_EQ(w.common_fieryness(106), 1);
  EXPECT_EQ(w.building(105)->heard_at, 4);  // a team mate's report is heard too
  // An older assignment does not replace a newer one; a newer one does.
  s.time = 8;
  s.hearing = {r.from(400, AssignmentMessage{4, {{301, 102}}})};
  hearing.hear(s, w);
  EXPECT_EQ(hearing.assignment()->time, 5);
  s.hearing = {r.from(400, AssignmentMessage{7, {{301, 102}}})};
  hearing.hear(s, w);
  EXPECT_EQ(hearing.assignment()->time, 7);
  // Without a channel nothing is heard.
  RadioHearing deaf(&r.codec, 0);
  deaf.hear(s, w);
  EXPECT_FALSE(deaf.assignment().has_value());
}

TEST(RadioReporter, StationsKeepWhatTheirAssignmentsNeedAndTheBrigadesGetTheRest) {
  const Radio r;  // three brigades (301..303), buildings 101..106
  const std::size_t bound = r.codec.assignment_bound(3);
  // The bound holds the largest assignment message to all three: the latest time decoded, the last building.
  const AssignmentMessage widest{1000000, {{301, 106}, {302, 106}, {303, 106}}};
  const Bytes all = r.codec.encode(widest, bound);
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.size(), bound);
  EXPECT_EQ(std::get<AssignmentMessage>(*r.codec.decode(all)).assignments.size(), 3u);
  EXPECT_LT(r.codec.encode(widest, bound - 1).size(), bound);  // one byte less drops an entry
  EXPECT_EQ(r.codec.assignment_bound(0), 0u);

  const RadioReporter reporter(&r.codec, RadioSetup{1, 1000, 1, 2});
  ASSERT_LT(bound, 400u);
  // A station keeps no more than its assignments need; the brigades split what it leaves.
  EXPECT_EQ(reporter.station_budget(0.4, 1, 3), bound);
  EXPECT_EQ(reporter.brigades_bytes(0.4, 1, 3), 1000 - bound);
  // A share too small for all of them caps it.
  EXPECT_EQ(reporter.station_budget(0.01, 1, 3), 10u);
  EXPECT_EQ(reporter.brigades_bytes(0.01, 1, 3), 990u);
  // Two stations each keep theirs; without stations the brigades have the whole channel.
  EXPECT_EQ(reporter.station_budget(0.4, 2, 3), bound);
  EXPECT_EQ(reporter.brigades_bytes(0.4, 2, 3), 1000 - 2 * bound);
  EXPECT_EQ(reporter.brigades_bytes(0.4, 0, 3), 1000u);
  // What every agent says fits the channel together.
  EXPECT_LE(2 * reporter.station_budget(0.4, 2, 3) + reporter.brigades_bytes(0.4, 2, 3), 1000u);
}

TEST(RadioReporter, AStationRelaysOnlyWhereEveryBrigadeKeepsRoomForItsOwnReport) {
  const Radio r;  // three brigades
  const RadioReporter wide(&r.codec, RadioSetup{1, 1024, 1, 2});
  const std::size_t kept = wide.station_budget(0.4, 1, 3);
  const std::size_t relay = wide.relay_bytes(0.25, 0.4, 1, 3, 10);
  EXPECT_EQ(relay, 256u);
  // What every agent says fits the channel together, and each brigade keeps room for 8 fires.
  const std::size_t brigades = wide.brigades_bytes(0.4, 1, 3) - relay;
  EXPECT_EQ(kept + relay + brigades, 1024u);
  EXPECT_GE(brigades / 3, r.codec.report_floor(10, RadioReporter::kRelayRoomFires));
  EXPECT_EQ(wide.relay_bytes(0, 0.4, 1, 3, 10), 0u);       // off
  EXPECT_EQ(wide.relay_bytes(0.25, 0.4, 0, 3, 10), 0u);    // no station
  EXPECT_EQ(wide.relay_bytes(0.25, 0.4, 2, 3, 10), 128u);  // two stations share it
  // A channel where the brigades' own reports would lose their room: no relay. (Sakae's 48 brigades on
  // 1,024 bytes, the 256 bytes of comms-04-many's channels.)
  EXPECT_EQ(wide.relay_bytes(0.25, 0.4, 1, 48, 10), 0u);
  const RadioReporter narrow(&r.codec, RadioSetup{1, 256, 1, 2});
  EXPECT_EQ(narrow.relay_bytes(0.25, 0.4, 1, 3, 10), 64u);
  EXPECT_EQ(narrow.relay_bytes(0.25, 0.4, 1, 8, 10), 0u);
  EXPECT_EQ(RadioReporter().relay_bytes(0.25, 0.4, 1, 3, 10), 0u);  // no codec, no radio
}

TEST(RadioRoom, AStationRelaysWhatTheTeamToldItAndABrigadeTakesOnlyItsSightings) {
  const Radio r;
  WorldModel station(400, chain_world(3));
  station.apply_sense(6, ChangeSet{});
  station.apply_teammate(301, to_teammate_report(ReportMessage{5, 1, 9000, {{104, 2, 1, 300}}}), 6);
  station.apply_teammate(302, to_teammate_report(ReportMessage{6, 2, 8000, {{105, 1, 0}, {103, 5, 0}}}), 6);
  // A brigade's report carries only its own sightings; the relay carries everything the team said.
  EXPECT_TRUE(report_entries(station).empty());
  const std::vector<FireReportEntry> relayed = relay_entries(station);
  ASSERT_EQ(relayed.size(), 2u);        // 103 went out, but it never burnt in the station's picture
  EXPECT_EQ(relayed[0].building, 105);  // the newest first
  EXPECT_EQ(relayed[0].age, 0);
  EXPECT_EQ(relayed[1].building, 104);
  EXPECT_EQ(relayed[1].age, 2);  // seen at 4, as the brigade said
  EXPECT_EQ(relayed[1].temperature, 300);
  const ReportMessage relay = relay_of(station);
  EXPECT_EQ(relay.position, 400);
  const Bytes said = r.codec.encode(relay, 200);
  ASSERT_FALSE(said.empty()) << "the station's own area encodes";

  // Brigade 303 missed both reports: the relay tells it 104 and 105, dated as seen, and nothing of the
  // station's position or water enters its picture of the team.
  WorldModel w(303, chain_world(3));
  RadioHearing hearing(&r.codec, 1);
  KASense s{303, 7, {}, {}};
  s.hearing = {AKSpeak{400, 0, 1, said}};
  hearing.hear(s, w);
  ASSERT_NE(w.building(104), nullptr);
  EXPECT_EQ(w.building(104)->fieryness, 2);
  EXPECT_EQ(w.building(104)->observed_at, 4);
  EXPECT_EQ(w.building(105)->observed_at, 6);
  EXPECT_TRUE(w.building(105)->burning());
  EXPECT_FALSE(hearing.assignment().has_value());
  EXPECT_EQ(w.brigade(400), nullptr);
  // A relay never replaces what the brigade knows newer.
  WorldModel fresher(303, chain_world(3));
  ChangeSet seen;
  seen.changes = {see_building(105, 8)};
  fresher.apply_sense(7, seen);
  hearing.hear(s, fresher);
  EXPECT_EQ(fresher.building(105)->fieryness, 8);
  EXPECT_EQ(fresher.building(105)->observed_at, 7);
  // A relay that claims to come from the future is ignored.
  WorldModel early(303, chain_world(3));
  s.time = 5;
  hearing.hear(s, early);
  EXPECT_EQ(early.building(104)->observed_at, -1);
}

TEST(RadioReporter, SpeakersTakeTurnsOnlyWhenTheChannelIsTooNarrowForAllOfThemEachCycle) {
  using Turns = RadioReporter::Turns;
  const Turns wide = RadioReporter::turns(1000, 8, 12);  // 125 bytes each: everyone, every cycle
  EXPECT_EQ(wide.every, 1u);
  EXPECT_EQ(wide.bytes, 125u);
  for (int t = 0; t < 4; ++t) EXPECT_TRUE(wide.speaks(7, t));
  const Turns narrow = RadioReporter::turns(64, 8, 12);  // 8 bytes each would say nothing
  EXPECT_EQ(narrow.every, 2u);
  EXPECT_EQ(narrow.bytes, 16u);
  EXPECT_TRUE(narrow.speaks(0, 10));
  EXPECT_FALSE(narrow.speaks(0, 11));
  EXPECT_TRUE(narrow.speaks(1, 11));
  const Turns tiny = RadioReporter::turns(10, 8, 12);  // not even one fits: one at a time, all it has
  EXPECT_EQ(tiny.every, 8u);
  EXPECT_EQ(tiny.bytes, 10u);
  // Whatever the channel: the speakers of one cycle fit it together, every speaker speaks once per round,
  // and a turn holds `least` whenever the channel does.
  for (std::size_t bytes : {0u, 5u, 12u, 13u, 64u, 100u, 255u, 256u, 1024u}) {
    for (std::size_t n : {1u, 2u, 3u, 7u, 8u, 48u, 100u}) {
      for (std::size_t least : {0u, 1u, 12u, 15u, 30u}) {
        const Turns x = RadioReporter::turns(bytes, n, least);
        ASSERT_GE(x.every, 1u);
        if (bytes >= least && least > 0) {
          EXPECT_GE(x.bytes, least) << bytes << " " << n << " " << least;
        }
        for (int t = 0; t < static_cast<int>(x.every); ++t) {
          std::size_t speaking = 0;
          for (std::size_t i = 0; i < n; ++i) speaking += x.speaks(i, t) ? 1 : 0;
          EXPECT_LE(speaking * x.bytes, bytes) << bytes << " " << n << " " << least << " t" << t;
        }
        for (std::size_t i = 0; i < n; ++i) {
          int turns_taken = 0;
          for (int t = 0; t < static_cast<int>(x.every); ++t) turns_taken += x.speaks(i, t) ? 1 : 0;
          EXPECT_EQ(turns_taken, 1) << bytes << " " << n << " " << least << " speaker " << i;
        }
      }
    }
  }
}

TEST(RadioCodec, TheReportFloorHoldsOneFireAndNoLess) {
  const Radio r;
  for (const int t : {5, 127, 128, 20000}) {
    const std::size_t floor = r.codec.report_floor(t);
    const ReportMessage m{t, 3, 15000, {{106, 1, 0, 500}, {105, 1, 0, 500}}};  // a full tank: two bytes
    const Bytes one = r.codec.encode(m, floor);
    ASSERT_FALSE(one.empty()) << t;
    EXPECT_EQ(std::get<ReportMessage>(*r.codec.decode(one)).fires.size(), 1u) << t;
    EXPECT_EQ(std::get<ReportMessage>(*r.codec.decode(r.codec.encode(m, floor - 1))).fires.size(), 0u) << t;
    // Room for two fires (radio.turn-fires): both fit, one byte less keeps one.
    const std::size_t two = r.codec.report_floor(t, 2);
    EXPECT_EQ(std::get<ReportMessage>(*r.codec.decode(r.codec.encode(m, two))).fires.size(), 2u) << t;
    EXPECT_EQ(std::get<ReportMessage>(*r.codec.decode(r.codec.encode(m, two - 1))).fires.size(), 1u) << t;
  }
  EXPECT_EQ(r.codec.report_floor(5, 0), r.codec.report_floor(5, 1));  // at least one
}

TEST(RadioReporter, SpeaksOnTheChannelWithinItsShare) {
  const Radio r;
  const RadioReporter reporter(&r.codec, RadioSetup{1, 100, 1, 2});
  EXPECT_EQ(reporter.budget(0.5, 2), 25u);
  EXPECT_EQ(reporter.budget(0.25, 1), 25u);
  EXPECT_EQ(reporter.budget(1.0, 0), 100u);  // nobody to share with counts as one
  ReportMessage m{4, 1, 15000, {}};
  for (EntityId b = 101; b <= 106; ++b) m.fires.push_back({b, 1, 0, 500});
  const auto wide = reporter.speak(m, 200);
  const auto tight = reporter.speak(m, 12);
  ASSERT_TRUE(wide && tight);
  EXPECT_EQ(wide->channel, 1);
  EXPECT_LE(tight->message.size(), 12u);
  const auto back = r.codec.decode(tight->message);
  ASSERT_TRUE(back.has_value());
  const auto& fires = std::get<ReportMessage>(*back).fires;
  EXPECT_LT(fires.size(), m.fires.size());
  EXPECT_EQ(fires.front().building, 101);          // trailing entries are the ones dropped
  EXPECT_FALSE(reporter.speak(m, 2).has_value());  // not even the header fits
  EXPECT_FALSE(RadioReporter(&r.codec, RadioSetup{}).speak(m, 200).has_value());  // no radio
  const auto a = reporter.speak(AssignmentMessage{4, {{301, 105}}}, 40);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(std::get<AssignmentMessage>(*r.codec.decode(a->message)).assignments.size(), 1u);
}

}  // namespace
}  // namespace rcrs::agent
