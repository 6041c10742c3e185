// The mini kernel's communication model (rcrs-protocol.md §11).
#include "mini_kernel/kernel_comms.h"

#include <gtest/gtest.h>

namespace rcrs::kernel {
namespace {

std::vector<CommsParticipant> people() {
  return {{10, true, false, 0, 0},
          {11, true, false, 20000, 0},
          {12, true, false, 40000, 0},
          {20, false, true, 0, 0}};
}

AKSpeak speak(EntityId from, int ch, std::size_t bytes) {
  return AKSpeak{.agent_id = from, .time = 3, .channel = ch, .message = Bytes(bytes, 'x')};
}

TEST(KernelComms, VoiceRangeAndCentresDoNotHear) {
  KernelConfig c;
  CommsModel m(c, 1);
  RejectCounters rc;
  auto heard = m.process({}, {speak(10, 0, 5)}, people(), rc);
  EXPECT_EQ(heard[10].size(), 1u);  // sender hears itself
  EXPECT_EQ(heard[11].size(), 1u);  // 20 m
  EXPECT_EQ(heard.count(12), 0u);   // 40 m > 30 m
  EXPECT_EQ(heard.count(20), 0u);   // a centre
  auto again = m.process({}, {speak(10, 0, 300), speak(11, 0, 5), speak(11, 0, 5)}, people(), rc);
  EXPECT_EQ(rc.count(reason::kVoiceTooLong), 1);
  EXPECT_EQ(rc.count(reason::kVoiceTooMany), 1);
  EXPECT_EQ(again[10].size(), 1u);
}

TEST(KernelComms, SubscribeLimitsAndRadioBandwidthByAscendingId) {
  KernelConfig c;
  CommsModel m(c, 1);
  RejectCounters rc;
  m.process({AKSubscribe{.agent_id = 10, .time = 3, .channels = {1, 2}},  // platoon max 1: ignored whole
             AKSubscribe{.agent_id = 11, .time = 3, .channels = {2}},
             AKSubscribe{.agent_id = 20, .time = 3, .channels = {1, 2}},  // centre max 2
             AKSubscribe{.agent_id = 12, .time = 3, .channels = {9}}},    // unknown channel skipped
            {}, people(), rc);
  EXPECT_EQ(rc.count(reason::kSubscribeTooMany), 1);
  EXPECT_TRUE(m.subscriptions(10).empty());
  EXPECT_EQ(m.subscriptions(20), (std::vector<std::int32_t>{1, 2}));
  EXPECT_TRUE(m.subscriptions(12).empty());
  // Bandwidth 1024 on channel 2: 12 (600 B) and 11 (600 B) speak; 11 has the lower id and gets through. The
  // discarded 600 bytes still count, as in rcrs-server, so 20's 10 bytes after them are discarded too.
  auto heard = m.process({}, {speak(12, 2, 600), speak(11, 2, 600), speak(20, 2, 10)}, people(), rc);
  EXPECT_EQ(rc.count(reason::kRadioBandwidth), 2);
  EXPECT_EQ(rc.count(reason::kRadioBandwidth, 20), 1);
  ASSERT_EQ(heard[20].size(), 1u);
  EXPECT_EQ(heard[20][0].agent_id, 11);
  EXPECT_EQ(heard[11].size(), 1u);  // hears itself on its subscribed channel
  EXPECT_EQ(rc.count(reason::kRadioBandwidth, 12), 1);
  // Empty and bad-channel speaks.
  m.process({}, {speak(10, 1, 0), speak(10, 7, 3)}, people(), rc);
  EXPECT_EQ(rc.count(reason::kSpeakEmpty), 1);
  EXPECT_EQ(rc.count(reason::kSpeakBadChannel), 1);
}

TEST(KernelComms, NoiseIsSeededAndCounted) {
  KernelConfig c;
  c.set("comms.channels.1.noise.input.failure.p", "0.5");
  c.set("comms.channels.1.noise.output.dropout.p", "0.5");
  auto run = [&](std::uint64_t seed) {
    CommsModel m(c, seed);
    RejectCounters rc;
    m.process({AKSubscribe{.agent_id = 20, .time = 3, .channels = {1}}}, {}, people(), rc);
    std::vector<std::size_t> sizes;
    for (int i = 0; i < 200; ++i) {
      auto h = m.process({}, {speak(10, 1, 4)}, people(), rc);
      sizes.push_back(h.count(20) ? h[20].at(0).message.size() + 1 : 0);
    }
    return std::make_pair(sizes, rc.count(reason::kNoiseFailure));
  };
  auto a = run(42), b = run(42), d = run(43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.first, d.first);
  SCOPED_TRACE("seed 42");
  EXPECT_GT(a.second, 60);  // ~100 of 200 lost
  EXPECT_LT(a.second, 140);
  const auto empty = std::count(a.first.begin(), a.first.end(), std::size_t{1});
  EXPECT_GT(empty, 20);  // dropout: delivered with 0 bytes
}

TEST(KernelComms, NoiseDrawsFromTheRealKernelsGeneratorMessageThenReceivers) {
  // With the kernel's generator, as rcrs-server's ChannelCommunicationModel draws: per radio message one input
  // failure draw, then, when it survives, one output dropout draw per subscriber in the subscriber set's order.
  KernelConfig c;
  c.set("comms.channels.1.noise.input.failure.p", "0.3");
  c.set("comms.channels.1.noise.output.dropout.p", "0.3");
  const JavaMersenneTwister start(JavaMersenneTwister::seed_from_config("1023"));
  CommsModel m(c, 7, start);
  RejectCounters rc;
  m.process({AKSubscribe{.agent_id = 20, .time = 3, .channels = {1}},
             AKSubscribe{.agent_id = 11, .time = 3, .channels = {1}}},
            {}, people(), rc);
  JavaMersenneTwister expect = start;
  // Subscribers 20 and 11: buckets 20 & 15 = 4 and 11 & 15 = 11, so 20 draws first.
  for (int i = 0; i < 100; ++i) {
    auto h = m.process({}, {speak(10, 1, 4)}, people(), rc);
    if (expect.next_double() < 0.3) {
      EXPECT_FALSE(h.count(20) || h.count(11)) << "message " << i << " lost on input";
      continue;
    }
    for (EntityId r : {20, 11}) {
      const bool dropped = expect.next_double() < 0.3;
      ASSERT_EQ(h.count(r), 1u) << "message " << i << " to " << r;
      EXPECT_EQ(h[r].at(0).message.empty(), dropped) << "message " << i << " to " << r;
    }
  }
  EXPECT_GT(rc.count(reason::kNoiseFailure), 10);
  // The subscriptions' arrival order does not matter (the kernel takes commands by ascending agent id), so a
  // team split over processes hears what one process hears. 11 and 27 share a bucket of the set (11 & 15).
  auto hearing = [&](std::vector<AKSubscribe> subs) {
    CommsModel k(c, 7, start);
    RejectCounters r;
    k.process(subs, {}, people(), r);
    std::vector<std::size_t> got;
    for (int i = 0; i < 50; ++i) {
      auto h = k.process({}, {speak(10, 1, 4)}, people(), r);
      for (EntityId id : {11, 27}) got.push_back(h.count(id) ? h[id].at(0).message.size() + 1 : 0);
    }
    return got;
  };
  const AKSubscribe s11{.agent_id = 11, .time = 3, .channels = {1}},
      s27{.agent_id = 27, .time = 3, .channels = {1}};
  EXPECT_EQ(hearing({s11, s27}), hearing({s27, s11}));
}

}  // namespace
}  // namespace rcrs::kernel
