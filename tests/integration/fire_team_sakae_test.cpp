// Measurement on Sakae (LABELS slow): 48 brigades and a fire station against the mini kernel with 100 fires
// (a scenario written to a temp folder: Sakae's refuges, a station, 100 seeded fires, 48 brigades on roads).
// It quotes the team's think time per cycle (median, max; whole-process measurement by the launcher) and the
// launcher process's peak memory; it checks that the kernel rejected no command (none came late) and the
// 300 MB target.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <regex>

#include "tests/integration/fire_team_process.h"

namespace rcrs::agent::e2e {
namespace {

using namespace std::chrono_literals;

const std::filesystem::path kSakae = std::filesystem::path(RCRS_SHARED_DIR) / "rcrs-maps/sakae/map/map.gml";

std::vector<int> ids_of(const std::string& gml, const std::string& element) {
  std::vector<int> out;
  const std::regex re("<rcr:" + element + " gml:id=\"(\\d+)\"");
  for (auto it = std::sregex_iterator(gml.begin(), gml.end(), re); it != std::sregex_iterator(); ++it) {
    out.push_back(std::stoi((*it)[1]));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string sakae_scenario(unsigned seed) {
  const std::string gml = slurp(kSakae);
  std::vector<int> buildings = ids_of(gml, "building");
  std::vector<int> roads = ids_of(gml, "road");
  const std::vector<int> refuges = {193109, 201403, 189868};  // Sakae's own scenario
  std::erase_if(buildings,
                [&](int b) { return std::find(refuges.begin(), refuges.end(), b) != refuges.end(); });
  std::mt19937 rng(seed);
  std::shuffle(buildings.begin(), buildings.end(), rng);
  std::shuffle(roads.begin(), roads.end(), rng);
  std::string s;
  for (const int r : refuges) s += "<scenario:refuge scenario:location=\"" + std::to_string(r) + "\"/>\n";
  s += "<scenario:firestation scenario:location=\"" + std::to_string(buildings[0]) + "\"/>\n";
  for (int i = 1; i <= 100; ++i)
    s += "<scenario:fire scenario:location=\"" + std::to_string(buildings[i]) + "\"/>\n";
  for (int i = 0; i < 48; ++i)
    s += "<scenario:firebrigade scenario:location=\"" + std::to_string(roads[i]) + "\"/>\n";
  return s;
}

void measure(const std::string& mode) {
  if (!std::filesystem::exists(kSakae)) GTEST_SKIP() << "needs ../shared (rcrs-maps/sakae)";
  const unsigned seed = 2024;
  SCOPED_TRACE("scenario seed " + std::to_string(seed));
  TempDir dir("sakae-" + mode);
  dir.make_map(kSakae, sakae_scenario(seed));
  Child kernel({RCRS_MINI_KERNEL_BIN, "--map", (dir.dir() / "map").string(), "--port", "0", "--steps", "100",
                "--think-time", "1000", "--fast", "--connect-time", "60000", "--summary",
                (dir.dir() / "summary.json").string(), "--log-level", "warn"},
               dir.dir() / "k.out", dir.dir() / "k.err");
  const int port = wait_for_port(kernel, 60s);
  ASSERT_NE(port, 0) << kernel.err();
  Child team({RCRS_FIRE_AGENT_BIN, "-p", std::to_string(port), "--fire-brigades", "48", "--fire-stations",
              "1", "--mode", mode, "-c", std::string(RCRS_SOURCE_DIR) + "/config/agent.cfg", "--set",
              "kernel.timesteps=100", "--log-level", "info"},
             dir.dir() / "a.out", dir.dir() / "a.err");
  const auto rc = team.wait(600s);
  kernel.wait(60s);
  ASSERT_EQ(rc, std::optional<int>(0)) << team.err().substr(0, 4000);
  const std::string err = team.err();
  std::smatch m;
  const std::regex line(
      "team think time per cycle: median ([0-9.]+) ms, max ([0-9.]+) ms over ([0-9]+) cycles[^;]*; on CPU: "
      "median ([0-9.]+) ms\\); peak memory ([0-9.]+) MB");
  ASSERT_TRUE(std::regex_search(err, m, line)) << err.substr(err.size() > 3000 ? err.size() - 3000 : 0);
  const double median = std::stod(m[1]), max = std::stod(m[2]), cpu = std::stod(m[4]), mb = std::stod(m[5]);
  const auto summary = nlohmann::json::parse(slurp(dir.dir() / "summary.json"));
  std::cout << "Sakae, 48 brigades + station, 100 fires, " << mode << ": team think time per cycle median "
            << median << " ms (on CPU " << cpu << " ms), max " << max
            << " ms (think-time 1000 ms); peak memory " << mb << " MB; final score " << summary["final_score"]
            << "\n";
  EXPECT_EQ(std::stoi(m[3]), 100);
  // On one thread a cycle's CPU time is at most its wall time, so the medians are in that order too.
  EXPECT_GT(cpu, 0.0);
  EXPECT_LE(cpu, median + 0.05);
  EXPECT_LE(mb, 300.0);
  // The think time is quoted, not asserted (a wall time on a shared machine): what must hold is that every
  // command arrived in its cycle, i.e. the kernel rejected none (a late one is rejected for its time).
  // The radio's noise (comms-05-medium's, the kernel's default) is counted beside them but rejects nothing.
  for (const auto& [reason, n] : summary["rejected"].items()) {
    if (reason != "noise-failure" && reason != "noise-dropout")
      ADD_FAILURE() << "rejected " << n << ": " << reason;
  }
}

TEST(FireTeamSakae, CentreModeThinkTimeAndMemory) {
  measure("centre");
}
TEST(FireTeamSakae, DecentralisedModeThinkTimeAndMemory) {
  measure("decentralised");
}

}  // namespace
}  // namespace rcrs::agent::e2e
