#pragma once
/// @file The per-cycle decision log: one JSON object per line (cycle, agent, role, mode, planner status and
/// time, targets, the action taken and why, the fires it believes in, its own water and position) for
/// rcrs-replay and plots.

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

/// Brigade → ordered targets, as a team plan or a station's assignment gives them.
using TeamTargets = std::map<EntityId, std::vector<EntityId>>;
/// Such targets made once and shared read-only: every cycle that keeps a plan, and the decision records of
/// those cycles, hold the same ones.
using SharedTargets = std::shared_ptr<const TeamTargets>;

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
  SharedTargets targets;  ///< Brigade → ordered targets (own plan or assignment); null: none.
  std::string action;     ///< "rest", "move", "extinguish".
  EntityId target = 0;                                ///< Extinguish target or 0.
  int shot = 0;                                       ///< Extinguish: the water sent (0: not written).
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
/// An agent hands its record over and goes on: a writer thread of the log turns the records into lines and
/// writes them to the file in batches, when `flush_every` has passed since the last batch or
/// `kBatchRecords` records wait, so neither the JSON text nor the file's system calls fall in an agent's
/// handling (the process's other core does them while the kernel waits for the other agents). flush() writes
/// everything handed over so far before it returns, on the calling thread; the destructor stops the writer
/// and flushes (a normal exit, also after the kernel is lost or a stop signal).
class DecisionLog {
 public:
  /// Records that wake the writer before `flush_every` has passed.
  static constexpr std::size_t kBatchRecords = 256;

  /// Opens (truncates) `path` and starts the writer; throws std::runtime_error naming the file when it cannot
  /// be opened.
  explicit DecisionLog(const std::string& path,
                       std::chrono::milliseconds flush_every = std::chrono::milliseconds(250));
  /// Stops the writer and writes what is pending.
  ~DecisionLog();
  DecisionLog(const DecisionLog&) = delete;
  DecisionLog& operator=(const DecisionLog&) = delete;
  /// Hands one record over (to become one line); the writer writes it with its batch.
  void write(DecisionRecord record);
  /// Writes every record handed over so far to the file now (and flushes the file).
  void flush();
  /// Records handed over so far.
  std::size_t lines() const;
  /// The JSON text of one record (no newline).
  static std::string to_json(const DecisionRecord& record);

 private:
  void run_writer();
  /// Takes every waiting record and writes it (callers hold io_mutex_, so batches reach the file in order).
  void write_batch();

  mutable std::mutex mutex_;  // guards queue_, lines_, stop_, wake_
  std::condition_variable cv_;
  std::vector<DecisionRecord> queue_;
  std::size_t lines_ = 0;
  bool stop_ = false;
  bool wake_ = false;
  std::chrono::milliseconds flush_every_;
  std::mutex io_mutex_;  // guards out_ and the text buffer; taken before mutex_, never after
  std::ofstream out_;
  std::string text_;
  std::thread writer_;
};

}  // namespace rcrs::agent
