#include "planner/task_clustering.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace rcrs::planner {
namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

}  // namespace

std::vector<std::vector<int>> cluster_tasks(const World& world, std::span<const int> tasks_in, double d_c_m) {
  std::vector<int> tasks(tasks_in.begin(), tasks_in.end());
  std::sort(tasks.begin(), tasks.end());
  tasks.erase(std::unique(tasks.begin(), tasks.end()), tasks.end());
  const int n = static_cast<int>(tasks.size());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto unite = [&](int a, int b) {
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a != b) {
      parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  };
  if (d_c_m > 0) {
    if (d_c_m <= world.near_radius_m()) {
      std::unordered_map<int, int> slot;
      slot.reserve(tasks.size() * 2);
      for (int i = 0; i < n; ++i) {
        slot.emplace(tasks[static_cast<std::size_t>(i)], i);
      }
      for (int i = 0; i < n; ++i) {
        for (const NearBuilding& nb : world.near_buildings(tasks[static_cast<std::size_t>(i)])) {
          if (nb.distance_m >= d_c_m) {
            break;
          }
          auto it = slot.find(nb.vertex);
          if (it != slot.end()) {
            unite(i, it->second);
          }
        }
      }
    } else {
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
          if (world.building_distance_m(tasks[static_cast<std::size_t>(i)],
                                        tasks[static_cast<std::size_t>(j)]) < d_c_m) {
            unite(i, j);
          }
        }
      }
    }
  }
  std::vector<std::vector<int>> clusters;
  std::vector<int> index_of_root(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const int r = find_root(parent, i);
    if (index_of_root[static_cast<std::size_t>(r)] == -1) {
      index_of_root[static_cast<std::size_t>(r)] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[static_cast<std::size_t>(index_of_root[static_cast<std::size_t>(r)])].push_back(
        tasks[static_cast<std::size_t>(i)]);
  }
  return clusters;
}

}  // namespace rcrs::planner
