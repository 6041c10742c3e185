// Several agents on one socket: rcrs::SharedConnection (agent side) against a KernelListener whose sessions
// take several agents per connection (kernel side), on 127.0.0.1. Every wait is bounded (run_for).
#include "rcrs_protocol/shared_connection.h"

#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <map>
#include <set>
#include <vector>

#include "rcrs_protocol/connection.h"
#include "rcrs_protocol/kernel_session.h"
#include "rcrs_protocol/urn.h"

namespace rcrs {
namespace {

using namespace std::chrono_literals;

std::vector<Entity> world_of(EntityId agent) {
  Entity road(279, urn::entity::kRoad);
  road.set(urn::prop::kX, 110000);
  road.set(urn::prop::kY, 21000);
  Entity fb(agent, urn::entity::kFireBrigade);
  fb.set(urn::prop::kPosition, 279);
  return {road, fb};
}

/// The kernel of these tests: accepts every AKConnect as agent 100 + request id, records what comes in.
struct FakeKernel {
  explicit FakeKernel(boost::asio::io_context& io) {
    KernelListener::Options o;
    o.session.several_agents = true;
    listener = KernelListener::create(io, o);
    listener->start([this](std::shared_ptr<KernelSession> s) {
      sessions.push_back(s);
      KernelSession::Handlers h;
      h.on_connect = [](KernelSession& ss, const AKConnect& c) {
        ss.accept(100 + c.request_id, world_of(100 + c.request_id), Config{});
      };
      h.on_acknowledge = [this](KernelSession& ss) {
        acknowledged.push_back(*ss.agent_id());
        if (on_acknowledged) on_acknowledged();
      };
      h.on_command = [this](KernelSession& ss, const ReceivedCommand& rc) {
        commands[*ss.agent_id()].push_back(rc.command);
        if (on_command) on_command(ss, rc.command);
      };
      h.on_close = [this](KernelSession&) { ++closed; };
      s->set_handlers(std::move(h));
    });
  }
  KernelSession* session_of(EntityId agent) {
    for (auto& s : sessions) {
      if (s->agent_id() == agent) return s.get();
    }
    return nullptr;
  }
  std::shared_ptr<KernelListener> listener;
  std::vector<std::shared_ptr<KernelSession>> sessions;
  std::vector<EntityId> acknowledged;
  std::map<EntityId, std::vector<Message>> commands;  // by the session's agent
  std::function<void()> on_acknowledged;
  std::function<void(KernelSession&, const Message&)> on_command;
  int closed = 0;
};

/// One agent on a link: connects with its request id, acknowledges, rests on every sense; records all.
struct FakeAgent {
  FakeAgent(std::shared_ptr<KernelLink> l, int request) : link(std::move(l)), request_id(request) {
    LinkHandlers h;
    h.on_open = [this] {
      link->send(AKConnect{.request_id = request_id,
                           .version = 2,
                           .name = "test",
                           .requested_entity_types = {urn::entity::kFireBrigade}});
    };
    h.on_message = [this](Message m) {
      if (const auto* ok = std::get_if<KAConnectOK>(&m)) {
        replies.push_back(ok->request_id);
        id = ok->agent_id;
        link->send(AKAcknowledge{.request_id = request_id, .agent_id = id});
      } else if (const auto* s = std::get_if<KASense>(&m)) {
        senses.push_back(s->agent_id);
        if (act) {
          link->send(AKSpeak{.agent_id = id, .time = s->time, .channel = 1, .message = Bytes{'x'}});
          link->send(AKRest{.agent_id = id, .time = s->time});
        }
      } else if (std::holds_alternative<Shutdown>(m)) {
        ++shutdowns;
        link->close();
      }
    };
    h.on_error = [this](boost::system::error_code, const std::string& what) { errors.push_back(what); };
    h.on_close = [this] { ++closes; };
    link->set_handlers(std::move(h));
  }
  std::shared_ptr<KernelLink> link;
  int request_id;
  EntityId id = 0;
  bool act = true;
  std::vector<std::int32_t> replies;
  std::vector<EntityId> senses;
  std::vector<std::string> errors;
  int shutdowns = 0;
  int closes = 0;
};

/// Runs `io` until `done()` or `limit` passes.
template <class Done>
void run_until(boost::asio::io_context& io, Done done, std::chrono::milliseconds limit = 5000ms) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done() && std::chrono::steady_clock::now() < end) {
    io.restart();
    io.run_for(5ms);
  }
}

