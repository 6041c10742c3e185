// End-to-end tests of rcrs-fire-agent against rcrs-mini-kernel on the RCRS test map (both as processes):
// both modes, the greedy planner and the DCOP allocators beat a do-nothing team with no rejected command;
// centre mode survives radio noise; a killed kernel, a refused connection and an unreachable kernel end the team clearly.

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <map>
#include <memory>
#include <set>

#include "rcrs_protocol/frame_decoder.h"
#include "rcrs_protocol/messages.h"
#include "tests/agent/fire_test_world.h"
#include "tests/integration/fire_team_process.h"

namespace rcrs::agent::e2e {
namespace {

using namespace std::chrono_literals;

const std::filesystem::path kTestGml = std::filesystem::path(RCRS_SHARED_DIR) / "rcrs-maps/test/map/map.gml";
/// The project's own generated map (8 brigades, 1 station, 3 fires): for the tests that need no RCRS map.
const std::filesystem::path kSmallGml = std::filesystem::path(RCRS_SOURCE_DIR) / "maps/small/map/map.gml";
constexpr int kSteps = 100;
constexpr int kIgnoreUntil = 3;

/// The scenario: the test map's refuges, a fire station, 10 fires, 8 brigades on roads.
std::string team_scenario(int brigades = 8) {
  std::string s =
      "<scenario:refuge scenario:location=\"298\"/>\n<scenario:refuge scenario:location=\"255\"/>\n"
      "<scenario:firestation scenario:location=\"960\"/>\n";
  for (const int f : {956, 937, 945, 949, 253, 249, 936, 941, 934, 950}) {
    s += "<scenario:fire scenario:location=\"" + std::to_string(f) + "\"/>\n";
  }
  const int roads[] = {256, 279, 314, 899, 922, 270, 904, 921};
  for (int i = 0; i < brigades; ++i) {
    s += "<scenario:firebrigade scenario:location=\"" + std::to_string(roads[i % 8]) + "\"/>\n";
  }
  return s;
}

struct RunResult {
  int agent_rc = -1;
  nlohmann::json summary;
  std::vector<nlohmann::json> decisions;
  std::string agent_err;
};

/// One team process: how many brigades and stations it asks for.
struct Share {
  std::string brigades;
  std::string stations;
};

/// The kernel's think time of the games that must repeat one another decision for decision. A step ends as
/// soon as every agent has acted (--fast), so a long think time costs nothing, and it keeps a process that a
/// loaded machine holds off the CPU for a few hundred milliseconds from missing a cycle (with 300 ms the
/// four-process game once parted from the one-process game beside four real-kernel games).
constexpr int kIdentityThinkMs = 3000;

/// The kernel's think time of the other games: the real kernel's default. With --fast it costs nothing either,
/// and the sanitizer build's agents, on a machine loaded by real-kernel games, once missed 300 ms in 2 and 4
/// cycles of a game (the kernel rejected those commands as late).
constexpr int kGameThinkMs = 1000;

/// Runs the mini kernel (fast, kGameThinkMs unless told) and the team, split over one process per share
/// (all started at once); `kernel_cfg` / `team_extra` add flags. Decisions of all processes are collected.
RunResult run_split_team(const std::string& tag, const std::vector<std::string>& team_extra,
                         const std::vector<Share>& shares, const std::string& kernel_cfg = "",
                         int think_ms = kGameThinkMs) {
  TempDir dir(tag);
  dir.make_map(kTestGml, team_scenario());
  std::vector<std::string> kargs = {RCRS_MINI_KERNEL_BIN,
                                    "--map",
                                    (dir.dir() / "map").string(),
                                    "--port",
                                    "0",
                                    "--steps",
                                    std::to_string(kSteps),
                                    "--think-time",
                                    std::to_string(think_ms),
                                    "--fast",
                                    "--ignore-until",
                                    std::to_string(kIgnoreUntil),
                                    "--connect-time",
                                    "20000",
                                    "--summary",
                                    (dir.dir() / "summary.json").string(),
                                    "--log-level",
                                    "warn"};
  if (!kernel_cfg.empty()) {
    std::ofstream(dir.dir() / "kernel.cfg") << kernel_cfg;
    kargs.push_back("-c");
    kargs.push_back((dir.dir() / "kernel.cfg").string());
  }
  Child kernel(kargs, dir.dir() / "k.out", dir.dir() / "k.err");
  const int port = wait_for_port(kernel);
  RunResult r;
  if (port == 0) {
    ADD_FAILURE() << "kernel did not start: " << kernel.err();
    return r;
  }
  std::vector<std::unique_ptr<Child>> team;
  for (std::size_t i = 0; i < shares.size(); ++i) {
    const std::string n = std::to_string(i);
    std::vector<std::string> aargs = {RCRS_FIRE_AGENT_BIN,
                                      "-p",
                                      std::to_string(port),
                                      "--fire-brigades",
                                      shares[i].brigades,
                                      "--fire-stations",
                                      shares[i].stations,
                                      "-c",
                                      std::string(RCRS_SOURCE_DIR) + "/config/agent.cfg",
                                      "--set",
                                      "kernel.timesteps=" + std::to_string(kSteps),
                                      "--decision-log",
                                      (dir.dir() / ("decisions-" + n + ".jsonl")).string()};
    if (std::find(team_extra.begin(), team_extra.end(), "--log-level") == team_extra.end()) {
      aargs.insert(aargs.end(), {"--log-level", "warn"});
    }
    aargs.insert(aargs.end(), team_extra.begin(), team_extra.end());
    team.push_back(std::make_unique<Child>(aargs, dir.dir() / ("a" + n + ".out"), dir.dir() / ("a" + n + ".err")));
  }
  r.agent_rc = 0;
  for (auto& t : team) {
    const auto rc = t->wait(120s);
    EXPECT_TRUE(rc.has_value()) << "team did not finish";
    if (rc.value_or(-1) != 0) r.agent_rc = rc.value_or(-1);
    r.agent_err += t->err();
  }
  const auto krc = kernel.wait(30s);
  EXPECT_EQ(krc, std::optional<int>(0)) << kernel.err();
  const std::string sj = slurp(dir.dir() / "summary.json");
  if (!sj.empty()) r.summary = nlohmann::json::parse(sj);
  for (std::size_t i = 0; i < shares.size(); ++i) {
    for (auto& d : read_json_lines(dir.dir() / ("decisions-" + std::to_string(i) + ".jsonl"))) {
      r.decisions.push_back(std::move(d));
    }
  }
  return r;
}

/// The whole team in one process (8 brigades and 1 station unless told).
RunResult run_team(const std::string& tag, const std::vector<std::string>& team_extra,
                   const std::string& kernel_cfg = "", const std::string& brigades = "8",
                   const std::string& stations = "1", int think_ms = kGameThinkMs) {
  return run_split_team(tag, team_extra, {{brigades, stations}}, kernel_cfg, think_ms);
}

/// The whole team in one process, at the identity tests' think time.
RunResult run_team_for_identity(const std::string& tag, const std::vector<std::string>& team_extra) {
  return run_team(tag, team_extra, "", "8", "1", kIdentityThinkMs);
}

/// Each agent's decisions by cycle, without the measured times (the only fields that may differ between
/// two runs of the same game).
std::map<std::pair<int, int>, nlohmann::json> decisions_by_agent(const RunResult& r) {
  std::map<std::pair<int, int>, nlohmann::json> out;
  for (nlohmann::json d : r.decisions) {
    d.erase("think_ms");
    d.erase("plan_ms");
    out[{d["agent"].get<int>(), d["cycle"].get<int>()}] = d;
  }
  return out;
}

/// How many (agent, cycle) decisions differ between two runs (timings aside); the first three are reported.
int differing_decisions(const RunResult& one, const RunResult& two, const std::string& name_one,
                        const std::string& name_two) {
  const auto a = decisions_by_agent(one);
  const auto b = decisions_by_agent(two);
  EXPECT_EQ(a.size(), b.size());
  int differing = 0;
  for (const auto& [key, d] : a) {
    const auto it = b.find(key);
    if (it == b.end() || it->second != d) {
      if (++differing <= 3) {
        ADD_FAILURE() << "agent " << key.first << " cycle " << key.second << ": " << name_one << " " << d.dump()
                      << " vs " << name_two << " " << (it == b.end() ? std::string("nothing") : it->second.dump());
      }
    }
  }
  return differing;
}

/// The score of a team that does nothing (every brigade rests all run), computed once.
double idle_score() {
  static const double score = [] {
    const RunResult r = run_team("idle", {"--start-time", "100000"});
    return r.summary.value("final_score", 1.0);
  }();
  return score;
}

/// The checks every good run must pass.
void expect_good_run(const RunResult& r, const std::string& expected_brigade_mode) {
  ASSERT_EQ(r.agent_rc, 0) << r.agent_err;
  ASSERT_TRUE(r.summary.is_object());
  EXPECT_EQ(r.summary["steps_run"], kSteps);
  EXPECT_EQ(r.summary["agents_acknowledged"], 9);
  EXPECT_TRUE(r.summary["dropped"].empty());
  // The kernel rejected none of the team's commands (noise is the channel's doing, not a rejection).
  for (const auto& [reason, n] : r.summary["rejected"].items()) {
    if (reason.rfind("noise-", 0) == 0) continue;
    ADD_FAILURE() << "kernel rejected " << n << " command(s): " << reason;
  }
  // Every brigade acted in every cycle from ignore-until on.
  std::map<int, std::set<int>> cycles;
  std::map<std::string, int> modes;
  for (const auto& d : r.decisions) {
    if (d["role"] != "brigade") continue;
    EXPECT_FALSE(d["action"].get<std::string>().empty());
    cycles[d["agent"].get<int>()].insert(d["cycle"].get<int>());
    ++modes[d["mode"].get<std::string>()];
  }
  EXPECT_EQ(cycles.size(), 8u);
  for (const auto& [agent, cs] : cycles) {
    EXPECT_EQ(cs.size(), static_cast<std::size_t>(kSteps - kIgnoreUntil + 1)) << "brigade " << agent;
    EXPECT_EQ(*cs.begin(), kIgnoreUntil);
    EXPECT_EQ(*cs.rbegin(), kSteps);
  }
  EXPECT_GT(modes[expected_brigade_mode], 0) << "no brigade decision in mode " << expected_brigade_mode;
  const double score = r.summary["final_score"].get<double>();
  const double idle = idle_score();
  std::cout << "final score " << score << " vs do-nothing " << idle << "\n";
  EXPECT_GT(score, idle + 0.15) << "score " << score << " does not beat the do-nothing team's " << idle;
}

class FireTeamE2E : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kTestGml)) GTEST_SKIP() << "needs ../shared (rcrs-maps/test)";
  }
};

