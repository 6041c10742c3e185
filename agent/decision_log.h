#pragma once
/// @file The per-cycle decision log: one JSON object per line (cycle, agent, role, mode, planner status and
/// time, targets, the action taken and why, the fires it believes in, its own water and position) for
/// rcrs-replay and plots.

#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// One agent's decision in one cycle.
struct DecisionRecord {
  int cycle = 0;        ///< Kernel step.
  EntityId agent = 0;   ///< Agent id.
  std::string role;     ///< "brigade" or "station".
  std::string mode;     ///< "centre", "decentralised", "assigned", "idle", ...
  std::string status;   ///< Planner status ("approximate", "timeout", ...) or "-".
  double plan_ms = 0;   ///< Planner wall time, ms.
  double think_ms = 0;  ///< Whole cycle handling, ms.
  int fires = 0;        ///< Fires planned for.
  std::map<EntityId, std::vector<EntityId>> targets;  ///< Brigade → ordered targets (own plan or assignment).
  std::string action;                                 ///< "rest", "move", "extinguish".
  EntityId target = 0;                                ///< Extinguish target or 0.
  std::string why;                                    ///< Executor's reason.
  int radio_bytes = 0;                                ///< Bytes spoken this cycle.
  std::vector<EntityId> believed_fires;               ///< Buildings the agent believes burning, ascending.
  int water = -1;                                     ///< Own tank as believed (brigades), −1: not written.
  EntityId position = 0;                              ///< Own area as believed (brigades), 0: not written.
  /// Brigades whose own plan covered them: the task cluster it gave them (−1 none); not written otherwise.
  std::optional<int> plan_cluster;
  /// With plan_cluster: true when their plan entry came from the planner's greedy fallback.
  std::optional<bool> plan_fallback;
  EntityId plan_next = 0;   ///< With plan_cluster: the planner's next area for them (0: none, not written).
  EntityId route_next = 0;  ///< A move's first step on the executor's own route (0: no move, not written).
  std::string replan;       ///< Why the own plan called the planner instead of keeping the last one ("": not
                            ///< written).
};

class WorldModel;

/// Fills the record's belief fields from the agent's world model: every building it believes burning (any
/// confidence) and, when the model has the agent's own entity with them, its water and position.
void note_beliefs(DecisionRecord& record, const WorldModel& world);

/// A JSON-lines sink shared by the agents of a process (thread-safe: whole lines, in the order written).
///
/// Lines are written to the file in batches: when `flush_every` has passed since the last batch, when 64 kB
/// are pending, on flush() and when the log is destroyed (a normal exit, also after the kernel is lost or a
/// stop signal). A write per line cost a system call per agent and cycle inside the cycle's think time.
class DecisionLog {
 public:
  /// Opens (truncates) `path`; throws std::runtime_error naming the file when it cannot.
  explicit DecisionLog(const std::string& path,
                       std::chrono::milliseconds flush_every = std::chrono::milliseconds(250));
  /// Writes what is pending.
  ~DecisionLog();
  DecisionLog(const DecisionLog&) = delete;
  DecisionLog& operator=(const DecisionLog&) = delete;
  /// Queues one record as one line; writes the batch when it is due.
  void write(const DecisionRecord& record);
  /// Writes every pending line to the file now.
  void flush();
  /// Lines written.
  std::size_t lines() const;
  /// The JSON text of one record (no newline).
  static std::string to_json(const DecisionRecord& record);

 private:
  void write_pending();  // with the lock held

  mutable std::mutex mutex_;  // guards everything below
  std::ofstream out_;
  std::string pending_;
  std::chrono::milliseconds flush_every_;
  std::chrono::steady_clock::time_point flushed_at_;
  std::size_t lines_ = 0;
};

}  // namespace rcrs::agent