/// Two agents (requests 1 and 2: agents 101 and 102) on one shared connection.
struct TwoAgents {
  TwoAgents(boost::asio::io_context& io, SharedConnection::Options options)
      : shared(SharedConnection::create(io, std::move(options))),
        a(shared->add_link("a"), 1),
        b(shared->add_link("b"), 2) {}
  std::shared_ptr<SharedConnection> shared;
  FakeAgent a;
  FakeAgent b;
};

SharedConnection::Options options_for(const FakeKernel& k) {
  SharedConnection::Options o;
  o.connection.port = k.listener->port();
  o.batch_wait = 500ms;
  return o;
}

TEST(SharedConnection, ThreeAgentsOnOneSocketGetTheirOwnRepliesAndSensesAndWriteTheStepOnce) {
  boost::asio::io_context io;
  FakeKernel kernel(io);
  auto shared = SharedConnection::create(io, options_for(kernel));
  std::vector<std::unique_ptr<FakeAgent>> agents;
  for (int r = 1; r <= 3; ++r) agents.push_back(std::make_unique<FakeAgent>(shared->add_link("fb"), r));
  kernel.on_acknowledged = [&] {
    if (kernel.acknowledged.size() < 3) return;
    // The senses one after another, the last agent first: each must reach only its own agent.
    for (EntityId a : {103, 101, 102}) kernel.session_of(a)->send_sense(KASense{a, 3, {}, {}});
  };
  std::size_t actions = 0;
  kernel.on_command = [&](KernelSession&, const Message& m) {
    if (!is_action_command(m) || ++actions < 3) return;
    // Shutdown for one session only: the kernel closes the connection after it, so every agent ends.
    kernel.session_of(102)->shutdown();
  };
  for (auto& a : agents) a->link->start();
  run_until(io, [&] {
    return kernel.closed == 3 && agents[0]->closes + agents[1]->closes + agents[2]->closes == 3;
  });

  EXPECT_EQ(shared->links(), 3u);
  EXPECT_EQ(kernel.listener->accepted(), 1u) << "one TCP connection for the three agents";
  ASSERT_EQ(kernel.sessions.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const FakeAgent& a = *agents[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.replies, (std::vector<std::int32_t>{i + 1})) << "KAConnectOK of its own request only";
    EXPECT_EQ(a.id, 101 + i);
    EXPECT_EQ(a.senses, (std::vector<EntityId>{101 + i})) << "its own sense only";
    EXPECT_EQ(a.shutdowns, 1);
    EXPECT_EQ(a.closes, 1);
    EXPECT_TRUE(a.errors.empty()) << a.errors.front();
    // The kernel's session of this agent got its Speak and its Rest, with its agent id.
    const auto& got = kernel.commands[101 + i];
    ASSERT_EQ(got.size(), 2u) << "agent " << 101 + i;
    EXPECT_TRUE(std::holds_alternative<AKSpeak>(got[0]));
    EXPECT_TRUE(std::holds_alternative<AKRest>(got[1]));
    for (const auto& m : got) EXPECT_EQ(agent_id_of(m), std::optional<EntityId>(101 + i));
  }
  // The step's six commands went out in one write, once the third agent had acted: none waited out the time.
  EXPECT_EQ(shared->stats().writes, 1u);
  EXPECT_EQ(shared->stats().frames, 6u);
  EXPECT_EQ(shared->stats().timed_out, 0u);
  EXPECT_EQ(shared->stats().unroutable, 0u);
  EXPECT_TRUE(shared->closed());
  EXPECT_EQ(kernel.closed, 3) << "every session of the socket closed with it";
}

