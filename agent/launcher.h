#pragma once
/// @file The `rcrs-fire-agent` launcher: command line and config file into AgentSettings, one io_context run by
/// `launcher.threads` threads, the agents on connections of `launcher.agents-per-connection` each (default:
/// one rcrs::SharedConnection per thread; 1: a connection each), each connection on its own strand (brigades
/// and stations; a count of -1 connects until the kernel answers "No more agents"), a summary at the end
/// (exits, the team's think time per cycle, connections, peak memory) and the exit code.

#include <string>
#include <vector>

#include "agent/base_agent.h"

namespace rcrs::agent {

/// Exit codes of the launcher.
enum LauncherExit : int {
  kExitNormal = 0,       ///< Every agent's run ended with Shutdown (or "No more agents" when counting up).
  kExitAgentFailed = 1,  ///< Some agent was refused, lost the kernel or got garbage.
  kExitBadUsage = 2,     ///< Bad flags or configuration; nothing was connected.
};

/// Summary of a finished run (returned for tests and printed by the launcher).
struct LauncherReport {
  int exit_code = kExitNormal;     ///< The process exit code.
  std::vector<AgentExit> exits;    ///< One per agent started.
  std::vector<std::string> roles;  ///< Role per agent.
  std::vector<EntityId> ids;       ///< Entity id per agent (0 when never connected).
  /// Median over cycles of the team's think time per cycle: the wall time during which some agent of the
  /// process was handling its sense (CycleTimes::busy_ms).
  double think_median_ms = 0;
  double think_p99_ms = 0;         ///< 99th percentile over cycles (nearest rank).
  double think_max_ms = 0;         ///< Max over cycles.
  double handling_median_ms = 0;   ///< Median over cycles of the agents' handling times summed.
  double handling_max_ms = 0;      ///< Max over cycles.
  /// Median over cycles of the handlings' own CPU time summed (CycleTimes::cpu_ms): think time but the waits
  /// for a core.
  double cpu_median_ms = 0;
  int threads = 1;                 ///< Threads the agents ran on.
  int connections = 0;             ///< TCP connections to the kernel opened (launcher.agents-per-connection).
  int cycles = 0;                  ///< Cycles measured.
  long peak_rss_kb = 0;            ///< Peak resident set of the process (kB).
};

/// The command line read into settings, or the reason to exit at once.
struct CommandLine {
  AgentSettings settings;       ///< Defaults < config file < --set (in order) < flags.
  bool run = false;             ///< False: exit now with `exit_code` (help or a list printed, or an error).
  int exit_code = kExitNormal;  ///< The exit code when not running.
};

/// Reads the command line (argv[0] included). Every value flag is generated from the config table
/// (config_keys(), a key's `flags`) and checked by it like a file's value; besides them -c/--config, --set,
/// --list-planners, --print-config and --help. Help and lists go to stdout; errors, naming the key, the value
/// and where it came from, go to `log`, whose level is then set to launcher.log-level.
CommandLine read_command_line(const std::vector<std::string>& args, spdlog::logger& log);

/// Runs the launcher with command-line arguments (argv[0] included); returns the exit code.
int run_launcher(int argc, char** argv);

/// Runs the launcher and returns the full report (used by run_launcher and by tests).
LauncherReport run_launcher_report(const std::vector<std::string>& args);

}  // namespace rcrs::agent
