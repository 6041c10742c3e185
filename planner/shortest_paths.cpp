#include "planner/shortest_paths.h"

#include <algorithm>
#include <functional>
#include <queue>

namespace rcrs::planner {

std::vector<int> ShortestPaths::path_to(int v) const {
  std::vector<int> path;
  if (v < 0 || static_cast<std::size_t>(v) >= distance.size() ||
      distance[static_cast<std::size_t>(v)] == kUnreachable) {
    return path;
  }
  for (int u = v; u != -1; u = parent[static_cast<std::size_t>(u)]) {
    path.push_back(u);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

int ShortestPaths::first_step_to(int v) const {
  if (v == source) {
    return source;
  }
  const std::vector<int> path = path_to(v);
  return path.size() >= 2 ? path[1] : -1;
}

ShortestPaths dijkstra(const World& world, int source) {
  ShortestPaths sp;
  sp.source = source;
  sp.distance.assign(static_cast<std::size_t>(world.size()), kUnreachable);
  sp.parent.assign(static_cast<std::size_t>(world.size()), -1);
  if (!world.valid(source)) {
    return sp;
  }
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  sp.distance[static_cast<std::size_t>(source)] = 0;
  heap.emplace(0.0, source);
  while (!heap.empty()) {
    auto [d, u] = heap.top();
    heap.pop();
    if (d > sp.distance[static_cast<std::size_t>(u)]) {
      continue;
    }
    for (const Neighbour& n : world.neighbours(u)) {
      const double nd = d + n.length_mm;
      auto& dv = sp.distance[static_cast<std::size_t>(n.vertex)];
      if (nd < dv) {
        dv = nd;
        sp.parent[static_cast<std::size_t>(n.vertex)] = u;
        heap.emplace(nd, n.vertex);
      }
    }
  }
  return sp;
}

IncrementalDijkstra::IncrementalDijkstra(const World& world)
    : world_(&world),
      dist_(static_cast<std::size_t>(world.size()), kUnreachable),
      parent_(static_cast<std::size_t>(world.size()), -1),
      done_(static_cast<std::size_t>(world.size()), 0) {}

void IncrementalDijkstra::reset(int source) {
  for (int v : touched_) {
    dist_[static_cast<std::size_t>(v)] = kUnreachable;
    parent_[static_cast<std::size_t>(v)] = -1;
    done_[static_cast<std::size_t>(v)] = 0;
  }
  touched_.clear();
  heap_.clear();
  settled_ = 0;
  source_ = source;
  if (!world_->valid(source)) {
    return;
  }
  dist_[static_cast<std::size_t>(source)] = 0;
  touched_.push_back(source);
  heap_.push_back({0.0, source});
}

int IncrementalDijkstra::next() {
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const Item top = heap_.back();
    heap_.pop_back();
    const auto u = static_cast<std::size_t>(top.v);
    if (done_[u] || top.d > dist_[u]) {
      continue;
    }
    done_[u] = 1;
    ++settled_;
    for (const Neighbour& n : world_->neighbours(top.v)) {
      const auto w = static_cast<std::size_t>(n.vertex);
      const double nd = top.d + n.length_mm;
      if (nd < dist_[w]) {
        if (dist_[w] == kUnreachable) {
          touched_.push_back(n.vertex);
        }
        dist_[w] = nd;
        parent_[w] = top.v;
        heap_.push_back({nd, n.vertex});
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
      }
    }
    return top.v;
  }
  return -1;
}

double IncrementalDijkstra::distance(int v) const {
  return dist_[static_cast<std::size_t>(v)];
}

int IncrementalDijkstra::first_step_to(int v) const {
  if (v == source_) {
    return source_;
  }
  if (dist_[static_cast<std::size_t>(v)] == kUnreachable) {
    return -1;
  }
  int u = v;
  while (parent_[static_cast<std::size_t>(u)] != source_) {
    u = parent_[static_cast<std::size_t>(u)];
    if (u == -1) {
      return -1;
    }
  }
  return u;
}

int IncrementalDijkstra::hops_to(int v) const {
  if (dist_[static_cast<std::size_t>(v)] == kUnreachable) {
    return -1;
  }
  int hops = 0;
  for (int u = v; u != source_; u = parent_[static_cast<std::size_t>(u)]) {
    if (u == -1) {
      return -1;
    }
    ++hops;
  }
  return hops;
}

}  // namespace rcrs::planner
