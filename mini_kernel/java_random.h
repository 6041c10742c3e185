#pragma once
/// @file The random generators and hash orders of the real kernel's Java simulators, as the mini kernel repeats
/// them: java.util.Random (the 48-bit linear congruential generator its documentation specifies; resq-fire's
/// burn rates and rays, the misc simulator's per-human draws), uncommons-maths' MersenneTwisterRNG (every
/// rescuecore2 Config.getRandom(): the GIS, the collapse and misc simulators, the radio's noise), the methods
/// java.util.Random derives from a generator's bits, and the iteration order of a java.util.HashMap or HashSet
/// keyed by entity ids (hash = id).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "rcrs_protocol/entity.h"

namespace rcrs::kernel {

class KernelConfig;

/// java.util.Random's methods over a generator's `next(bits)` (both generators below extend Random).
template <class Derived>
class JavaRandomMethods {
 public:
  /// Uniform in [0, 1), as Random.nextDouble().
  double next_double() {
    const auto hi = static_cast<std::int64_t>(self().next(26));
    const auto lo = static_cast<std::int64_t>(self().next(27));
    return static_cast<double>((hi << 27) + lo) * 0x1.0p-53;
  }
  /// Standard normal, as Random.nextGaussian() (the polar method, the second value kept for the next call).
  double next_gaussian() {
    if (have_next_next_gaussian_) {
      have_next_next_gaussian_ = false;
      return next_next_gaussian_;
    }
    double v1, v2, s;
    do {
      v1 = 2 * next_double() - 1;
      v2 = 2 * next_double() - 1;
      s = v1 * v1 + v2 * v2;
    } while (s >= 1 || s == 0);
    const double multiplier = std::sqrt(-2 * std::log(s) / s);
    next_next_gaussian_ = v2 * multiplier;
    have_next_next_gaussian_ = true;
    return v1 * multiplier;
  }
  /// As Random.nextLong(): two signed 32-bit draws.
  std::int64_t next_long() {
    const auto hi = static_cast<std::int32_t>(self().next(32));
    const auto lo = static_cast<std::int32_t>(self().next(32));
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(static_cast<std::int64_t>(hi)) << 32) +
           static_cast<std::int64_t>(lo);
  }
  /// Uniform in [0, n), as Random.nextInt(int); n > 0.
  std::int32_t next_int(std::int32_t n) {
    if ((n & -n) == n)
      return static_cast<std::int32_t>((static_cast<std::int64_t>(n) * self().next(31)) >> 31);
    std::int32_t bits, val;
    do {
      bits = static_cast<std::int32_t>(self().next(31));
      val = bits % n;
    } while (bits - val + (n - 1) < 0);
    return val;
  }

 private:
  Derived& self() { return static_cast<Derived&>(*this); }
  double next_next_gaussian_ = 0;
  bool have_next_next_gaussian_ = false;
};

/// java.util.Random.
class JavaRandom : public JavaRandomMethods<JavaRandom> {
 public:
  explicit JavaRandom(std::int64_t seed);
  /// The next `bits` (1..32) random bits, as Random.next(bits).
  std::int32_t next(int bits);

 private:
  std::uint64_t seed_;
};

/// uncommons-maths' MersenneTwisterRNG: MT19937 seeded by init_by_array over 16 seed bytes read as four
/// big-endian ints.
class JavaMersenneTwister : public JavaRandomMethods<JavaMersenneTwister> {
 public:
  /// Seeds from up to 16 bytes (missing bytes are 0), as rescuecore2's Config hands the seed over.
  explicit JavaMersenneTwister(const std::array<std::uint8_t, 16>& seed);
  /// The seed rescuecore2's Config.getRandom() derives from a `random.seed` value: the value read as a
  /// hexadecimal integer, its minimal two's-complement bytes, big-endian, then zeros. Throws
  /// std::invalid_argument when the value is not hexadecimal or needs more than 16 bytes.
  static std::array<std::uint8_t, 16> seed_from_config(const std::string& value);
  /// The next `bits` (1..32) random bits.
  std::uint32_t next(int bits);

 private:
  std::array<std::uint32_t, 624> mt_{};
  int index_ = 624;
};

/// A fresh Config.getRandom() of a config's `random.seed` (each simulator process has its own); throws
/// std::runtime_error naming the value when it is not a seed.
JavaMersenneTwister config_random(const KernelConfig& config);

/// java.util.HashMap's bucket of an entity id (hashCode = id) in a table of `table` (a power of two) buckets.
inline std::uint32_t java_bucket(EntityId id, std::uint32_t table) {
  const auto h = static_cast<std::uint32_t>(id);
  return (h ^ (h >> 16)) & (table - 1);
}
/// The table size of a HashMap or HashSet grown from 16 by `entries` insertions (never shrinking).
inline std::uint32_t java_grown_table(std::size_t entries) {
  std::uint32_t cap = 16;
  while (static_cast<double>(entries) > 0.75 * cap) cap *= 2;
  return cap;
}
/// The table size of `new HashSet<>(collection)` over `entries` elements.
inline std::uint32_t java_copied_table(std::size_t entries) {
  const auto wanted =
      std::max<std::uint32_t>(static_cast<std::uint32_t>(static_cast<float>(entries) / 0.75f) + 1, 16);
  std::uint32_t n = 1;
  while (n < wanted) n <<= 1;
  return n;
}

}  // namespace rcrs::kernel
