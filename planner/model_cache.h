#pragma once
/// @file Memo of the single-agent models of SPATAP / SPATAP-Ext, shared by the planners of one process.
///
/// An agent's local model, its value function without presence mass and its Boltzmann occupancy are a pure
/// function of the node graph (the world and its cluster contraction), the agent's node, the task rewards
/// and the model options. A team plan builds one model per agent per level, and in decentralised play every
/// brigade of a process builds the same team plan from (nearly) the same knowledge, so the same models are
/// built again and again: on Sakae with 48 brigades, 48 plans a cycle each built 48 models. The cache keeps
/// them, keyed by the exact inputs (every input is part of the key and compared on a hit, so a hit returns
/// what a build would have returned, to the last bit). A planner without a shared cache keeps its own, so a
/// model also survives from one cycle to the next while its inputs stay the same.
///
/// A model's shape (its states, edges, tasks and horizon) depends on the rewards only through which nodes are
/// tasks (reward > 0); their values enter only its reward vector and what is solved on it. Fire confidences
/// decay and water needs grow every cycle, so the rewards of one cycle are rarely those of the last while the
/// burning buildings are the same: the cache also keeps shapes, keyed by the inputs but the reward values,
/// and a model whose shape it holds is the shape with the new rewards, solved again (the breadth-first search,
/// the shortest-path pruning and their allocations are skipped; the result is the same to the last bit).
///
/// Thread-safe: the agents of a process may plan on several threads (`team.threads`). Lookups and stores take
/// a lock; a model is built and solved outside it. The cache is bounded by an estimate of its bytes; the least
/// recently used entries go first.

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <list>
#include <memory>
#include <mutex>
#include <span>
#include <unordered_map>
#include <vector>

#include "planner/static_task_model.h"

namespace rcrs::planner {

/// What the cache holds for one agent: its model, values without presence mass and occupancy.
struct CachedAgentModel {
  LocalModel model;           ///< build_local_model's result.
  StaticTaskValues values;    ///< solve_static_tasks without presence factor (empty when not asked for).
  Eigen::MatrixXd occupancy;  ///< boltzmann_occupancy (empty when not asked for).
};

/// The inputs of a model but the agent's node, as exact key material (shared by the agents of one level).
class ModelContext {
 public:
  /// The graph's contraction, the non-zero rewards (node and bit pattern), the options, gamma and tau and
  /// whether the occupancy is wanted; `values` false: the entry is the model alone (no value iteration, no
  /// occupancy: a planner that ranks tasks by their distance only).
  ModelContext(const NodeGraph& graph, std::span<const double> reward, const LocalModelOptions& options,
               double gamma, double tau, bool occupancy, bool values = true);
  /// True when both describe the same inputs.
  bool operator==(const ModelContext& other) const { return hash_ == other.hash_ && key_ == other.key_; }
  /// The key's hash.
  std::uint64_t hash() const { return hash_; }
  /// True when the occupancy is part of the entry.
  bool occupancy() const { return occupancy_; }
  /// True when the values are part of the entry.
  bool values() const { return values_; }
  /// The key of the shape: the inputs but the reward values, gamma, tau and the occupancy (the task nodes
  /// instead of the rewards), shared by the contexts made from it.
  const std::shared_ptr<const std::vector<std::uint64_t>>& shape_key() const { return shape_key_; }
  /// The shape key's hash.
  std::uint64_t shape_hash() const { return shape_hash_; }
  /// Estimated bytes of the key material (both keys).
  std::size_t bytes() const {
    return sizeof(ModelContext) + (key_.size() + shape_key_->size()) * sizeof(std::uint64_t);
  }

