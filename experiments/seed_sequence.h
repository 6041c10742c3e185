#pragma once
/// @file Deterministic seed derivation: one root seed, one independent stream per (scenario, sample, role).
///
/// Results of the experiments must not depend on thread scheduling, so every unit of work derives its own
/// seed from the root seed and its indices instead of drawing from a shared generator.

#include <cstdint>
#include <initializer_list>

namespace rcrs::experiments {

/// One step of SplitMix64 (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// A seed derived from a root seed and a path of indices (e.g. {scenario, sample, stream}).
constexpr std::uint64_t derive_seed(std::uint64_t root, std::initializer_list<std::uint64_t> path) {
  std::uint64_t s = splitmix64(root);
  for (std::uint64_t p : path) s = splitmix64(s ^ splitmix64(p + 0x632BE59BD9B4E019ULL));
  return s;
}

/// Named stream ids used in derive_seed paths, so two roles never share a stream.
enum class Stream : std::uint64_t {
  kDistrict = 1,  ///< Which district is sampled from a map.
  kScenario = 2,  ///< Ignitions and agent positions of a scenario.
  kFire = 3,      ///< Fire-spread draws of one episode (shared by all planners: common random numbers).
  kPlanner = 4,   ///< A planner's own randomness (Random's moves, tie breaks).
};

/// The numeric id of a stream, for derive_seed paths.
constexpr std::uint64_t stream_id(Stream s) {
  return static_cast<std::uint64_t>(s);
}

}  // namespace rcrs::experiments