TEST_F(FireTeamE2E, CentreModeBeatsDoingNothing) {
  const RunResult r = run_team("centre", {"--mode", "centre"});
  expect_good_run(r, "assigned");
  int station = 0;
  for (const auto& d : r.decisions) station += d["role"] == "station" && d["radio_bytes"].get<int>() > 0;
  EXPECT_GE(station, kSteps - kIgnoreUntil);  // the station spoke its assignments every cycle
}

TEST_F(FireTeamE2E, FourProcessesPlayTheSameGameAsOne) {
#ifdef RCRS_SANITIZED
  // Under the sanitizers planning is many times slower and the cycle's planning budget binds; each process
  // splits its own budget, so which plans finish in time (and the game) depends on timing there.
  GTEST_SKIP() << "the cycle budget binds in a sanitizer build: split and single process plan differently";
#endif
  // Brigades 3 + 3 + 2 and the station in a fourth process, all connecting at once, against the whole team
  // in one process: every agent decides the same in every cycle, and the score is the same to the last digit.
  const RunResult one = run_team_for_identity("one-process", {"--mode", "centre"});
  const RunResult four =
      run_split_team("four-processes", {"--mode", "centre"}, {{"3", "0"}, {"3", "0"}, {"2", "0"}, {"0", "1"}},
                     "", kIdentityThinkMs);
  ASSERT_EQ(one.agent_rc, 0) << one.agent_err;
  ASSERT_EQ(four.agent_rc, 0) << four.agent_err;
  EXPECT_EQ(four.summary["agents_acknowledged"], 9);
  EXPECT_EQ(decisions_by_agent(one).size(), static_cast<std::size_t>(9 * (kSteps - kIgnoreUntil + 1)));
  EXPECT_EQ(differing_decisions(one, four, "one process", "four"), 0);
  EXPECT_EQ(one.summary["final_score"].get<double>(), four.summary["final_score"].get<double>());
}