TEST(SharedConnection, ACommandWaitsForTheOtherAgentsAtMostTheBatchWait) {
  boost::asio::io_context io;
  FakeKernel kernel(io);
  auto options = options_for(kernel);
  options.batch_wait = 40ms;
  TwoAgents two(io, options);
  auto& [shared, a, b] = two;
  std::chrono::steady_clock::time_point sent{};
  std::chrono::steady_clock::time_point arrived{};
  kernel.on_acknowledged = [&] {
    if (kernel.acknowledged.size() < 2) return;
    sent = std::chrono::steady_clock::now();
    kernel.session_of(101)->send_sense(KASense{101, 3, {}, {}});  // b gets none: it will not act
  };
  kernel.on_command = [&](KernelSession&, const Message& m) {
    if (is_action_command(m)) arrived = std::chrono::steady_clock::now();
  };
  a.link->start();
  b.link->start();
  run_until(io, [&] { return kernel.commands[101].size() == 2; });
  ASSERT_EQ(kernel.commands[101].size(), 2u) << "a's commands were written without b's";
  EXPECT_TRUE(kernel.commands[102].empty());
  EXPECT_GE(arrived - sent, 40ms) << "they waited for b's action first";
  EXPECT_EQ(shared->stats().timed_out, 1u);
  EXPECT_EQ(shared->stats().writes, 1u);
}

TEST(SharedConnection, AMessageForNoAgentIsDroppedAndAnUndecodableFrameSkipped) {
  boost::asio::io_context io;
  FakeKernel kernel(io);
  TwoAgents two(io, options_for(kernel));
  auto& [shared, a, b] = two;
  kernel.on_acknowledged = [&] {
    if (kernel.acknowledged.size() < 2) return;
    KernelSession* s = kernel.session_of(101);
    s->send(KASense{999, 3, {}, {}});                    // an agent of no link
    s->send(KAConnectOK{77, 177, {}, Config{}});         // a request of no link
    s->send_frame(Bytes{0, 0, 0, 3, 0xFF, 0xFF, 0xFF});  // a frame that is no message
    s->send_sense(KASense{101, 3, {}, {}});
    kernel.session_of(102)->send_sense(KASense{102, 3, {}, {}});
  };
  a.link->start();
  b.link->start();
  run_until(io, [&] { return kernel.commands[101].size() == 2 && kernel.commands[102].size() == 2; });
  EXPECT_EQ(a.senses, (std::vector<EntityId>{101}));
  EXPECT_EQ(b.senses, (std::vector<EntityId>{102}));
  EXPECT_EQ(a.replies.size(), 1u);
  EXPECT_EQ(b.replies.size(), 1u);
  EXPECT_TRUE(a.errors.empty()) << a.errors.front();
  EXPECT_TRUE(b.errors.empty()) << b.errors.front();
  EXPECT_EQ(shared->stats().unroutable, 2u);
  EXPECT_EQ(shared->stats().undecodable, 1u);
  EXPECT_EQ(kernel.commands[101].size(), 2u) << "both agents ran on";
  EXPECT_EQ(kernel.commands[102].size(), 2u);
}

TEST(SharedConnection, AKernelThatGoesAwayEndsEveryAgentAndALaterLinkHearsWhy) {
  boost::asio::io_context io;
  FakeKernel kernel(io);
  TwoAgents two(io, options_for(kernel));
  auto& [shared, a, b] = two;
  kernel.on_acknowledged = [&] {
    if (kernel.acknowledged.size() == 2) kernel.sessions.front()->close();
  };
  a.link->start();
  b.link->start();
  run_until(io, [&] { return a.closes + b.closes == 2; });
  EXPECT_EQ(a.closes, 1);
  EXPECT_EQ(b.closes, 1);
  EXPECT_EQ(a.shutdowns + b.shutdowns, 0);
  EXPECT_TRUE(shared->closed());
  EXPECT_FALSE(a.link->is_open());
  FakeAgent late(shared->add_link("late"), 3);
  late.link->start();
  run_until(io, [&] { return late.closes == 1; });
  EXPECT_EQ(late.closes, 1);
  ASSERT_EQ(late.errors.size(), 1u);
  EXPECT_NE(late.errors[0].find("closed"), std::string::npos) << late.errors[0];
}

