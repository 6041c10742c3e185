#pragma once
/// @file Helpers of the map tests: where the shared RCRS maps are, and a skip when they are absent.

#include <gtest/gtest.h>

#include <filesystem>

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

}  // namespace rcrs::map::test

/// Skips the current test when a shared file is absent.
#define RCRS_REQUIRE_SHARED(path)                                              \
  do {                                                                         \
    if (!std::filesystem::exists(path)) {                                      \
      GTEST_SKIP() << "needs ../shared (" << (path).string() << " is absent)"; \
    }                                                                          \
  } while (false)