TEST_F(FireTeamE2E, ThePlanMemoChangesNoDecision) {
#ifdef RCRS_SANITIZED
  GTEST_SKIP() << "the cycle budget binds in a sanitizer build: which plans finish in time depends on timing";
#endif
  // Decentralised: every brigade plans the whole team, and those whose states are equal are served one plan.
  const RunResult with = run_team_for_identity("memo", {"--mode", "decentralised", "--log-level", "info"});
  const RunResult without = run_team_for_identity(
      "no-memo", {"--mode", "decentralised", "--set", "team.plan-memo=false", "--log-level", "info"});
  ASSERT_EQ(with.agent_rc, 0) << with.agent_err;
  ASSERT_EQ(without.agent_rc, 0) << without.agent_err;
  const std::regex served(R"(team plan memo: (\d+) plans served)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(with.agent_err, m, served)) << with.agent_err.substr(0, 2000);
  EXPECT_GT(std::stoi(m[1].str()), 0);
  EXPECT_FALSE(std::regex_search(without.agent_err, m, served));
  EXPECT_EQ(differing_decisions(with, without, "memo", "no memo"), 0);
  EXPECT_EQ(with.summary["final_score"].get<double>(), without.summary["final_score"].get<double>());
}

TEST_F(FireTeamE2E, SeveralThreadsPlayTheSameGameAsOne) {
#ifdef RCRS_SANITIZED
  GTEST_SKIP() << "the cycle budget binds in a sanitizer build: which plans finish in time depends on timing";
#endif
  // Decentralised (every brigade plans the team, sharing the process's memos): the agents handling on three
  // threads decide as on one, in every cycle, and the team's think time per cycle is reported for both.
  const RunResult one = run_team_for_identity(
      "one-thread", {"--mode", "decentralised", "--threads", "1", "--log-level", "info"});
  // By default a shared connection per thread, so that the three threads have strands to run in parallel.
  const RunResult three = run_team_for_identity(
      "three-threads", {"--mode", "decentralised", "--threads", "3", "--log-level", "info"});
  ASSERT_EQ(one.agent_rc, 0) << one.agent_err;
  ASSERT_EQ(three.agent_rc, 0) << three.agent_err;
  EXPECT_NE(one.agent_err.find("on 1 thread, the handlings summed"), std::string::npos) << one.agent_err.substr(0, 2000);
  EXPECT_NE(three.agent_err.find("on 3 threads, the handlings summed"), std::string::npos) << three.agent_err.substr(0, 2000);
  EXPECT_NE(three.agent_err.find("agents on 3 connections to the kernel"), std::string::npos)
      << three.agent_err.substr(0, 3000);
  // The think times per cycle: median <= p99 <= max, over every cycle of the game.
  const std::regex times("think time per cycle: median ([0-9.]+) ms, max ([0-9.]+) ms over ([0-9]+) cycles \\(p99 ([0-9.]+) ms");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(one.agent_err, m, times)) << one.agent_err.substr(0, 2000);
  EXPECT_LE(std::stod(m[1]), std::stod(m[4]));
  EXPECT_LE(std::stod(m[4]), std::stod(m[2]));
  EXPECT_GE(std::stoi(m[3]), kSteps - kIgnoreUntil);
  EXPECT_EQ(decisions_by_agent(one).size(), static_cast<std::size_t>(9 * (kSteps - kIgnoreUntil + 1)));
  EXPECT_EQ(differing_decisions(one, three, "one thread", "three"), 0);
  EXPECT_EQ(one.summary["final_score"].get<double>(), three.summary["final_score"].get<double>());
}

