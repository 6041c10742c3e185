#pragma once
/// @file The per-cycle decision log: one JSON object per line (cycle, agent, role, mode, planner status and
/// time, targets, the action taken and why, the fires it believes in, its own water and position) for
/// rcrs-replay and plots.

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
class DecisionLog {
 public:
  /// Opens (truncates) `path`; throws std::runtime_error naming the file when it cannot.
  explicit DecisionLog(const std::string& path);
  /// Writes one record as one line (flushed).
  void write(const DecisionRecord& record);
  /// Lines written.
  std::size_t lines() const;
  /// The JSON text of one record (no newline).
  static std::string to_json(const DecisionRecord& record);

 private:
  mutable std::mutex mutex_;  // guards out_ and lines_
  std::ofstream out_;
  std::size_t lines_ = 0;
};

}  // namespace rcrs::agent