 private:
  std::vector<std::uint64_t> key_;
  std::uint64_t hash_ = 0;
  bool occupancy_ = false;
  bool values_ = true;
  std::shared_ptr<const std::vector<std::uint64_t>> shape_key_;
  std::uint64_t shape_hash_ = 0;
};

/// Counters of a cache.
struct ModelCacheStats {
  std::uint64_t hits = 0;       ///< Models returned from the cache.
  std::uint64_t misses = 0;     ///< Models built.
  std::uint64_t evictions = 0;  ///< Entries dropped for space.
  std::uint64_t shape_hits = 0;  ///< Models built on a kept shape (of the misses).
  std::size_t entries = 0;      ///< Entries held now.
  std::size_t bytes = 0;        ///< Estimated bytes held now.
  /// Adds another cache's counters (the caches of several maps together).
  ModelCacheStats& operator+=(const ModelCacheStats& o) {
    hits += o.hits;
    misses += o.misses;
    evictions += o.evictions;
    shape_hits += o.shape_hits;
    entries += o.entries;
    bytes += o.bytes;
    return *this;
  }
};

/// The memo. get() returns the cached entry or builds, stores and returns it.
class ModelCache {
 public:
  /// A cache of at most about `max_bytes` (estimated); `shapes`: also keep model shapes (off: every miss
  /// builds, as before the shapes; for measurements).
  explicit ModelCache(std::size_t max_bytes = 8u << 20, bool shapes = true);
  /// The entry for an agent at `start_node` in `context`: on a miss the model is the kept shape with these
  /// rewards, or else built by build_local_model (and its shape kept); then solve_static_tasks (and
  /// boltzmann_occupancy) when the context asks for them.
  std::shared_ptr<const CachedAgentModel> get(const std::shared_ptr<const ModelContext>& context,
                                              const NodeGraph& graph, int start_node,
                                              std::span<const double> reward, const LocalModelOptions& options,
                                              double gamma, double tau, LocalModelScratch& scratch);
  /// Counters.
  ModelCacheStats stats() const;

 private:
  /// Items in least-recently-used order with a hash index: a hit moves its item to the front, eviction takes
  /// from the back (no sort).
  template <typename V>
  class Lru {
   public:
    /// The value under `key` for which `same(value)` holds, made the most recent; nullptr when none.
    template <typename Same>
    V* find(std::uint64_t key, Same&& same) {
      const auto [lo, hi] = index_.equal_range(key);
      for (auto it = lo; it != hi; ++it) {
        if (same(it->second->value)) {
          order_.splice(order_.begin(), order_, it->second);
          return &it->second->value;
        }
      }
      return nullptr;
    }
    /// Stores `value` as the most recent item.
    void put(std::uint64_t key, V value, std::size_t bytes) {
      order_.push_front(Item{key, std::move(value), bytes});
      index_.emplace(key, order_.begin());
      bytes_ += bytes;
    }
    /// Drops the least recent items until the items' bytes are at most `target`.
    void shrink(std::size_t target, std::uint64_t& evictions) {
      while (bytes_ > target && !order_.empty()) {
        const auto last = std::prev(order_.end());
        const auto [lo, hi] = index_.equal_range(last->key);
        for (auto it = lo; it != hi; ++it) {
          if (it->second == last) {
            index_.erase(it);
            break;
          }
        }
        bytes_ -= last->bytes;
        order_.erase(last);
        ++evictions;
      }
    }
    /// Items held.
    std::size_t size() const { return order_.size(); }
    /// Their estimated bytes.
    std::size_t bytes() const { return bytes_; }

   private:
    struct Item {
      std::uint64_t key;
      V value;
      std::size_t bytes;
    };
    std::list<Item> order_;
    std::unordered_multimap<std::uint64_t, typename std::list<Item>::iterator> index_;
    std::size_t bytes_ = 0;
  };
  struct Entry {
    std::shared_ptr<const ModelContext> context;
    int start = 0;
    std::shared_ptr<const CachedAgentModel> value;
  };
  struct Shape {
    std::shared_ptr<const std::vector<std::uint64_t>> key;
    int start = 0;
    std::shared_ptr<const LocalModel> model;  // rewards as first built (replaced on use)
  };
  /// The kept shape for `start_node` in `context`, or nullptr (the lock held).
  std::shared_ptr<const LocalModel> find_shape(const ModelContext& context, int start_node);
  void keep_shape(const ModelContext& context, int start_node, const LocalModel& model);
  void evict();

  mutable std::mutex mutex_;  // guards everything below
  std::size_t max_bytes_;
  bool shapes_on_ = true;
  Lru<Entry> entries_;
  Lru<Shape> shapes_;
  ModelCacheStats stats_;
};

}  // namespace rcrs::planner
