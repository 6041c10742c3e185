// Google Benchmark: decode a KAConnectOK holding 2,000 areas with edges (about the size of the Sakae map) and
// apply it to the EntityTable. Target: under 10 ms.
#include <benchmark/benchmark.h>

#include <boost/asio/io_context.hpp>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "rcrs_protocol/connection.h"
#include "rcrs_protocol/kernel_session.h"
#include "rcrs_protocol/messages.h"
#include "rcrs_protocol/shared_connection.h"
#include "rcrs_protocol/urn.h"

namespace {

using namespace rcrs;  // NOLINT: benchmark file

// 1,000 roads and 1,000 buildings on a grid, each a polygon of 4–10 edges with neighbours, buildings carrying
// the §7.2 properties; 8 fire brigades; 35 config keys.
KAConnectOK sakae_sized(int areas) {
  std::mt19937 rng(20160701);
  KAConnectOK ok{1, 1000001, {}, {}};
  const int side = static_cast<int>(std::ceil(std::sqrt(areas)));
  for (int i = 0; i < areas; ++i) {
    const bool building = i % 2 == 1;
    Entity e(10000 + i, building ? urn::entity::kBuilding : urn::entity::kRoad);
    const int cx = (i % side) * 20000, cy = (i / side) * 20000;
    e.set(urn::prop::kX, cx);
    e.set(urn::prop::kY, cy);
    const int n = 4 + static_cast<int>(rng() % 7);
    std::vector<Edge> edges;
    for (int k = 0; k < n; ++k) {
      const double a0 = 2 * 3.14159265 * k / n, a1 = 2 * 3.14159265 * (k + 1) / n;
      const EntityId nb =
          (rng() % 3 == 0) ? 10000 + static_cast<int>(rng() % static_cast<unsigned>(areas)) : 0;
      edges.push_back(
          Edge{cx + static_cast<int>(8000 * std::cos(a0)), cy + static_cast<int>(8000 * std::sin(a0)),
               cx + static_cast<int>(8000 * std::cos(a1)), cy + static_cast<int>(8000 * std::sin(a1)), nb});
    }
    e.set(urn::prop::kEdges, std::move(edges));
    if (building) {
      e.set(urn::prop::kFloors, 2);
      e.set(urn::prop::kBuildingAttributes, 0);
      e.set(urn::prop::kBuildingCode, static_cast<int>(rng() % 3));
      e.set(urn::prop::kBuildingAreaGround, 100 + static_cast<int>(rng() % 900));
      e.set(urn::prop::kBuildingAreaTotal, 300 + static_cast<int>(rng() % 2000));
      e.set(urn::prop::kImportance, 1);
      e.set(urn::prop::kCapacity, 0);
    }
    ok.entities.push_back(std::move(e));
  }
  for (int f = 0; f < 8; ++f) {
    Entity fb(1000001 + f, urn::entity::kFireBrigade);
    fb.set(urn::prop::kX, 1000 * f);
    fb.set(urn::prop::kY, 1000 * f);
    fb.set(urn::prop::kPosition, 10000 + 2 * f);
    fb.set(urn::prop::kWaterQuantity, 15000);
    ok.entities.push_back(std::move(fb));
  }
  for (int k = 0; k < 35; ++k) ok.config.set("config.key." + std::to_string(k), std::to_string(k * 1000));
  return ok;
}

void BM_DecodeKAConnectOKAndApply(benchmark::State& state) {
  const Bytes body = encode_body(sakae_sized(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    auto r = decode_body(body);
    if (!r) {
      state.SkipWithError(r.error().what.c_str());
      break;
    }
    auto& ok = std::get<KAConnectOK>(*r);
    EntityTable table;
    for (auto& e : ok.entities) table.insert(std::move(e));
    benchmark::DoNotOptimize(table.size());
  }
  state.counters["body_bytes"] = static_cast<double>(body.size());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(body.size()));
}
BENCHMARK(BM_DecodeKAConnectOKAndApply)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_DecodeOnly(benchmark::State& state) {
  const Bytes body = encode_body(sakae_sized(2000));
  for (auto _ : state) {
    auto r = decode_body(body);
    benchmark::DoNotOptimize(r.ok());
  }
}
BENCHMARK(BM_DecodeOnly)->Unit(benchmark::kMillisecond);

void BM_EncodeKAConnectOK(benchmark::State& state) {
  const auto ok = sakae_sized(2000);
  for (auto _ : state) benchmark::DoNotOptimize(encode_body(ok).size());
}
BENCHMARK(BM_EncodeKAConnectOK)->Unit(benchmark::kMillisecond);

// One cycle's KASense (as in the captured session: ~25 changes, a few heard messages) decoded and merged.
void BM_DecodeKASenseAndApply(benchmark::State& state) {
  KAConnectOK world = sakae_sized(2000);
  EntityTable table;
  for (auto& e : world.entities) table.insert(std::move(e));
  KASense sense{1000001, 5, {}, {}};
  for (int i = 0; i < 25; ++i) {
    sense.updates.changes.push_back(
        EntityChange{10001 + 2 * i,
                     urn::entity::kBuilding,
                     {Property{urn::prop::kTemperature, 100 + i}, Property{urn::prop::kFieryness, 1},
                      Property{urn::prop::kBrokenness, 0}, Property{urn::prop::kCapacity, 0}}});
  }
  for (int i = 0; i < 3; ++i) sense.hearing.push_back(AKSpeak{1000002 + i, 4, 1, Bytes(20, 'x')});
  const Bytes body = encode_body(sense);
  for (auto _ : state) {
    auto r = decode_body(body);
    const auto stats = table.apply(std::get<KASense>(*r).updates);
    benchmark::DoNotOptimize(stats.updated);
  }
}
BENCHMARK(BM_DecodeKASenseAndApply)->Unit(benchmark::kMicrosecond);

void BM_EncodeDecodeCommand(benchmark::State& state) {
  const Message m = AKMove{.agent_id = 1, .time = 5, .path = {1, 2, 3, 4, 5, 6}};
  for (auto _ : state) {
    auto r = decode_body(encode_body(m));
    benchmark::DoNotOptimize(r.ok());
  }
}
BENCHMARK(BM_EncodeDecodeCommand);

// One step of N agents over loopback, both ends in this thread: the kernel sends each agent its KASense, each
// answers with a Speak and a Rest, and the step is over once the kernel holds every Rest. Arg 1: agents; arg
// 2: 1 = a connection each, 0 = all on one SharedConnection (the team's default). The time is both ends'
// CPU, so it counts the system calls and wake-ups a step costs, not the kernel's or the agents' work.
void BM_StepOverLoopback(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  const bool each = state.range(1) == 1;
  boost::asio::io_context io;
  KernelListener::Options lo;
  lo.session.several_agents = true;
  auto listener = KernelListener::create(io, lo);
  std::map<EntityId, std::shared_ptr<KernelSession>> sessions;
  int acted = 0;
  listener->start([&](std::shared_ptr<KernelSession> s) {
    KernelSession::Handlers h;
    h.on_connect = [](KernelSession& ss, const AKConnect& c) {
      Entity fb(1000 + c.request_id, urn::entity::kFireBrigade);
      ss.accept(1000 + c.request_id, {fb}, Config{});
    };
    h.on_acknowledge = [&sessions, weak = std::weak_ptr<KernelSession>(s)](KernelSession& ss) {
      sessions[*ss.agent_id()] = weak.lock();
    };
    h.on_command = [&acted](KernelSession&, const ReceivedCommand& rc) {
      acted += is_action_command(rc.command);
    };
    s->set_handlers(std::move(h));
  });
  std::vector<std::shared_ptr<KernelLink>> links;
  std::shared_ptr<SharedConnection> shared;
  if (!each) {
    SharedConnection::Options o;
    o.connection.port = listener->port();
    shared = SharedConnection::create(io, o);
  }
  for (int i = 1; i <= agents; ++i) {
    std::shared_ptr<KernelLink> link;
    if (each) {
      Connection::Options o;
      o.port = listener->port();
      link = Connection::create(io, o);
    } else {
      link = shared->add_link("fb");
    }
    KernelLink* raw = link.get();
    LinkHandlers h;
    h.on_open = [raw, i] {
      raw->send(AKConnect{.request_id = i,
                          .version = 2,
                          .name = "bench",
                          .requested_entity_types = {urn::entity::kFireBrigade}});
    };
    h.on_message = [raw, i](Message m) {
      if (std::holds_alternative<KAConnectOK>(m)) {
        raw->send(AKAcknowledge{.request_id = i, .agent_id = 1000 + i});
      } else if (const auto* s = std::get_if<KASense>(&m)) {
        raw->send(AKSpeak{.agent_id = s->agent_id, .time = s->time, .channel = 1, .message = Bytes(24, 'r')});
        raw->send(AKRest{.agent_id = s->agent_id, .time = s->time});
        raw->flush();
      }
    };
    link->set_handlers(std::move(h));
    link->start();
    links.push_back(std::move(link));
  }
  while (sessions.size() < static_cast<std::size_t>(agents)) io.run_one();
  int t = 3;
  for (auto _ : state) {
    acted = 0;
    for (auto& [id, s] : sessions) s->send_sense(KASense{id, t, {}, {}});
    while (acted < agents) io.run_one();
    for (auto& [id, s] : sessions) benchmark::DoNotOptimize(s->take_commands());
    ++t;
  }
  state.counters["agents"] = agents;
  for (auto& [id, s] : sessions) s->close();
  io.run_for(std::chrono::milliseconds(50));
}
BENCHMARK(BM_StepOverLoopback)
    ->ArgNames({"agents", "each"})
    ->Args({48, 1})
    ->Args({48, 0})
    ->Args({8, 1})
    ->Args({8, 0})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
