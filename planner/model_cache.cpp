#include "planner/model_cache.h"

#include <algorithm>

#include "planner/key_words.h"

namespace rcrs::planner {

namespace {

using key::bits;
using key::mix;
using key::word;

std::size_t bytes_of(const LocalModel& m) {
  std::size_t b = sizeof(LocalModel);
  b += m.node.size() * (sizeof(int) + sizeof(double) + sizeof(m.adj[0]));
  for (const auto& a : m.adj) {
    b += a.size() * sizeof(a[0]);
  }
  b += m.tasks.size() * sizeof(int);
  return b;
}

std::size_t bytes_of(const CachedAgentModel& m) {
  return sizeof(CachedAgentModel) + bytes_of(m.model) +
         static_cast<std::size_t>(m.values.v.size() + m.occupancy.size()) * sizeof(double);
}

// Drops the least recently used entries of `map` until `bytes` is at most `target`.
template <typename Map>
void drop_least_used(Map& map, std::size_t& bytes, std::size_t target, std::uint64_t& evictions) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> by_use;  // (used, key)
  by_use.reserve(map.size());
  for (const auto& [key, e] : map) {
    by_use.emplace_back(e.used, key);
  }
  std::sort(by_use.begin(), by_use.end());
  for (const auto& [used, key] : by_use) {
    if (bytes <= target) {
      break;
    }
    const auto [lo, hi] = map.equal_range(key);
    for (auto it = lo; it != hi; ++it) {
      if (it->second.used == used) {
        bytes -= it->second.bytes;
        map.erase(it);
        ++evictions;
        break;
      }
    }
  }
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
  // The shape: the same but the reward values, gamma, tau and the occupancy (words 8 to 10).
  auto shape = std::make_shared<std::vector<std::uint64_t>>(key_);
  shape->erase(shape->begin() + 8, shape->begin() + 11);
  for (std::size_t i = 0; i < reward.size(); ++i) {
    if (reward[i] != 0.0) {
      key_.push_back(i);
      key_.push_back(bits(reward[i]));
    }
    if (reward[i] > 0.0) {
      shape->push_back(i);  // a task node
    }
  }
  hash_ = key::hash(key_);
  shape_hash_ = key::hash(*shape);
  shape_key_ = std::move(shape);
}

ModelCache::ModelCache(std::size_t max_bytes, bool shapes) : max_bytes_(max_bytes), shapes_on_(shapes) {}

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
  if (const LocalModel* shape = shapes_on_ ? find_shape(*context, start_node) : nullptr) {
    // The shape with these rewards: what build_local_model would give (its rewards are task_reward at each
    // state's node).
    ++stats_.shape_hits;
    built->model = *shape;
    for (int i = 0; i < built->model.size(); ++i) {
      built->model.reward[i] = reward[static_cast<std::size_t>(built->model.node[static_cast<std::size_t>(i)])];
    }
  } else {
    built->model = build_local_model(graph, start_node, reward, options, scratch);
    if (shapes_on_) keep_shape(*context, start_node, built->model);
  }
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

const LocalModel* ModelCache::find_shape(const ModelContext& context, int start_node) {
  const auto [lo, hi] = shapes_.equal_range(mix(context.shape_hash(), word(start_node)));
  for (auto it = lo; it != hi; ++it) {
    if (it->second.start == start_node &&
        (it->second.key == context.shape_key() || *it->second.key == *context.shape_key())) {
      it->second.used = ++tick_;
      return it->second.model.get();
    }
  }
  return nullptr;
}

void ModelCache::keep_shape(const ModelContext& context, int start_node, const LocalModel& model) {
  // The context's shape key is shared, not copied (the shapes of one level all point to it); each shape
  // counts it in full, so the estimate errs on the large side.
  Shape s{context.shape_key(), start_node, std::make_shared<const LocalModel>(model), 0, ++tick_};
  s.bytes = sizeof(Shape) + bytes_of(model) + s.key->size() * sizeof(std::uint64_t);
  bytes_ += s.bytes;
  shapes_.emplace(mix(context.shape_hash(), word(start_node)), std::move(s));
}

void ModelCache::evict() {
  // Drops the least recently used models, then shapes, until the cache holds at most three quarters of its
  // bound (a shape outlives the models built on it: it is what the next cycle's rewards can still use).
  const std::size_t target = max_bytes_ / 4 * 3;
  drop_least_used(entries_, bytes_, target, stats_.evictions);
  drop_least_used(shapes_, bytes_, target, stats_.evictions);
}

ModelCacheStats ModelCache::stats() const {
  ModelCacheStats s = stats_;
  s.entries = entries_.size();
  s.bytes = bytes_;
  return s;
}

}  // namespace rcrs::planner
