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
  b += m.node.size() * (2 * sizeof(int) + sizeof(double) + sizeof(std::size_t));  // node, hops, reward, row
  b += m.adj.edge_count() * sizeof(LocalAdjacency::Edge);
  b += m.tasks.size() * sizeof(int);
  return b;
}

std::size_t bytes_of(const CachedAgentModel& m) {
  return sizeof(CachedAgentModel) + bytes_of(m.model) +
         static_cast<std::size_t>(m.values.v.size() + m.occupancy.size()) * sizeof(double);
}

}  // namespace

ModelContext::ModelContext(const NodeGraph& graph, std::span<const double> reward,
                           const LocalModelOptions& options, double gamma, double tau, bool occupancy,
                           bool values)
    : occupancy_(occupancy && values), values_(values) {
  // The shape's key: the graph's contraction, the options and the task nodes. The model's key: the same
  // words but the task nodes, then gamma, tau, the occupancy and every non-zero reward with its bit pattern.
  auto shape = std::make_shared<std::vector<std::uint64_t>>(std::initializer_list<std::uint64_t>{
      word(graph.world().size()), word(graph.node_count()), word(options.dynamic_horizon ? 1 : 0),
      word(options.k), word(options.horizon), word(options.horizon_cap), word(options.pruning ? 1 : 0),
      word(options.total_tasks), word(static_cast<int>(graph.contraction().size()))});
  for (const int v : graph.contraction()) {
    shape->push_back(word(v));
  }
  key_ = *shape;
  key_.push_back(bits(values ? gamma : 0.0));
  key_.push_back(bits(occupancy_ ? tau : 0.0));
  key_.push_back(word((occupancy_ ? 1 : 0) | (values ? 2 : 0)));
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
  auto same = [&](const Entry& x) {
    return x.start == start_node && (x.context == context || *x.context == *context);
  };
  std::shared_ptr<const LocalModel> shape;
  {
    // The lookups under the lock; the build and the solve outside it, so the agents of other threads are
    // not held up (two of them may build the same model at once: both get the same values to the bit).
    const std::lock_guard lock(mutex_);
    if (const Entry* e = entries_.find(key, same)) {
      ++stats_.hits;
      return e->value;
    }
    ++stats_.misses;
    if (shapes_on_) shape = find_shape(*context, start_node);
    if (shape) ++stats_.shape_hits;
  }
  auto built = std::make_shared<CachedAgentModel>();
  if (shape) {
    // The shape with these rewards: what build_local_model would give (its rewards are task_reward at each
    // state's node).
    built->model = *shape;
    for (int i = 0; i < built->model.size(); ++i) {
      built->model.reward[i] = reward[static_cast<std::size_t>(built->model.node[static_cast<std::size_t>(i)])];
    }
  } else {
    built->model = build_local_model(graph, start_node, reward, options, scratch);
  }
  if (context->values()) built->values = solve_static_tasks(built->model, gamma, nullptr);
  if (context->occupancy()) {
    built->occupancy = boltzmann_occupancy(built->model, built->values, gamma, tau);
  }
  const std::lock_guard lock(mutex_);
  if (const Entry* e = entries_.find(key, same)) return e->value;  // another thread stored it meanwhile
  if (!shape && shapes_on_ && find_shape(*context, start_node) == nullptr) keep_shape(*context, start_node, built->model);
  // An entry keeps its context alive: its key counts in full for every entry (the entries of one level share
  // it, so the estimate errs on the large side, as for shapes).
  entries_.put(key, Entry{context, start_node, built}, bytes_of(*built) + context->bytes());
  if (entries_.bytes() + shapes_.bytes() > max_bytes_) {
    evict();
  }
  return built;
}

std::shared_ptr<const LocalModel> ModelCache::find_shape(const ModelContext& context, int start_node) {
  const Shape* s = shapes_.find(mix(context.shape_hash(), word(start_node)), [&](const Shape& x) {
    return x.start == start_node && (x.key == context.shape_key() || *x.key == *context.shape_key());
  });
  return s != nullptr ? s->model : nullptr;
}

void ModelCache::keep_shape(const ModelContext& context, int start_node, const LocalModel& model) {
  // The context's shape key is shared, not copied (the shapes of one level all point to it); each shape
  // counts it in full, so the estimate errs on the large side.
  const std::size_t bytes = sizeof(Shape) + bytes_of(model) + context.shape_key()->size() * sizeof(std::uint64_t);
  shapes_.put(mix(context.shape_hash(), word(start_node)),
              Shape{context.shape_key(), start_node, std::make_shared<const LocalModel>(model)}, bytes);
}

void ModelCache::evict() {
  // Shapes may hold a quarter of the bound (they serve the next cycles, models mostly the agents of this
  // one); then the least recently used models go until the cache holds at most three quarters of its
  // bound, and shapes after them if that is not enough.
  const std::size_t target = max_bytes_ / 4 * 3;
  shapes_.shrink(max_bytes_ / 4, stats_.evictions);
  entries_.shrink(target > shapes_.bytes() ? target - shapes_.bytes() : 0, stats_.evictions);
  shapes_.shrink(target > entries_.bytes() ? target - entries_.bytes() : 0, stats_.evictions);
}

ModelCacheStats ModelCache::stats() const {
  const std::lock_guard lock(mutex_);
  ModelCacheStats s = stats_;
  s.entries = entries_.size();
  s.bytes = entries_.bytes() + shapes_.bytes();
  return s;
}

}  // namespace rcrs::planner
