#include "planner/static_task_model.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace rcrs::planner {

NodeGraph::NodeGraph(const World& world) : world_(&world), node_of_(static_cast<std::size_t>(world.size())) {
  for (int v = 0; v < world.size(); ++v) {
    node_of_[static_cast<std::size_t>(v)] = v;
  }
}

void NodeGraph::set_clusters(const std::vector<std::vector<int>>& clusters) {
  for (int v : contracted_) {
    node_of_[static_cast<std::size_t>(v)] = v;
  }
  contracted_.clear();
  contraction_.clear();
  cluster_adjacency_.assign(clusters.size(), {});
  const int base = world_->size();
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    contraction_.push_back(static_cast<int>(clusters[c].size()));
    contraction_.insert(contraction_.end(), clusters[c].begin(), clusters[c].end());
    for (int v : clusters[c]) {
      node_of_[static_cast<std::size_t>(v)] = base + static_cast<int>(c);
      contracted_.push_back(v);
    }
  }
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    std::vector<Neighbour>& adj = cluster_adjacency_[c];
    const int self = base + static_cast<int>(c);
    for (int v : clusters[c]) {
      for (const Neighbour& n : world_->neighbours(v)) {
        const int other = node_of(n.vertex);
        if (other == self) {
          continue;
        }
        auto it =
            std::find_if(adj.begin(), adj.end(), [other](const Neighbour& x) { return x.vertex == other; });
        if (it == adj.end()) {
          adj.push_back({other, n.length_mm});
        } else {
          it->length_mm = std::min(it->length_mm, n.length_mm);
        }
      }
    }
    std::sort(adj.begin(), adj.end(),
              [](const Neighbour& a, const Neighbour& b) { return a.vertex < b.vertex; });
  }
}

namespace {

// A 4-ary min-heap of (distance, state) with lazy deletion: half the depth of a binary heap, and a pop
// compares four children in one cache line. Ties come out in another order than std::push_heap's, which no
// result depends on: a Dijkstra's settled distances are the least float path sums whatever the order, and
// mark_shortest_paths reads only those.
class QuadHeap {
 public:
  using Item = std::pair<double, int>;
  bool empty() const { return items_.empty(); }
  void clear() { items_.clear(); }
  void push(double d, int v) {
    std::size_t i = items_.size();
    items_.emplace_back(d, v);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (items_[parent].first <= d) break;
      items_[i] = items_[parent];
      i = parent;
    }
    items_[i] = {d, v};
  }
  Item pop() {
    const Item top = items_.front();
    const Item last = items_.back();
    items_.pop_back();
    const std::size_t n = items_.size();
    if (n == 0) return top;
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = std::min(first + 4, n);
      for (std::size_t c = first + 1; c < end; ++c) {
        if (items_[c].first < items_[best].first) best = c;
      }
      if (items_[best].first >= last.first) break;
      items_[i] = items_[best];
      i = best;
    }
    items_[i] = last;
    return top;
  }

 private:
  std::vector<Item> items_;
};

// Dijkstra inside a local model into `dist` (resized); with `targets`, it stops once all of them are settled
// (farther states keep +inf). The target marks and the heap are per-thread scratch, so a call allocates
// nothing once the buffers have grown.
void local_dijkstra(const LocalModel& m, int source, std::span<const int> targets, std::vector<double>& dist) {
  dist.assign(static_cast<std::size_t>(m.size()), std::numeric_limits<double>::infinity());
  thread_local std::vector<std::uint8_t> wanted;
  thread_local QuadHeap heap;
  wanted.clear();
  heap.clear();
  std::size_t remaining = 0;
  if (!targets.empty()) {
    wanted.assign(static_cast<std::size_t>(m.size()), 0);
    for (int t : targets) {
      if (!wanted[static_cast<std::size_t>(t)]) {
        ++remaining;
      }
      wanted[static_cast<std::size_t>(t)] = 1;
    }
  }
  dist[static_cast<std::size_t>(source)] = 0;
  heap.push(0.0, source);
  while (!heap.empty()) {
    const auto [d, u] = heap.pop();
    if (d > dist[static_cast<std::size_t>(u)]) {
      continue;
    }
    if (!wanted.empty() && wanted[static_cast<std::size_t>(u)]) {
      wanted[static_cast<std::size_t>(u)] = 0;
      if (--remaining == 0) {
        break;
      }
    }
    for (const auto& [w, len] : m.adj[static_cast<std::size_t>(u)]) {
      const double nd = d + len;
      if (nd < dist[static_cast<std::size_t>(w)]) {
        dist[static_cast<std::size_t>(w)] = nd;
        heap.push(nd, w);
      }
    }
  }
}

