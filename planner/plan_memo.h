#pragma once
/// @file Memo of whole plans, shared by the planners of one process.
///
/// In decentralised play every brigade of a process plans the whole team from its own knowledge. The radio
/// makes that knowledge the same for many of them: on Sakae with 48 brigades, 43 % of the team plans of a
/// game are asked for a state another brigade of the process already planned in the same cycle. A planner
/// that is *pure* (its plan is a function of the world, its parameters and the state alone: no randomness
/// between calls, no history; `Planner::pure()`) may then return the stored plan instead of solving again.
///
/// The key is exact: the planner's name, its world, every parameter's value and every state field a planner
/// reads (agent vertices, burning, water need and fire confidence with whether each is given, steps left;
/// not `cycle`, a log label, and not `agent_water`, which planners never read: state.h). A hit compares
/// the whole key, so it returns what a solve would have returned. Only complete plans are kept: status
/// exact or approximate, and the deadline not yet passed when the plan was done, so no deadline check
/// inside the solve fired and the plan is the one an unlimited budget gives.
///
/// No agent reads another's knowledge through it: a plan comes back only for a state equal to the caller's
/// own, i.e. the caller gets exactly what it would have computed. Thread-safe (the agents of a process may
/// plan on several threads: `team.threads`); bounded by an estimate of its bytes, oldest entries first out.

#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "planner/planner.h"

namespace rcrs::planner {

/// The exact inputs of one plan() call, as key material.
class PlanKey {
 public:
  /// The key of `planner` (name, world, parameters) planning `state`.
  PlanKey(const Planner& planner, const State& state);
  /// True when both describe the same inputs.
  bool operator==(const PlanKey& other) const { return hash_ == other.hash_ && words_ == other.words_; }
  /// The hash of the key.
  std::uint64_t hash() const { return hash_; }
  /// Bytes the key holds.
  std::size_t bytes() const { return words_.size() * sizeof(std::uint64_t); }

 private:
  std::vector<std::uint64_t> words_;
  std::uint64_t hash_ = 0;
};

/// Counters of a memo.
struct PlanMemoStats {
  std::uint64_t hits = 0;       ///< Plans returned from the memo.
  std::uint64_t misses = 0;     ///< Look-ups that found nothing.
  std::uint64_t stored = 0;     ///< Plans stored.
  std::uint64_t evictions = 0;  ///< Plans dropped for space.
  std::size_t entries = 0;      ///< Plans held now.
  std::size_t bytes = 0;        ///< Estimated bytes held now.
  /// Adds another memo's counters (the memos of several maps together).
  PlanMemoStats& operator+=(const PlanMemoStats& o) {
    hits += o.hits;
    misses += o.misses;
    stored += o.stored;
    evictions += o.evictions;
    entries += o.entries;
    bytes += o.bytes;
    return *this;
  }
};

/// The memo.
class PlanMemo {
 public:
  /// A memo of at most about `max_bytes` (estimated).
  explicit PlanMemo(std::size_t max_bytes = 4u << 20);
  /// The plan stored for `key`, if any (counts a hit or a miss).
  std::optional<Plan> find(const PlanKey& key);
  /// Stores `plan` for `key` (replacing an equal key's); drops the oldest plans beyond the bound.
  void put(const PlanKey& key, const Plan& plan);
  /// Counters.
  PlanMemoStats stats() const;

 private:
  struct Entry {
    PlanKey key;
    Plan plan;
    std::size_t bytes = 0;
  };
  using Index = std::unordered_multimap<std::uint64_t, std::list<Entry>::iterator>;
  /// The index entry of `key`, or index_.end().
  Index::iterator locate(const PlanKey& key);

  mutable std::mutex mutex_;  // guards everything below (find and put may come from several threads)
  std::list<Entry> entries_;  // newest first
  Index index_;
  std::size_t max_bytes_;
  std::size_t bytes_ = 0;
  PlanMemoStats stats_;
};

}  // namespace rcrs::planner