TEST(KernelSession, WithoutSeveralAgentsASecondAKConnectOnTheSocketIsAViolation) {
  boost::asio::io_context io;
  auto listener = KernelListener::create(io, {});  // several_agents off
  std::vector<std::string> errors;
  int sessions = 0;
  listener->start([&](std::shared_ptr<KernelSession> s) {
    ++sessions;
    KernelSession::Handlers h;
    h.on_connect = [](KernelSession& ss, const AKConnect& c) { ss.accept(100 + c.request_id, {}, Config{}); };
    h.on_error = [&](KernelSession&, boost::system::error_code, const std::string& why) {
      errors.push_back(why);
    };
    s->set_handlers(std::move(h));
  });
  SharedConnection::Options o;
  o.connection.port = listener->port();
  TwoAgents two(io, o);
  auto& [shared, a, b] = two;
  a.link->start();
  b.link->start();
  run_until(io, [&] { return a.closes + b.closes == 2; });
  EXPECT_EQ(sessions, 1);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("one agent per connection"), std::string::npos) << errors[0];
  EXPECT_EQ(a.closes, 1) << "the kernel dropped the connection: both agents end";
  EXPECT_EQ(b.closes, 1);
}

TEST(KernelSession, AfterTheFirstAgentsShutdownTheSocketStillCarriesTheOthers) {
  // One raw connection speaks for agents 101 and 102 (no SharedConnection, which ends every agent on a
  // Shutdown): once the first agent's session is shut down, the second's commands must still be read, and the
  // socket closes with the second's Shutdown.
  boost::asio::io_context io;
  FakeKernel kernel(io);
  Connection::Options o;
  o.port = kernel.listener->port();
  o.close_on_shutdown = false;
  auto tcp = Connection::create(io, o);
  int shutdowns = 0;
  bool closed = false;
  LinkHandlers h;
  h.on_open = [&] {
    for (int r : {1, 2}) {
      tcp->send(AKConnect{.request_id = r,
                          .version = 2,
                          .name = "test",
                          .requested_entity_types = {urn::entity::kFireBrigade}});
    }
  };
  h.on_message = [&](Message m) {
    if (const auto* ok = std::get_if<KAConnectOK>(&m)) {
      tcp->send(AKAcknowledge{.request_id = ok->request_id, .agent_id = ok->agent_id});
    } else if (std::holds_alternative<Shutdown>(m)) {
      if (++shutdowns == 1) tcp->send(AKRest{.agent_id = 102, .time = 3});  // the second agent goes on
    }
  };
  h.on_close = [&] { closed = true; };
  tcp->set_handlers(std::move(h));
  kernel.on_acknowledged = [&] {
    if (kernel.acknowledged.size() == 2) kernel.session_of(101)->shutdown();
  };
  kernel.on_command = [&](KernelSession& s, const Message&) {
    if (s.agent_id() == 102) s.shutdown();
  };
  tcp->start();
  run_until(io, [&] { return closed; });
  ASSERT_EQ(kernel.sessions.size(), 2u);
  EXPECT_EQ(kernel.listener->accepted(), 1u);
  ASSERT_EQ(kernel.commands[102].size(), 1u) << "the second agent's command after the first's Shutdown";
  EXPECT_TRUE(std::holds_alternative<AKRest>(kernel.commands[102][0]));
  EXPECT_EQ(shutdowns, 2);
  EXPECT_TRUE(closed) << "the socket closed with the second agent's Shutdown";
  EXPECT_EQ(kernel.closed, 2);
}

}  // namespace
}  // namespace rcrs