std::vector<double> local_dijkstra(const LocalModel& m, int source) {
  std::vector<double> dist;
  local_dijkstra(m, source, {}, dist);
  return dist;
}

// Marks every state on some shortest path source -> target, walking back from the target along tight edges
// (dist[w] + len(w, u) == dist[u]). Only exact for states whose distance is final (settled before target).
void mark_shortest_paths(const LocalModel& m, const std::vector<double>& dist, int target,
                         std::vector<std::uint8_t>& keep, std::vector<std::uint8_t>& seen,
                         std::vector<int>& stack) {
  constexpr double kEps = 1e-6;
  if (!std::isfinite(dist[static_cast<std::size_t>(target)])) {
    return;
  }
  // `seen` is all 0 on entry and on return: only the states this walk marked are cleared again.
  thread_local std::vector<int> marked;
  marked.assign(1, target);
  stack.assign(1, target);
  seen[static_cast<std::size_t>(target)] = 1;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    keep[static_cast<std::size_t>(u)] = 1;
    for (const auto& [w, len] : m.adj[static_cast<std::size_t>(u)]) {
      const double dw = dist[static_cast<std::size_t>(w)];
      if (seen[static_cast<std::size_t>(w)] || !std::isfinite(dw)) {
        continue;
      }
      if (dw + len <= dist[static_cast<std::size_t>(u)] + kEps && dw < dist[static_cast<std::size_t>(u)]) {
        seen[static_cast<std::size_t>(w)] = 1;
        marked.push_back(w);
        stack.push_back(w);
      }
    }
  }
  for (const int v : marked) {
    seen[static_cast<std::size_t>(v)] = 0;
  }
}

// Keeps only local states with keep[i]; re-indexes everything.
LocalModel compact(const LocalModel& m, const std::vector<std::uint8_t>& keep) {
  std::vector<int> new_index(static_cast<std::size_t>(m.size()), -1);
  LocalModel out;
  out.node.reserve(static_cast<std::size_t>(std::count(keep.begin(), keep.end(), std::uint8_t{1})));
  for (int i = 0; i < m.size(); ++i) {
    if (keep[static_cast<std::size_t>(i)]) {
      new_index[static_cast<std::size_t>(i)] = static_cast<int>(out.node.size());
      out.node.push_back(m.node[static_cast<std::size_t>(i)]);
    }
  }
  // Exactly the kept edges: a model is kept in the memo, and the ball's edge count would reserve many times
  // what the pruned model holds (the memo's byte estimate counts edges held, not reserved).
  std::size_t kept_edges = 0;
  for (int i = 0; i < m.size(); ++i) {
    if (new_index[static_cast<std::size_t>(i)] < 0) continue;
    for (const auto& [w, len] : m.adj[static_cast<std::size_t>(i)]) {
      if (new_index[static_cast<std::size_t>(w)] >= 0) ++kept_edges;
    }
  }
  out.adj.reserve(out.node.size(), kept_edges);
  out.reward.resize(static_cast<Eigen::Index>(out.node.size()));
  for (int i = 0; i < m.size(); ++i) {  // kept states in order, so the rows open in order
    const int ni = new_index[static_cast<std::size_t>(i)];
    if (ni < 0) {
      continue;
    }
    out.reward[ni] = m.reward[i];
    out.adj.open_row();
    for (const auto& [w, len] : m.adj[static_cast<std::size_t>(i)]) {
      const int nw = new_index[static_cast<std::size_t>(w)];
      if (nw >= 0) {
        out.adj.add(nw, len);
      }
    }
  }
  for (int t : m.tasks) {
    if (new_index[static_cast<std::size_t>(t)] >= 0) {
      out.tasks.push_back(new_index[static_cast<std::size_t>(t)]);
    }
  }
  out.start = new_index[static_cast<std::size_t>(m.start)];
  out.horizon = m.horizon;
  return out;
}

}  // namespace

