// Loopback: rcrs::Connection (agent side) against KernelListener/KernelSession (kernel side) on 127.0.0.1.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <map>

#include "rcrs_protocol/connection.h"
#include "rcrs_protocol/kernel_session.h"
#include "rcrs_protocol/urn.h"
#include "test_util.h"
#include "wire_builder.h"

namespace rcrs {
namespace {

using namespace std::chrono_literals;

constexpr EntityId kAgent = 1102153632;

std::vector<Entity> small_world() {
  Entity road(279, urn::entity::kRoad);
  road.set(urn::prop::kX, 110000);
  road.set(urn::prop::kY, 21000);
  road.set(urn::prop::kEdges, std::vector<Edge>{{0, 0, 10, 0, 956}, {10, 0, 0, 0, 0}});
  Entity building(956, urn::entity::kBuilding);
  building.set(urn::prop::kX, 120000);
  building.set(urn::prop::kY, 21000);
  building.set(urn::prop::kEdges, std::vector<Edge>{{0, 0, 10, 0, 279}, {10, 0, 0, 0, 0}});
  Entity fb(kAgent, urn::entity::kFireBrigade);
  fb.set(urn::prop::kPosition, 279);
  fb.set(urn::prop::kWaterQuantity, 15000);
  return {road, building, fb};
}

KASense sense(EntityId agent, int t) {
  KASense s{agent, t, {}, {}};
  s.updates.changes.push_back({956,
                               urn::entity::kBuilding,
                               {Property{urn::prop::kFieryness, t}, Property{urn::prop::kTemperature, {}}}});
  if (t > 1)
    s.hearing.push_back(AKSpeak{.agent_id = agent, .time = t - 1, .channel = 1, .message = Bytes{'x'}});
  return s;
}

// The agent's answer to KASense(t).
Message answer(EntityId me, int t) {
  switch (t) {
    case 1:
      return AKMove{.agent_id = me, .time = 1, .path = {279, 956}};
    case 2:
      return AKExtinguish{.agent_id = me, .time = 2, .target = 956, .water = 3000};
    default:
      return AKRest{.agent_id = me, .time = t};
  }
}

TEST(Loopback, FullSessionWithSecondAgentRefused) {
  boost::asio::io_context io;
  auto listener = KernelListener::create(io, {});
  ASSERT_GT(listener->port(), 0);

  // ---- kernel side: one FB offered; 3 senses; Shutdown after the 3rd answer ----
  std::vector<std::shared_ptr<KernelSession>> sessions;
  std::vector<Message> kernel_got;
  std::vector<std::uint64_t> seqs;
  std::vector<std::string> kernel_errors;
  bool offered = false;
  Config cfg;
  cfg.set("kernel.agents.ignoreuntil", "3");
  listener->start([&](std::shared_ptr<KernelSession> s) {
    sessions.push_back(s);
    KernelSession::Handlers h;
    h.on_connect = [&](KernelSession& ss, const AKConnect& c) {
      EXPECT_EQ(ss.state(), KernelSession::State::kConnectPending);
      EXPECT_EQ(c.requested_entity_types, (std::vector<std::int32_t>{urn::entity::kFireBrigade}));
      if (!offered) {
        offered = true;
        ss.accept(kAgent, small_world(), cfg);
      } else {
        ss.reject("No more agents");
      }
    };
    h.on_acknowledge = [&](KernelSession& ss) { ss.send_sense(sense(*ss.agent_id(), 1)); };
    h.on_command = [&](KernelSession& ss, const ReceivedCommand& rc) {
      kernel_got.push_back(rc.command);
      seqs.push_back(rc.seq);
      const int t = *time_of(rc.command);
      if (t < 3) {
        ss.send_sense(sense(*ss.agent_id(), t + 1));
      } else {
        ss.shutdown();
      }
    };
    h.on_error = [&](KernelSession&, boost::system::error_code, const std::string& why) {
      kernel_errors.push_back(why);
    };
    s->set_handlers(std::move(h));
  });

  // ---- agent 1 ----
  Connection::Options opt;
  opt.port = listener->port();
  auto agent = Connection::create(io, opt);
  std::vector<Message> agent_got;
  std::vector<std::string> agent_errors;
  bool agent_closed = false;
  bool second_done = false;
  std::shared_ptr<Connection> second;
  std::optional<KAConnectError> refusal;

  auto maybe_stop = [&] {
    if (agent_closed && second_done) listener->close();
  };
  agent->set_handlers(LinkHandlers{
      .on_open =
          [&] {
            agent->send(AKConnect{1, 2, "fb", {urn::entity::kFireBrigade}});
          },
      .on_message =
          [&](Message m) {
            agent_got.push_back(m);
            if (auto* ok = std::get_if<KAConnectOK>(&m)) {
              agent->send(AKAcknowledge{ok->request_id, ok->agent_id});
              // Now that the only FB is taken, a second agent asks for one.
              second = Connection::create(io, opt);
              second->set_handlers(LinkHandlers{
                  .on_open =
                      [&] {
                        second->send(AKConnect{2, 2, "fb-2", {urn::entity::kFireBrigade}});
                      },
                  .on_message =
                      [&](Message m2) {
                        if (auto* err = std::get_if<KAConnectError>(&m2)) refusal = *err;
                        second->close();
                      },
                  .on_error = [&](boost::system::error_code, std::string w) { agent_errors.push_back(w); },
                  .on_close =
                      [&] {
                        second_done = true;
                        maybe_stop();
                      }});
              second->start();
            } else if (auto* s = std::get_if<KASense>(&m)) {
              agent->send(answer(s->agent_id, s->time));
            }
          },
      .on_error = [&](boost::system::error_code, std::string w) { agent_errors.push_back(w); },
      .on_close =
          [&] {
            agent_closed = true;
            maybe_stop();
          }});
  agent->start();

  io.run_for(10s);
  ASSERT_TRUE(agent_closed) << "the session did not end (timeout)";
  ASSERT_TRUE(second_done);
  EXPECT_TRUE(agent_errors.empty()) << agent_errors.front();
  EXPECT_TRUE(kernel_errors.empty()) << kernel_errors.front();

  // Agent side: KAConnectOK, 3 senses, Shutdown.
  ASSERT_EQ(agent_got.size(), 5u);
  const auto& ok = std::get<KAConnectOK>(agent_got[0]);
  EXPECT_EQ(ok.request_id, 1);
  EXPECT_EQ(ok.agent_id, kAgent);
  EXPECT_EQ(ok.entities, small_world());
  EXPECT_EQ(ok.config, cfg);
  for (int t = 1; t <= 3; ++t)
    EXPECT_EQ(std::get<KASense>(agent_got[static_cast<std::size_t>(t)]), sense(kAgent, t));
  EXPECT_TRUE(std::holds_alternative<Shutdown>(agent_got[4]));

  // Kernel side: the three answers decoded, in arrival order.
  ASSERT_EQ(kernel_got.size(), 3u);
  for (int t = 1; t <= 3; ++t) EXPECT_EQ(kernel_got[static_cast<std::size_t>(t - 1)], answer(kAgent, t));
  EXPECT_EQ(seqs, (std::vector<std::uint64_t>{0, 1, 2}));
  ASSERT_EQ(sessions.size(), 2u);
  EXPECT_EQ(sessions[0]->state(), KernelSession::State::kClosed);
  EXPECT_EQ(sessions[0]->commands().size(), 3u);
  EXPECT_EQ(sessions[0]->take_commands(2).size(), 1u);
  EXPECT_EQ(sessions[0]->commands().size(), 2u);

  // The second agent was refused with the kernel's reason and its own request id.
  ASSERT_TRUE(refusal.has_value());
  EXPECT_EQ(*refusal, (KAConnectError{2, "No more agents"}));
  EXPECT_EQ(sessions[1]->state(), KernelSession::State::kClosed);
  EXPECT_FALSE(sessions[1]->agent_id().has_value());
}

// A raw TCP client that writes `bytes` and then waits for the kernel to drop it.
struct RawClient {
  boost::asio::ip::tcp::socket socket;
  std::array<std::uint8_t, 256> buf{};
  bool closed = false;
  explicit RawClient(boost::asio::io_context& io) : socket(io) {}
  void run(std::uint16_t port, Bytes bytes, bool half_close) {
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    boost::asio::write(socket, boost::asio::buffer(bytes));
    if (half_close) socket.shutdown(boost::asio::ip::tcp::socket::shutdown_send);  // EOF for the kernel
    read();
  }
  void read() {
    socket.async_read_some(boost::asio::buffer(buf), [this](boost::system::error_code ec, std::size_t) {
      if (ec) {
        closed = true;
        return;
      }
      read();
    });
  }
};

TEST(Loopback, MalformedInputDropsOnlyThatConnection) {
  boost::asio::io_context io;
  auto listener = KernelListener::create(io, {.session = {.max_frame = 1 << 20}});
  std::map<std::uint64_t, std::string> reasons;
  std::map<std::uint64_t, std::shared_ptr<KernelSession>> sessions;
  listener->start([&](std::shared_ptr<KernelSession> s) {
    sessions[s->number()] = s;
    KernelSession::Handlers h;
    h.on_connect = [](KernelSession& ss, const AKConnect&) { ss.accept(7, {}, {}); };
    h.on_error = [&](KernelSession& ss, boost::system::error_code, const std::string& why) {
      reasons[ss.number()] = why;
    };
    s->set_handlers(std::move(h));
  });

  const Bytes connect = encode_frame(AKConnect{1, 2, "x", {4364}});
  const Bytes ack = encode_frame(AKAcknowledge{1, 7});
  auto with = [](Bytes a, const Bytes& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  // 1: negative length; 2: oversized length; 3: garbage body; 4: AKMove without its Path; 5: a command before
  // the handshake; 6: a wrong acknowledge; 7: a truncated frame, then EOF.
  const Bytes move_without_path = make_frame(test::body(
      urn::cmd::kMove, {test::entry(514, test::comp_int(5, 7)), test::entry(526, test::comp_int(9, 1)),
                        test::entry(5122, test::comp_int(9, -1)), test::entry(5123, test::comp_int(9, -1))}));
  const std::vector<Bytes> inputs = {
      test::hex("ff ff ff f0 00"),
      test::hex("01 00 00 00 00"),
      make_frame(test::hex("ff ff ff ff ff ff ff")),
      with(with(connect, ack), move_without_path),
      encode_frame(AKRest{.agent_id = 7, .time = 1}),
      with(connect, encode_frame(AKAcknowledge{1, 8})),
      Bytes(connect.begin(), connect.end() - 3),
  };
  std::vector<std::unique_ptr<RawClient>> clients;
  for (const auto& in : inputs) {
    clients.push_back(std::make_unique<RawClient>(io));
    clients.back()->run(listener->port(), in, /*half_close=*/clients.size() == 7);
    io.run_for(50ms);
  }
  // A well-behaved agent still gets through afterwards.
  auto good = Connection::create(io, {.port = listener->port()});
  bool good_ok = false;
  good->set_handlers({.on_open =
                          [&] {
                            good->send(AKConnect{1, 2, "good", {4364}});
                          },
                      .on_message =
                          [&](Message m) {
                            good_ok = std::holds_alternative<KAConnectOK>(m);
                            good->close();
                          }});
  good->start();
  for (int i = 0; i < 500 && !(good_ok && std::all_of(clients.begin(), clients.end(),
                                                      [](auto& c) { return c->closed; }));
       ++i) {
    io.run_for(20ms);
  }
  EXPECT_TRUE(good_ok);
  for (std::size_t i = 0; i < clients.size(); ++i) EXPECT_TRUE(clients[i]->closed) << "client " << i + 1;
  ASSERT_EQ(reasons.size(), inputs.size());
  EXPECT_NE(reasons[1].find("negative"), std::string::npos) << reasons[1];
  EXPECT_NE(reasons[2].find("exceeds the maximum 1048576"), std::string::npos) << reasons[2];
  EXPECT_NE(reasons[3].find("not a valid MessageProto"), std::string::npos) << reasons[3];
  EXPECT_NE(reasons[4].find("AKMove: component Path (5125) missing"), std::string::npos) << reasons[4];
  EXPECT_NE(reasons[5].find("before the agent acknowledged"), std::string::npos) << reasons[5];
  EXPECT_NE(reasons[6].find("does not match"), std::string::npos) << reasons[6];
  EXPECT_NE(reasons[7].find("connection closed inside a frame"), std::string::npos) << reasons[7];
  for (std::uint64_t n = 1; n <= inputs.size(); ++n) {
    EXPECT_EQ(sessions[n]->state(), KernelSession::State::kClosed) << n;
    EXPECT_EQ(sessions[n]->error(), reasons[n]) << n;
  }
  listener->close();
  for (auto& [n, s] : sessions) s->close();
  io.run_for(20ms);
}

TEST(Loopback, SessionOptionsForStricterOrRawerKernels) {
  for (const bool strict : {false, true}) {
    SCOPED_TRACE(strict ? "reject unknown + keep foreign" : "defaults");
    boost::asio::io_context io;
    auto listener = KernelListener::create(
        io, {.session = {.reject_unknown_messages = strict, .keep_foreign_commands = strict}});
    std::shared_ptr<KernelSession> session;
    std::string reason;
    listener->start([&](std::shared_ptr<KernelSession> s) {
      session = s;
      KernelSession::Handlers h;
      h.on_connect = [](KernelSession& ss, const AKConnect&) { ss.accept(7, {}, {}); };
      h.on_error = [&](KernelSession&, boost::system::error_code, const std::string& why) { reason = why; };
      s->set_handlers(std::move(h));
    });
    Bytes in = encode_frame(AKConnect{1, 2, "x", {4364}});
    for (const Message& m : {Message(AKAcknowledge{1, 7}), Message(AKRest{.agent_id = 8, .time = 1}),
                             Message(AKRest{.agent_id = 7, .time = 1})}) {
      append_frame(m, in);
    }
    const Bytes unknown = make_frame(test::body(9999, {}));
    in.insert(in.end(), unknown.begin(), unknown.end());
    RawClient client(io);
    client.run(listener->port(), in, false);
    const std::size_t expected = strict ? 2u : 1u;
    for (int i = 0; i < 500; ++i) {  // until everything arrived (at most 10 s, also under sanitizers)
      if (session && session->commands().size() == expected &&
          (!strict || session->state() == KernelSession::State::kClosed)) {
        break;
      }
      io.run_for(20ms);
    }
    ASSERT_NE(session, nullptr);
    EXPECT_EQ(session->foreign_commands(), 1u);
    EXPECT_EQ(session->commands().size(), expected);
    if (strict) {
      EXPECT_EQ(session->state(), KernelSession::State::kClosed);
      EXPECT_NE(reason.find("unknown message URN 9999"), std::string::npos) << reason;
    } else {
      EXPECT_EQ(session->state(), KernelSession::State::kRunning);
      EXPECT_TRUE(reason.empty()) << reason;
      session->close();
    }
    listener->close();
    io.run_for(20ms);
  }
}

TEST(Loopback, ManyAgentsOnOneIoContext) {
  boost::asio::io_context io;
  auto listener = KernelListener::create(io, {});
  constexpr int kAgents = 8;
  constexpr int kSteps = 4;
  EntityId next_id = 100;
  int running = 0;
  std::vector<std::shared_ptr<KernelSession>> sessions;
  auto step_all = [&](int t) {
    for (auto& s : sessions) s->send_sense(sense(*s->agent_id(), t));
  };
  int answered = 0;
  int step = 1;
  listener->start([&](std::shared_ptr<KernelSession> s) {
    sessions.push_back(s);
    KernelSession::Handlers h;
    h.on_connect = [&](KernelSession& ss, const AKConnect&) { ss.accept(next_id++, small_world(), {}); };
    h.on_acknowledge = [&](KernelSession&) {
      if (++running == kAgents) step_all(1);
    };
    h.on_command = [&](KernelSession&, const ReceivedCommand& rc) {
      EXPECT_EQ(time_of(rc.command), step);
      if (++answered < kAgents) return;
      answered = 0;
      if (++step <= kSteps) {
        step_all(step);
      } else {
        for (auto& ss : sessions) ss->shutdown();
      }
    };
    s->set_handlers(std::move(h));
  });

  std::vector<std::shared_ptr<Connection>> agents;
  std::map<int, int> senses_per_agent;
  int closed = 0;
  for (int i = 0; i < kAgents; ++i) {
    auto c = Connection::create(io, {.port = listener->port(), .label = "agent " + std::to_string(i)});
    Connection* raw = c.get();
    c->set_handlers({.on_open =
                         [raw, i] {
                           raw->send(AKConnect{i + 1, 2, "fb", {4364}});
                         },
                     .on_message =
                         [raw, i, &senses_per_agent](Message m) {
                           if (auto* ok = std::get_if<KAConnectOK>(&m)) {
                             raw->send(AKAcknowledge{ok->request_id, ok->agent_id});
                           } else if (auto* s = std::get_if<KASense>(&m)) {
                             ++senses_per_agent[i];
                             raw->send(answer(s->agent_id, s->time));
                           }
                         },
                     .on_close =
                         [&] {
                           if (++closed == kAgents) listener->close();
                         }});
    c->start();
    agents.push_back(c);
  }
  io.run_for(10s);
  EXPECT_EQ(closed, kAgents);
  EXPECT_EQ(step, kSteps + 1);
  ASSERT_EQ(senses_per_agent.size(), static_cast<std::size_t>(kAgents));
  for (auto& [i, n] : senses_per_agent) EXPECT_EQ(n, kSteps) << "agent " << i;
  std::set<EntityId> ids;
  for (auto& s : sessions) ids.insert(*s->agent_id());
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kAgents));
}

TEST(Loopback, AgentReassemblesAHeaderWrittenByteByByte) {
  // The Java kernel writes the 4 length bytes as four 1-byte writes, then the body (§1).
  boost::asio::io_context io;
  auto listener = KernelListener::create(io, {});
  std::shared_ptr<KernelSession> session;
  listener->start([&](std::shared_ptr<KernelSession> s) {
    session = s;
    KernelSession::Handlers h;
    h.on_connect = [](KernelSession& ss, const AKConnect&) { ss.accept(kAgent, small_world(), {}); };
    h.on_acknowledge = [](KernelSession& ss) {
      for (int t = 1; t <= 2; ++t) {
        const Bytes f = encode_frame(sense(kAgent, t));
        for (std::size_t i = 0; i < 4; ++i) ss.send_frame(Bytes{f[i]});
        ss.send_frame(Bytes(f.begin() + 4, f.end()));
      }
      ss.shutdown();
    };
    s->set_handlers(std::move(h));
  });
  auto c = Connection::create(io, {.port = listener->port()});
  std::vector<int> times;
  bool closed = false;
  c->set_handlers({.on_open =
                       [&] {
                         c->send(AKConnect{1, 2, "fb", {4364}});
                       },
                   .on_message =
                       [&](Message m) {
                         if (auto* ok = std::get_if<KAConnectOK>(&m))
                           c->send(AKAcknowledge{ok->request_id, ok->agent_id});
                         if (auto* s = std::get_if<KASense>(&m)) {
                           EXPECT_EQ(*s, sense(kAgent, s->time));
                           times.push_back(s->time);
                         }
                       },
                   .on_close =
                       [&] {
                         closed = true;
                         listener->close();
                       }});
  c->start();
  io.run_for(5s);
  EXPECT_TRUE(closed);
  EXPECT_EQ(times, (std::vector<int>{1, 2}));
  EXPECT_EQ(session->state(), KernelSession::State::kClosed);
}

TEST(Loopback, ConnectFailureIsAnErrorThenClose) {
  boost::asio::io_context io;
  std::uint16_t port = 0;
  {
    auto l = KernelListener::create(io, {});  // grab a free port, then release it
    port = l->port();
    l->close();
  }
  auto c = Connection::create(io, {.port = port});
  std::vector<std::string> errors;
  bool closed = false;
  c->set_handlers({.on_error =
                       [&](boost::system::error_code ec, std::string w) {
                         EXPECT_TRUE(ec);
                         errors.push_back(w);
                       },
                   .on_close = [&] { closed = true; }});
  c->start();
  c->send(AKRest{});  // queued, then dropped with the failed connection
  io.run_for(5s);
  EXPECT_TRUE(closed);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("cannot connect"), std::string::npos) << errors[0];
  EXPECT_FALSE(c->is_open());
}

TEST(Loopback, ListenerBindFailureThrowsNamingTheAddress) {
  boost::asio::io_context io;
  auto a = KernelListener::create(io, {});
  try {
    // reuse_address lets a second bind succeed on some systems only for TIME_WAIT sockets; a listening one
    // still conflicts.
    auto b = KernelListener::create(io, {.port = a->port()});
    FAIL() << "second bind succeeded";
  } catch (const boost::system::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(a->port())), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(KernelListener::create(io, {.address = "not-an-address"}), boost::system::system_error);
}

}  // namespace
}  // namespace rcrs