TEST_F(FireTeamE2E, OneConnectionForAllPlaysTheSameGameAsAConnectionEach) {
#ifdef RCRS_SANITIZED
  GTEST_SKIP() << "the cycle budget binds in a sanitizer build: which plans finish in time depends on timing";
#endif
  // The default puts every agent of the process on one TCP connection and writes a step's commands together;
  // a connection per agent (the Java launchers' way) must decide the same in every cycle.
  const RunResult shared =
      run_team_for_identity("one-connection", {"--mode", "centre", "--log-level", "info"});
  const RunResult each = run_team_for_identity(
      "connection-each", {"--mode", "centre", "--agents-per-connection", "1", "--log-level", "info"});
  ASSERT_EQ(shared.agent_rc, 0) << shared.agent_err;
  ASSERT_EQ(each.agent_rc, 0) << each.agent_err;
  EXPECT_EQ(shared.summary["agents_acknowledged"], 9);
  EXPECT_TRUE(shared.summary["dropped"].empty());
  const std::regex batched(
      R"(launcher: (\d+) agents on 1 connection to the kernel: (\d+) writes of (\d+) commands)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(shared.agent_err, m, batched)) << shared.agent_err.substr(0, 3000);
  // About one write per step for the nine agents' commands (Speak, Subscribe and the action of each).
  const int writes = std::stoi(m[2].str());
  EXPECT_GE(writes, kSteps - kIgnoreUntil + 1);
  EXPECT_LT(writes, 2 * (kSteps - kIgnoreUntil + 1));
  EXPECT_GE(std::stoi(m[3].str()), 9 * (kSteps - kIgnoreUntil + 1));
  EXPECT_NE(each.agent_err.find("connections to the kernel, one per agent"), std::string::npos)
      << each.agent_err.substr(0, 3000);
  // Four to a connection: the nine agents on three (4 + 4 + 1).
  const RunResult four = run_team_for_identity(
      "four-per-connection", {"--mode", "centre", "--agents-per-connection", "4", "--log-level", "info"});
  ASSERT_EQ(four.agent_rc, 0) << four.agent_err;
  EXPECT_NE(four.agent_err.find("9 agents on 3 connections to the kernel"), std::string::npos)
      << four.agent_err.substr(0, 3000);
  EXPECT_EQ(differing_decisions(shared, four, "one connection", "four per connection"), 0);
  EXPECT_EQ(decisions_by_agent(shared).size(), static_cast<std::size_t>(9 * (kSteps - kIgnoreUntil + 1)));
  EXPECT_EQ(differing_decisions(shared, each, "one connection", "a connection each"), 0);
  EXPECT_EQ(shared.summary["final_score"].get<double>(), each.summary["final_score"].get<double>());
}

TEST_F(FireTeamE2E, DecentralisedModeBeatsDoingNothing) {
  expect_good_run(run_team("dec", {"--mode", "decentralised"}), "decentralised");
}

TEST_F(FireTeamE2E, GreedyPlannerBeatsDoingNothing) {
  expect_good_run(run_team("greedy", {"--mode", "centre", "--planner", "greedy"}), "assigned");
}

// RMASBench's DCOP allocators play the same game as the team's planners (the station runs them centrally).
TEST_F(FireTeamE2E, DcopGreedyPlannerBeatsDoingNothing) {
  expect_good_run(run_team("dcop_greedy", {"--mode", "centre", "--planner", "dcop_greedy"}), "assigned");
}

TEST_F(FireTeamE2E, DsaPlannerBeatsDoingNothing) {
  expect_good_run(run_team("dsa", {"--mode", "centre", "--planner", "dsa"}), "assigned");
}

TEST_F(FireTeamE2E, MaxSumPlannerBeatsDoingNothing) {
  expect_good_run(run_team("max_sum", {"--mode", "centre", "--planner", "max_sum"}), "assigned");
}

TEST_F(FireTeamE2E, BinaryMaxSumPlannerBeatsDoingNothing) {
  expect_good_run(run_team("binary_max_sum", {"--mode", "centre", "--planner", "binary_max_sum"}),
                  "assigned");
}

// DSA run as the brigades would run it over the radio: each plans every cycle (no kept plans) one round
// from the fires its team mates said they work on, and says its own.
TEST_F(FireTeamE2E, DistributedDsaPlannerBeatsDoingNothing) {
  const RunResult r =
      run_team("dsa_distributed", {"--mode", "decentralised", "--planner", "dsa_distributed"});
  expect_good_run(r, "decentralised");
  int planned = 0, kept = 0;
  for (const auto& d : r.decisions) {
    if (d["role"] != "brigade" || d["mode"] != "decentralised") continue;
    ++planned;
    if (d.value("status", std::string()) == "reused") ++kept;
  }
  EXPECT_GT(planned, 0);
  EXPECT_EQ(kept, 0);
}

TEST_F(FireTeamE2E, ConnectsUntilTheKernelHasNoMoreAgents) {
  // -1 / -1: brigades and stations connect one after the other until "No more agents": a normal end (rc 0).
  const RunResult r = run_team("chain", {"--mode", "centre"}, "", "-1", "-1");
  expect_good_run(r, "assigned");
}

TEST_F(FireTeamE2E, CentreModeWithRadioNoiseFallsBackAndCompletes) {
  const std::string noise =
      "comms.channels.1.noise.input.failure.p: 0.1\ncomms.channels.1.noise.input.failure.use: true\n"
      "comms.channels.1.noise.output.dropout.p: 0.05\ncomms.channels.1.noise.output.dropout.use: true\n";
  // A short fallback timeout so that lost assignments show up as fallback cycles.
  const RunResult r = run_team("noise", {"--mode", "centre", "--set", "centre.assignment-timeout=1"}, noise);
  ASSERT_EQ(r.agent_rc, 0) << r.agent_err;
  EXPECT_EQ(r.summary["steps_run"], kSteps);
  EXPECT_GT(r.summary["rejected"].value("noise-failure", 0) + r.summary["rejected"].value("noise-dropout", 0),
            0);
  std::map<std::string, int> modes;
  for (const auto& d : r.decisions) {
    if (d["role"] == "brigade") ++modes[d["mode"].get<std::string>()];
  }
  EXPECT_GT(modes["assigned"], 0);
  EXPECT_GT(modes["fallback"], 8) << "no brigade fell back although assignments were lost";
  EXPECT_GT(r.summary["final_score"].get<double>(), idle_score());
}

// The robustness tests run on the project's own map, so they need no ../shared.
TEST(FireTeamRobustness, KernelKilledMidRunEndsEveryAgentWithin2s) {
  TempDir dir("kill");
  Child kernel({RCRS_MINI_KERNEL_BIN, "--map", kSmallGml.parent_path().string(), "--port", "0", "--steps",
                "300", "--think-time", "100", "--connect-time", "20000", "--log-level", "warn"},
               dir.dir() / "k.out", dir.dir() / "k.err");
  const int port = wait_for_port(kernel);
  ASSERT_NE(port, 0) << kernel.err();
  Child team({RCRS_FIRE_AGENT_BIN, "-p", std::to_string(port), "--fire-brigades", "8", "--fire-stations", "1",
              "--decision-log", (dir.dir() / "d.jsonl").string(), "--log-level", "info"},
             dir.dir() / "a.out", dir.dir() / "a.err");
  // Wait until the run is under way (decisions of a few cycles written).
  const auto until = std::chrono::steady_clock::now() + 30s;
  while (read_json_lines(dir.dir() / "d.jsonl").size() < 9 * 5 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_GE(read_json_lines(dir.dir() / "d.jsonl").size(), 9u * 5) << team.err();
  kernel.kill(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  const auto rc = team.wait(5s);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  ASSERT_TRUE(rc.has_value()) << "the team did not exit after the kernel died";
  EXPECT_LT(secs, 2.0);
  EXPECT_NE(*rc, 0);
  const std::string err = team.err();
  EXPECT_NE(err.find("kernel gone"), std::string::npos) << err;
  std::size_t lines = 0;
  for (std::size_t at = err.find("agent ends at cycle"); at != std::string::npos;
       at = err.find("agent ends at cycle", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 9u) << err;  // one clear line per agent, naming its cycle
}

TEST(FireTeamRobustness, RefusedConnectionIsAClearError) {
  TempDir dir("refused");
  dir.make_map(kSmallGml, "<scenario:firebrigade scenario:location=\"56\"/>\n");
  Child kernel({RCRS_MINI_KERNEL_BIN, "--map", (dir.dir() / "map").string(), "--port", "0", "--steps", "5",
                "--think-time", "50", "--fast", "--connect-time", "3000", "--log-level", "warn"},
               dir.dir() / "k.out", dir.dir() / "k.err");
  const int port = wait_for_port(kernel);
  ASSERT_NE(port, 0) << kernel.err();
  // Two brigades asked for, one in the world: the second gets KAConnectError "No more agents".
  Child team({RCRS_FIRE_AGENT_BIN, "-p", std::to_string(port), "--fire-brigades", "2", "--fire-stations", "0",
              "--log-level", "info"},
             dir.dir() / "a.out", dir.dir() / "a.err");
  const auto rc = team.wait(30s);
  ASSERT_TRUE(rc.has_value());
  EXPECT_NE(*rc, 0);
  const std::string err = team.err();
  EXPECT_NE(err.find("refused"), std::string::npos) << err;
  EXPECT_NE(err.find("No more agents"), std::string::npos) << err;
  kernel.wait(10s);
}

TEST(FireTeamRobustness, UnreachableKernelIsAClearError) {
  TempDir dir("unreachable");
  // A port nobody listens on: bind one, then close it.
  int port = 0;
  {
    boost::asio::io_context io;
    boost::asio::ip::tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
    port = a.local_endpoint().port();
  }
  Child team(
      {RCRS_FIRE_AGENT_BIN, "-p", std::to_string(port), "--fire-brigades", "1", "--fire-stations", "0"},
      dir.dir() / "a.out", dir.dir() / "a.err");
  const auto rc = team.wait(10s);
  ASSERT_TRUE(rc.has_value());
  EXPECT_NE(*rc, 0);
  EXPECT_NE(team.err().find("cannot reach the kernel"), std::string::npos) << team.err();
}

TEST(FireTeamRobustness, BadFlagsAndConfigAreUsageErrors) {
  TempDir dir("usage");
  Child a({RCRS_FIRE_AGENT_BIN, "--planner", "no-such-planner"}, dir.dir() / "a.out", dir.dir() / "a.err");
  EXPECT_EQ(a.wait(10s), std::optional<int>(2));
  EXPECT_NE(a.err().find("no-such-planner"), std::string::npos) << a.err();
  Child b({RCRS_FIRE_AGENT_BIN, "--set", "team.think-share=7"}, dir.dir() / "b.out", dir.dir() / "b.err");
  EXPECT_EQ(b.wait(10s), std::optional<int>(2));
  EXPECT_NE(b.err().find("team.think-share"), std::string::npos) << b.err();
  Child c({RCRS_FIRE_AGENT_BIN, "--help"}, dir.dir() / "c.out", dir.dir() / "c.err");
  EXPECT_EQ(c.wait(10s), std::optional<int>(0));
  EXPECT_NE(c.out().find("--fire-brigades"), std::string::npos);
}

/// A fake kernel on raw sockets: two agents, a garbage frame to the first at t = 3, the second runs on.
TEST(FireTeamGarbage, GarbageStopsTheAffectedAgentOnly) {
  using boost::asio::ip::tcp;
  boost::asio::io_context io;
  tcp::acceptor acceptor(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  const int port = acceptor.local_endpoint().port();
  TempDir dir("garbage");
  Child team({RCRS_FIRE_AGENT_BIN, "-p", std::to_string(port), "--fire-brigades", "2", "--fire-stations", "0",
              "--mode", "decentralised", "--log-level", "info", "--agents-per-connection", "1"},
             dir.dir() / "a.out", dir.dir() / "a.err");
  auto read_msg = [](tcp::socket& s) -> std::optional<Message> {
    std::uint8_t hdr[4];
    boost::system::error_code ec;
    boost::asio::read(s, boost::asio::buffer(hdr), ec);
    if (ec) return std::nullopt;
    Bytes body(read_be32(hdr));
    boost::asio::read(s, boost::asio::buffer(body), ec);
    if (ec) return std::nullopt;
    auto r = decode_body(body);
    if (!r.ok()) return std::nullopt;
    return std::move(r).value();
  };
  auto send = [](tcp::socket& s, const Message& m) {
    boost::asio::write(s, boost::asio::buffer(encode_frame(m)));
  };
  Config cfg;
  cfg.set("kernel.agents.ignoreuntil", "3");
  cfg.set("kernel.agents.think-time", "100");
  const auto world = rcrs::agent::testing::chain_world(2);
  std::vector<tcp::socket> socks;
  for (int i = 0; i < 2; ++i) {
    socks.push_back(acceptor.accept());
    timeval tv{10, 0};
    setsockopt(socks.back().native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    const auto c = read_msg(socks.back());
    ASSERT_TRUE(c && std::holds_alternative<AKConnect>(*c));
    send(socks.back(), KAConnectOK{std::get<AKConnect>(*c).request_id, 301 + i, world, cfg});
    const auto ack = read_msg(socks.back());
    ASSERT_TRUE(ack && std::holds_alternative<AKAcknowledge>(*ack));
  }
  int b_actions = 0;
  for (int t = 1; t <= 6; ++t) {
    for (int i = 0; i < 2; ++i) {
      if (i == 0 && t > 3) continue;
      if (i == 0 && t == 3) {
        boost::asio::write(socks[0],
                           boost::asio::buffer(Bytes{0, 0, 0, 3, 0xFF, 0xFF, 0xFF}));  // not a message
        continue;
      }
      send(socks[i], KASense{301 + i, t, {}, {}});
    }
    if (t < 3) continue;
    // Agent B answers every cycle from ignore-until on with one action (Subscribe/Speak are absent: no
    // radio).
    const auto m = read_msg(socks[1]);
    ASSERT_TRUE(m.has_value()) << "agent B stopped at t=" << t;
    EXPECT_EQ(time_of(*m), std::optional<std::int32_t>(t));
    b_actions += is_action_command(*m) ? 1 : 0;
  }
  send(socks[1], Shutdown{});
  socks[1].close();
  const auto rc = team.wait(10s);
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(b_actions, 4);
  EXPECT_NE(*rc, 0);  // one agent did not end normally
  const std::string err = team.err();
  EXPECT_NE(err.find("fb 301 c2: agent ends at cycle 2: garbage"), std::string::npos) << err;
  EXPECT_NE(err.find("fb 302 c6: agent ends at cycle 6: shutdown"), std::string::npos) << err;
}

}  // namespace
}  // namespace rcrs::agent::e2e