namespace {

// Clears the scratch entries of a model's nodes on scope exit (also when a step throws), so the scratch is
// all -1 between calls.
class ScratchReset {
 public:
  ScratchReset(LocalModelScratch& scratch, const LocalModel& m) : scratch_(scratch), m_(m) {}
  ~ScratchReset() {
    for (int node : m_.node) {
      scratch_.local_of[static_cast<std::size_t>(node)] = -1;
    }
  }
  ScratchReset(const ScratchReset&) = delete;
  ScratchReset& operator=(const ScratchReset&) = delete;

 private:
  LocalModelScratch& scratch_;
  const LocalModel& m_;
};

// Breadth-first search by hops from the start (the static-task model moves one edge per step), to depth
// `limit` or until the wanted number of task nodes is found; fills node, tasks and horizon, and the local
// adjacency among the visited nodes (shortest parallel edge kept, no self edges) with the rewards. A node's
// row is written as the search expands it: every neighbour of it in the final ball has its local index by
// then (it was found before, or is found now; once the search stops nothing is found any more). The nodes
// it found but did not expand are linked afterwards. The rows are those of linking the ball after the
// search, entry for entry.
void breadth_first_ball(const NodeGraph& graph, int start_node, std::span<const double> task_reward,
                        const LocalModelOptions& options, int limit, LocalModelScratch& scratch, LocalModel& m) {
  std::vector<int> depth_of_local;
  auto discover = [&](int node, int depth) {
    scratch.local_of[static_cast<std::size_t>(node)] = static_cast<int>(m.node.size());
    m.node.push_back(node);
    depth_of_local.push_back(depth);
    if (task_reward[static_cast<std::size_t>(node)] > 0) {
      m.tasks.push_back(static_cast<int>(m.node.size()) - 1);
    }
  };
  discover(start_node, 0);
  int deepest_task = m.tasks.empty() ? -1 : 0;
  // The BFS may stop after k tasks (dynamic horizon) or once every task of the graph is found.
  const int wanted =
      options.total_tasks >= 0
          ? (options.dynamic_horizon ? std::min(options.k, options.total_tasks) : options.total_tasks)
          : (options.dynamic_horizon ? options.k : std::numeric_limits<int>::max());
  bool stop = static_cast<int>(m.tasks.size()) >= wanted;
  std::size_t expanded = 0;  // rows written
  for (std::size_t head = 0; head < m.node.size() && !stop; ++head) {
    const int u = m.node[head];
    const int du = depth_of_local[head];
    if (du >= limit) {
      break;
    }
    m.adj.open_row();
    ++expanded;
    graph.for_each_neighbour(u, [&](int w, double len) {
      int lw = scratch.local_of[static_cast<std::size_t>(w)];
      if (lw == -1) {
        if (stop) {
          return;  // beyond the ball
        }
        discover(w, du + 1);
        lw = static_cast<int>(m.node.size()) - 1;
        if (task_reward[static_cast<std::size_t>(w)] > 0) {
          deepest_task = du + 1;
          if (static_cast<int>(m.tasks.size()) >= wanted) {
            stop = true;
          }
        }
      }
      if (lw != static_cast<int>(head)) {
        m.adj.add_or_shorten(lw, len);
      }
    });
  }
  m.horizon = options.dynamic_horizon ? std::max(0, deepest_task) : limit;
  for (std::size_t i = expanded; i < m.node.size(); ++i) {
    m.adj.open_row();
    graph.for_each_neighbour(m.node[i], [&](int w, double len) {
      const int lw = scratch.local_of[static_cast<std::size_t>(w)];
      if (lw < 0 || lw == static_cast<int>(i)) {
        return;
      }
      m.adj.add_or_shorten(lw, len);
    });
  }
  m.reward.resize(static_cast<Eigen::Index>(m.node.size()));
  for (std::size_t i = 0; i < m.node.size(); ++i) {
    m.reward[static_cast<Eigen::Index>(i)] = task_reward[static_cast<std::size_t>(m.node[i])];
  }
}

// Step 3's pruning: keeps the states on shortest paths agent -> task and task -> later task. One Dijkstra
// from the agent (until every task is settled) and one from each task (until the later tasks are settled);
// the shortest-path DAGs are then walked back from each target.
LocalModel prune_to_shortest_paths(const LocalModel& m, int cap) {
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(m.size()), 0);
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(m.size()), 0);
  std::vector<int> stack;
  keep[static_cast<std::size_t>(m.start)] = 1;
  thread_local std::vector<double> dist;
  local_dijkstra(m, m.start, m.tasks, dist);
  for (int t : m.tasks) {
    mark_shortest_paths(m, dist, t, keep, seen, stack);
  }
  for (std::size_t a = 0; a + 1 < m.tasks.size(); ++a) {
    const std::span<const int> later(m.tasks.data() + a + 1, m.tasks.size() - a - 1);
    local_dijkstra(m, m.tasks[a], later, dist);
    for (int b : later) {
      mark_shortest_paths(m, dist, b, keep, seen, stack);
    }
  }
  for (int t : m.tasks) {
    keep[static_cast<std::size_t>(t)] = 1;
  }
  LocalModel out = compact(m, keep);
  // The pruned graph may need more hops than the BFS depth to reach a kept task.
  out.hops = hop_distances(out);
  int needed = 0;
  for (int t : out.tasks) {
    needed = std::max(needed, out.hops[static_cast<std::size_t>(t)]);
  }
  out.horizon = std::min(cap, std::max(out.horizon, needed));
  return out;
}

}  // namespace

