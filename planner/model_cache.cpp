#include "planner/model_cache.h"

#include <algorithm>

#include "planner/key_words.h"

namespace rcrs::planner {

namespace {

using key::bits;
using key::mix;
using key::word;

std::size_t bytes_of(const CachedAgentModel& m) {
  std::size_t b = sizeof(CachedAgentModel);
  b += m.model.node.size() * (sizeof(int) + sizeof(double) + sizeof(m.model.adj[0]));
  for (const auto& a : m.model.adj) {
    b += a.size() * sizeof(a[0]);
  }
  b += m.model.tasks.size() * sizeof(int);
  b += static_cast<std::size_t>(m.values.v.size() + m.occupancy.size()) * sizeof(double);
  return b;
}

}  // namespace

ModelContext::ModelContext(const NodeGraph& graph, std::span<const double> reward,
                           const LocalModelOptions& options, double gamma, double tau, bool occupancy)
    : occupancy_(occupancy) {
  key_ = {word(graph.world().size()),
          word(graph.node_count()),
          word(options.dynamic_horizon ? 1 : 0),
          word(options.k),
          word(options.horizon),
          word(options.horizon_cap),
          word(options.pruning ? 1 : 0),
          word(options.total_tasks),
          bits(gamma),
          bits(occupancy ? tau : 0.0),
          word(occupancy ? 1 : 0),
          word(static_cast<int>(graph.contraction().size()))};
  for (const int v : graph.contraction()) {
    key_.push_back(word(v));
  }
  for (std::size_t i = 0; i < reward.size(); ++i) {
    if (reward[i] != 0.0) {
      key_.push_back(i);
      key_.push_back(bits(reward[i]));
    }
  }
  hash_ = key::hash(key_);
}

ModelCache::ModelCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

std::shared_ptr<const CachedAgentModel> ModelCache::get(const std::shared_ptr<const ModelContext>& context,
                                                        const NodeGraph& graph, int start_node,
                                                        std::span<const double> reward,
                                                        const LocalModelOptions& options, double gamma,
                                                        double tau, LocalModelScratch& scratch) {
  const std::uint64_t key = mix(context->hash(), word(start_node));
  const auto [lo, hi] = entries_.equal_range(key);
  for (auto it = lo; it != hi; ++it) {
    if (it->second.start == start_node &&
        (it->second.context == context || *it->second.context == *context)) {
      it->second.used = ++tick_;
      ++stats_.hits;
      return it->second.value;
    }
  }
  ++stats_.misses;
  auto built = std::make_shared<CachedAgentModel>();
  built->model = build_local_model(graph, start_node, reward, options, scratch);
  built->values = solve_static_tasks(built->model, gamma, nullptr);
  if (context->occupancy()) {
    built->occupancy = boltzmann_occupancy(built->model, built->values, gamma, tau);
  }
  Entry e{context, start_node, built, bytes_of(*built), ++tick_};
  bytes_ += e.bytes;
  entries_.emplace(key, std::move(e));
  if (bytes_ > max_bytes_) {
    evict();
  }
  return built;
}

void ModelCache::evict() {
  // Drops the least recently used entries until the cache holds at most three quarters of its bound.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> by_use;  // (used, key)
  by_use.reserve(entries_.size());
  for (const auto& [key, e] : entries_) {
    by_use.emplace_back(e.used, key);
  }
  std::sort(by_use.begin(), by_use.end());
  const std::size_t target = max_bytes_ / 4 * 3;
  for (const auto& [used, key] : by_use) {
    if (bytes_ <= target) {
      break;
    }
    const auto [lo, hi] = entries_.equal_range(key);
    for (auto it = lo; it != hi; ++it) {
      if (it->second.used == used) {
        bytes_ -= it->second.bytes;
        entries_.erase(it);
        ++stats_.evictions;
        break;
      }
    }
  }
}

ModelCacheStats ModelCache::stats() const {
  ModelCacheStats s = stats_;
  s.entries = entries_.size();
  s.bytes = bytes_;
  return s;
}

}  // namespace rcrs::planner
