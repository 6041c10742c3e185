#pragma once
/// @file Helpers of the map tests: where the shared RCRS maps are, a skip when they are absent, and how much
/// of a planning world one vertex reaches.

#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <vector>

#include "planner/world.h"

namespace rcrs::map::test {

/// The shared data folder (RCRS maps, captures), from the RCRS_SHARED_DIR compile definition.
inline std::filesystem::path shared_dir() {
  return std::filesystem::path(RCRS_SHARED_DIR);
}
/// The stock test map folder (map.gml + scenario.xml).
inline std::filesystem::path test_map_dir() {
  return shared_dir() / "rcrs-maps" / "test" / "map";
}
/// The Sakae map folder.
inline std::filesystem::path sakae_map_dir() {
  return shared_dir() / "rcrs-maps" / "sakae" / "map";
}
/// The capture session folder.
inline std::filesystem::path capture_dir() {
  return shared_dir() / "captures" / "testmap-fires-fb-session";
}

/// Number of vertices reachable from vertex `from` (over the world's neighbour lists).
inline int reachable(const planner::World& w, int from = 0) {
  std::vector<bool> seen(static_cast<std::size_t>(w.size()), false);
  std::vector<int> stack{from};
  seen[static_cast<std::size_t>(from)] = true;
  int count = 0;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    ++count;
    for (const planner::Neighbour& n : w.neighbours(v)) {
      if (!seen[static_cast<std::size_t>(n.vertex)]) {
        seen[static_cast<std::size_t>(n.vertex)] = true;
        stack.push_back(n.vertex);
      }
    }
  }
  return count;
}

}  // namespace rcrs::map::test

/// Skips the current test when a shared file is absent.
#define RCRS_REQUIRE_SHARED(path)                                              \
  do {                                                                         \
    if (!std::filesystem::exists(path)) {                                      \
      GTEST_SKIP() << "needs ../shared (" << (path).string() << " is absent)"; \
    }                                                                          \
  } while (false)