LocalModel build_local_model(const NodeGraph& graph, int start_node, std::span<const double> task_reward,
                             const LocalModelOptions& options, LocalModelScratch& scratch) {
  const auto n_nodes = static_cast<std::size_t>(graph.node_count());
  if (scratch.local_of.size() < n_nodes) {
    scratch.local_of.assign(n_nodes, -1);
  }
  const int cap = std::max(0, options.horizon_cap);
  const int limit = options.dynamic_horizon ? cap : std::min(std::max(0, options.horizon), cap);
  LocalModel m;
  {
    const ScratchReset reset(scratch, m);
    breadth_first_ball(graph, start_node, task_reward, options, limit, scratch, m);
  }
  m.start = 0;
  if (options.pruning && !m.tasks.empty()) {
    return prune_to_shortest_paths(m, cap);
  }
  m.hops = hop_distances(m);
  return m;
}

Eigen::VectorXd move_values(const LocalModel& model, const StaticTaskValues& values, int k, double gamma,
                            const Eigen::MatrixXd* presence_factor) {
  Eigen::VectorXd w(model.size());
  move_values_into(model, values, k, gamma, presence_factor, w);
  return w;
}

void move_values_into(const LocalModel& model, const StaticTaskValues& values, int k, double gamma,
                      const Eigen::MatrixXd* presence_factor, Eigen::VectorXd& out) {
  const int t = values.horizon - k + 1;
  if (presence_factor != nullptr && t >= 1 && t < presence_factor->cols()) {
    out.noalias() = model.reward + gamma * presence_factor->col(t).cwiseProduct(values.v.col(k - 1));
  } else {
    out.noalias() = model.reward + gamma * values.v.col(k - 1);
  }
}

StaticTaskValues solve_static_tasks(const LocalModel& model, double gamma,
                                    const Eigen::MatrixXd* presence_factor) {
  StaticTaskValues out;
  out.horizon = model.horizon;
  const auto n = static_cast<Eigen::Index>(model.size());
  out.v.resize(n, model.horizon + 1);  // every column but the first is written below
  out.v.col(0).setZero();
  Eigen::VectorXd w(n);
  for (int k = 1; k <= model.horizon; ++k) {
    move_values_into(model, out, k, gamma, presence_factor, w);
    for (Eigen::Index s = 0; s < n; ++s) {
      double best = w[s];  // stay
      for (const auto& [a, len] : model.adj[static_cast<std::size_t>(s)]) {
        best = std::max(best, w[a]);
      }
      out.v(s, k) = best;
    }
  }
  return out;
}

