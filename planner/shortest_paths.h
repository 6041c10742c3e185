#pragma once
/// @file Shortest paths over the area graph (Dijkstra over edge lengths in mm).
///
/// Contract: `dijkstra` computes full single-source distances (and parents) over the whole world or a vertex
/// subset; `IncrementalDijkstra` settles vertices one at a time so a caller can stop at the first burning
/// vertex that is still free (greedy assignment) and resume later. Unreachable vertices have distance +inf
/// and parent -1. Ties are broken by vertex index, so results are deterministic.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "planner/world.h"

namespace rcrs::planner {

/// +infinity, the distance of unreachable vertices.
inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

/// Single-source shortest paths.
struct ShortestPaths {
  int source = -1;               ///< The source vertex.
  std::vector<double> distance;  ///< Per vertex, mm (kUnreachable when unreachable).
  std::vector<int> parent;       ///< Per vertex, the previous vertex on a shortest path (-1 for source).
  /// The path source..v (empty when unreachable).
  std::vector<int> path_to(int v) const;
  /// The first vertex after source on the path to v (source itself when v == source, -1 when unreachable).
  int first_step_to(int v) const;
};

/// Dijkstra from `source` over the whole world.
ShortestPaths dijkstra(const World& world, int source);

/// Dijkstra that settles one vertex per call to `next()` (sparse storage, reusable with `reset`).
class IncrementalDijkstra {
 public:
  /// Binds to a world (kept by reference; it must outlive this object).
  explicit IncrementalDijkstra(const World& world);
  /// Restarts from `source`.
  void reset(int source);
  /// Settles the next closest vertex and returns it, or -1 when all reachable vertices are settled.
  int next();
  /// Distance of a settled (or reached) vertex, kUnreachable otherwise.
  double distance(int v) const;
  /// The first step from the source towards settled vertex v (source when v == source, -1 if unknown).
  int first_step_to(int v) const;
  /// Edges on the path from the source to settled vertex v (0 for the source, -1 if unknown).
  int hops_to(int v) const;
  /// Number of vertices settled so far.
  int settled_count() const { return settled_; }

 private:
  struct Item {
    double d;
    int v;
    bool operator>(const Item& o) const { return d > o.d || (d == o.d && v > o.v); }
  };
  const World* world_;
  int source_ = -1;
  int settled_ = 0;
  std::vector<double> dist_;
  std::vector<int> parent_;
  std::vector<std::uint8_t> done_;
  std::vector<int> touched_;
  std::vector<Item> heap_;
};

}  // namespace rcrs::planner
