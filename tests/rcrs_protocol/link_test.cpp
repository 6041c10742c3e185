// InMemoryLink: the agent's KernelLink without sockets, driven by a fake kernel, and replaying a capture.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>

#include "rcrs_protocol/kernel_link.h"
#include "rcrs_protocol/urn.h"
#include "test_util.h"

namespace rcrs {
namespace {

// A minimal agent written against the KernelLink interface only.
struct TinyAgent {
  std::shared_ptr<KernelLink> link{};
  std::optional<EntityId> me{};
  std::vector<int> senses{};
  bool shutdown = false;
  bool closed = false;
  std::vector<std::string> errors{};

  void attach() {
    link->set_handlers({.on_open =
                            [this] {
                              link->send(AKConnect{1, 2, "tiny", {urn::entity::kFireBrigade}});
                            },
                        .on_message = [this](Message m) { on_message(std::move(m)); },
                        .on_error = [this](boost::system::error_code, std::string w) { errors.push_back(w); },
                        .on_close = [this] { closed = true; }});
    link->start();
  }
  void on_message(Message m) {
    if (auto* ok = std::get_if<KAConnectOK>(&m)) {
      me = ok->agent_id;
      link->send(AKAcknowledge{ok->request_id, ok->agent_id});
    } else if (auto* s = std::get_if<KASense>(&m)) {
      senses.push_back(s->time);
      link->send(AKRest{.agent_id = *me, .time = s->time});
    } else if (std::holds_alternative<Shutdown>(m)) {
      shutdown = true;
    }
  }
};

TEST(InMemoryLink, FakeKernelDrivesAnAgent) {
  boost::asio::io_context io;
  auto link = InMemoryLink::create(io);
  InMemoryLink* kernel = link.get();
  link->set_kernel_hook([kernel](const Message& m) {
    if (auto* c = std::get_if<AKConnect>(&m)) {
      kernel->deliver(KAConnectOK{c->request_id, 42, {Entity(42, urn::entity::kFireBrigade)}, {}});
    } else if (std::holds_alternative<AKAcknowledge>(m)) {
      kernel->deliver(KASense{42, 1, {}, {}});
    } else if (auto* r = std::get_if<AKRest>(&m)) {
      if (r->time < 3) {
        kernel->deliver(KASense{42, r->time + 1, {}, {}});
      } else {
        kernel->deliver(Shutdown{});
      }
    }
  });
  TinyAgent agent{link};
  agent.attach();
  io.run();
  EXPECT_EQ(agent.me, 42);
  EXPECT_EQ(agent.senses, (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(agent.shutdown);
  EXPECT_TRUE(agent.closed);
  EXPECT_FALSE(link->is_open());
  EXPECT_TRUE(agent.errors.empty());
  const auto& sent = link->sent();
  ASSERT_EQ(sent.size(), 5u);  // connect, ack, 3 rests
  EXPECT_TRUE(std::holds_alternative<AKConnect>(sent[0]));
  EXPECT_EQ(sent[4], Message(AKRest{.agent_id = 42, .time = 3}));
  link->send(AKRest{});  // after close: ignored
  EXPECT_EQ(link->sent().size(), 5u);
}

TEST(InMemoryLink, ReplaysACapturedKernelStream) {
  RCRS_REQUIRE_CAPTURES();
  const Bytes stream = test::read_file(test::capture_dir() / "streams" / "fb-k2a.bin");
  boost::asio::io_context io;
  auto link = InMemoryLink::create(io);
  TinyAgent agent{link};
  agent.attach();
  // In uneven pieces, as a socket would deliver them.
  for (std::size_t p = 0; p < stream.size(); p += 1500) {
    link->deliver_bytes(
        std::span<const std::uint8_t>(stream.data() + p, std::min<std::size_t>(1500, stream.size() - p)));
  }
  io.run();
  EXPECT_EQ(agent.me, 1102153632);
  EXPECT_EQ(agent.senses, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
  EXPECT_TRUE(agent.shutdown);
  EXPECT_TRUE(agent.closed);
  EXPECT_EQ(link->sent().size(), 2u + 12u);
}

TEST(InMemoryLink, BadBytesAreReportedAndEofCloses) {
  boost::asio::io_context io;
  auto link = InMemoryLink::create(io);
  TinyAgent agent{link};
  agent.attach();
  link->deliver_bytes(make_frame(test::hex("08 82 26")));  // AKMove without components: reported, skipped
  link->deliver_bytes(make_frame(test::hex("08 8f 4e")));  // unknown URN 9999: ignored silently
  link->deliver(KASense{5, 1, {}, {}});
  link->deliver_eof();
  agent.me = 5;
  io.run();
  ASSERT_EQ(agent.errors.size(), 1u);
  EXPECT_EQ(agent.errors[0], "AKMove: component AgentID (514) missing");
  EXPECT_EQ(agent.senses, (std::vector<int>{1}));
  EXPECT_TRUE(agent.closed);
  EXPECT_FALSE(agent.shutdown);
}

}  // namespace
}  // namespace rcrs