Eigen::MatrixXd boltzmann_occupancy(const LocalModel& model, const StaticTaskValues& values, double gamma,
                                    double tau) {
  const int h = values.horizon;
  const auto n = static_cast<Eigen::Index>(model.size());
  Eigen::MatrixXd occ = Eigen::MatrixXd::Zero(n, h + 1);
  occ(model.start, 0) = 1.0;
  std::vector<double> q;
  Eigen::VectorXd w(n);
  for (int t = 0; t < h; ++t) {
    move_values_into(model, values, h - t, gamma, nullptr, w);
    for (Eigen::Index s = 0; s < n; ++s) {
      const double mass = occ(s, t);
      if (mass <= 0) {
        continue;
      }
      const auto& adj = model.adj[static_cast<std::size_t>(s)];
      q.assign(1, w[s]);
      for (const auto& [a, len] : adj) {
        q.push_back(w[a]);
      }
      const double qmax = *std::max_element(q.begin(), q.end());
      const double qmin = *std::min_element(q.begin(), q.end());
      const double temperature = tau * (qmax - qmin);
      double z = 0;
      for (double& x : q) {
        x = temperature > 1e-12 ? std::exp((x - qmax) / temperature) : 1.0;
        z += x;
      }
      occ(s, t + 1) += mass * q[0] / z;
      for (std::size_t j = 0; j < adj.size(); ++j) {
        occ(adj[j].first, t + 1) += mass * q[j + 1] / z;
      }
    }
  }
  return occ;
}

void PresenceField::reset(int node_count, int max_time) {
  for (int node : touched_) {
    slot_of_[static_cast<std::size_t>(node)] = -1;
  }
  touched_.clear();
  if (slot_of_.size() < static_cast<std::size_t>(node_count)) {
    slot_of_.resize(static_cast<std::size_t>(node_count), -1);
  }
  max_time_ = std::max(0, max_time);
}

void PresenceField::add(const LocalModel& model, const Eigen::MatrixXd& occupancy) {
  const auto width = static_cast<std::size_t>(max_time_) + 1;
  const auto last = static_cast<int>(occupancy.cols()) - 1;
  for (int s = 0; s < model.size(); ++s) {
    if (occupancy.row(s).maxCoeff() <= 0) {
      continue;
    }
    const int node = model.node[static_cast<std::size_t>(s)];
    int& slot = slot_of_[static_cast<std::size_t>(node)];
    if (slot < 0) {
      // A new row holds this agent's occupancy as it is (0 + x is x: occupancies are never -0), so rows are
      // never cleared; the buffer keeps its size from one reset to the next.
      slot = static_cast<int>(touched_.size());
      touched_.push_back(node);
      const std::size_t end = touched_.size() * width;
      if (data_.size() < end) data_.resize(end);
      double* row = data_.data() + static_cast<std::size_t>(slot) * width;
      for (int t = 0; t <= max_time_; ++t) {
        row[t] = occupancy(s, std::min(t, last));
      }
      continue;
    }
    double* row = data_.data() + static_cast<std::size_t>(slot) * width;
    for (int t = 0; t <= max_time_; ++t) {
      row[t] += occupancy(s, std::min(t, last));
    }
  }
}

const double* PresenceField::row(int node) const {
  if (node < 0 || static_cast<std::size_t>(node) >= slot_of_.size()) {
    return nullptr;
  }
  const int slot = slot_of_[static_cast<std::size_t>(node)];
  if (slot < 0) {
    return nullptr;
  }
  return data_.data() + static_cast<std::size_t>(slot) * static_cast<std::size_t>(max_time_ + 1);
}

double PresenceField::get(int node, int t) const {
  const double* r = row(node);
  return r != nullptr ? r[std::clamp(t, 0, max_time_)] : 0.0;
}

Eigen::MatrixXd presence_factor(const LocalModel& model, const Eigen::MatrixXd& own_occupancy,
                                const PresenceField& field, double f) {
  const int h = model.horizon;
  const int n = model.size();
  Eigen::MatrixXd c(n, h + 1);  // column 0 is 1; every other column is written below
  c.col(0).setOnes();
  const auto last = static_cast<int>(own_occupancy.cols()) - 1;
  thread_local std::vector<const double*> rows;
  rows.resize(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) rows[static_cast<std::size_t>(s)] = field.row(model.node[static_cast<std::size_t>(s)]);
  // Column by column, as the matrices are stored (the same value per entry as row by row).
  for (int t = 1; t <= h; ++t) {
    const int ft = std::min(t, field.max_time());
    const int ot = std::min(t, last);
    for (int s = 0; s < n; ++s) {
      const double* row = rows[static_cast<std::size_t>(s)];
      const double all = row != nullptr ? row[ft] : 0.0;
      const double others = all - own_occupancy(s, ot);
      c(s, t) = std::clamp(1.0 - f * std::max(0.0, others), 0.0, 1.0);
    }
  }
  return c;
}

