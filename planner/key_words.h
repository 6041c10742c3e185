#pragma once
/// @file Exact memo keys as words: the hashing shared by the model memo (model_cache.h) and the plan memo
/// (plan_memo.h). A key is a vector of 64-bit words compared in full on a hit; the hash only picks the bucket.

#include <bit>
#include <cstdint>
#include <span>

namespace rcrs::planner::key {

/// splitmix64's finaliser over the running hash and the next word.
inline std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  std::uint64_t z = h ^ (x + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A double as its bit pattern (so -0.0, NaNs and every last bit count).
inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

/// A signed integer as a word.
inline std::uint64_t word(std::int64_t x) { return static_cast<std::uint64_t>(x); }

/// The hash of a whole key.
inline std::uint64_t hash(std::span<const std::uint64_t> words) {
  std::uint64_t h = 0x243F6A8885A308D3ULL;
  for (const std::uint64_t w : words) {
    h = mix(h, w);
  }
  return h;
}

}  // namespace rcrs::planner::key