double presence_scale(const LocalModel& model, const StaticTaskValues& values) {
  const double max_value = values.v.size() == 0 ? 0.0 : values.v.maxCoeff();
  const double max_reward = model.reward.size() == 0 ? 0.0 : model.reward.maxCoeff();
  return max_value > 0 ? max_reward / max_value : 0.0;
}

std::vector<int> priority_order(const LocalModel& model, const Eigen::VectorXd& key) {
  std::vector<int> order;
  order.reserve(model.tasks.size());  // every task at most once
  // The work space is per thread and keeps its capacity: a team plan calls this once per agent and level.
  thread_local std::vector<std::uint8_t> state;
  state.assign(static_cast<std::size_t>(model.size()), 0);  // bit 0 visited, bit 1 task
  for (int t : model.tasks) {
    state[static_cast<std::size_t>(t)] |= 2;
  }
  // The DFS's frames are LIFO, so every open frame's children sit in one buffer, the newest frame's last:
  // popping a frame truncates the buffer to where its children began.
  thread_local std::vector<int> children;
  children.clear();
  struct Frame {
    std::size_t begin = 0;  ///< Its children: children[begin, end).
    std::size_t end = 0;
    std::size_t next = 0;
  };
  thread_local std::vector<Frame> stack;
  stack.clear();
  const auto open = [&](int s) {
    const std::size_t begin = children.size();
    for (const auto& [a, len] : model.adj[static_cast<std::size_t>(s)]) {
      children.push_back(a);
    }
    std::sort(children.begin() + static_cast<std::ptrdiff_t>(begin), children.end(),
              [&](int x, int y) { return key[x] > key[y] || (key[x] == key[y] && x < y); });
    stack.push_back({begin, children.size(), begin});
  };
  const auto visit = [&](int s) {
    state[static_cast<std::size_t>(s)] |= 1;
    if (state[static_cast<std::size_t>(s)] & 2) {
      order.push_back(s);
    }
    open(s);
  };
  visit(model.start);
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.next >= f.end) {
      children.resize(f.begin);
      stack.pop_back();
      continue;
    }
    const int c = children[f.next++];
    if ((state[static_cast<std::size_t>(c)] & 1) == 0) {
      visit(c);  // may grow `children` and `stack`: `f` is not used after this
    }
  }
  return order;
}

std::vector<int> hop_distances(const LocalModel& model) {
  std::vector<int> hops(static_cast<std::size_t>(model.size()), -1);
  if (model.size() == 0) {
    return hops;
  }
  std::vector<int> queue{model.start};
  hops[static_cast<std::size_t>(model.start)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int u = queue[head];
    for (const auto& [w, len] : model.adj[static_cast<std::size_t>(u)]) {
      if (hops[static_cast<std::size_t>(w)] == -1) {
        hops[static_cast<std::size_t>(w)] = hops[static_cast<std::size_t>(u)] + 1;
        queue.push_back(w);
      }
    }
  }
  return hops;
}

const std::vector<int>& hops_of(const LocalModel& model, std::vector<int>& scratch) {
  if (model.hops.size() == static_cast<std::size_t>(model.size())) {
    return model.hops;
  }
  scratch = hop_distances(model);
  return scratch;
}

int first_step_towards(const LocalModel& model, int target, const Eigen::VectorXd& key) {
  if (target == model.start) {
    return model.start;
  }
  const std::vector<double> dist = local_dijkstra(model, target);
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& [a, len] : model.adj[static_cast<std::size_t>(model.start)]) {
    const double d = len + dist[static_cast<std::size_t>(a)];
    if (!std::isfinite(d)) {
      continue;
    }
    const bool better = d < best_d - 1e-9 || (std::abs(d - best_d) <= 1e-9 &&
                                              (key[a] > key[best] || (key[a] == key[best] && a < best)));
    if (best == -1 || better) {
      best = a;
      best_d = d;
    }
  }
  return best;
}

}  // namespace rcrs::planner
