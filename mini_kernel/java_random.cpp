#include "mini_kernel/java_random.h"

#include <stdexcept>

#include "mini_kernel/kernel_config.h"

namespace rcrs::kernel {
namespace {

constexpr std::uint64_t kMultiplier = 0x5DEECE66DULL;
constexpr std::uint64_t kMask = (1ULL << 48) - 1;
constexpr int kN = 624, kM = 397;
// The seed's hexadecimal value needs up to 128 bits (16 seed bytes).
__extension__ typedef unsigned __int128 U128;
constexpr std::uint32_t kUpper = 0x80000000u, kLower = 0x7fffffffu, kMatrix = 0x9908b0dfu;

}  // namespace

JavaRandom::JavaRandom(std::int64_t seed) : seed_((static_cast<std::uint64_t>(seed) ^ kMultiplier) & kMask) {}

std::int32_t JavaRandom::next(int bits) {
  seed_ = (seed_ * kMultiplier + 0xBULL) & kMask;
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(seed_ >> (48 - bits)));
}

JavaMersenneTwister::JavaMersenneTwister(const std::array<std::uint8_t, 16>& seed) {
  std::array<std::uint32_t, 4> key{};
  for (int k = 0; k < 4; ++k) {
    key[k] = (std::uint32_t{seed[4 * k]} << 24) | (std::uint32_t{seed[4 * k + 1]} << 16) |
             (std::uint32_t{seed[4 * k + 2]} << 8) | std::uint32_t{seed[4 * k + 3]};
  }
  mt_[0] = 19650218u;
  for (int i = 1; i < kN; ++i)
    mt_[i] = 1812433253u * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
  int i = 1, j = 0;
  for (int k = kN; k > 0; --k) {
    mt_[i] =
        (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1664525u)) + key[j] + static_cast<std::uint32_t>(j);
    ++i;
    ++j;
    if (i >= kN) {
      mt_[0] = mt_[kN - 1];
      i = 1;
    }
    if (j >= 4) j = 0;
  }
  for (int k = kN - 1; k > 0; --k) {
    mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1566083941u)) - static_cast<std::uint32_t>(i);
    ++i;
    if (i >= kN) {
      mt_[0] = mt_[kN - 1];
      i = 1;
    }
  }
  mt_[0] = kUpper;
  index_ = kN;
}

std::array<std::uint8_t, 16> JavaMersenneTwister::seed_from_config(const std::string& value) {
  if (value.empty()) throw std::invalid_argument("random.seed is empty");
  bool negative = value[0] == '-';
  std::string digits = value.substr(negative || value[0] == '+' ? 1 : 0);
  if (digits.empty() || digits.size() > 31)
    throw std::invalid_argument("random.seed '" + value + "': not a seed");
  U128 magnitude = 0;
  for (char c : digits) {
    int d;
    if (c >= '0' && c <= '9')
      d = c - '0';
    else if (c >= 'a' && c <= 'f')
      d = c - 'a' + 10;
    else if (c >= 'A' && c <= 'F')
      d = c - 'A' + 10;
    else
      throw std::invalid_argument("random.seed '" + value + "': not hexadecimal");
    magnitude = magnitude * 16 + static_cast<unsigned>(d);
  }
  // BigInteger.toByteArray: the fewest big-endian bytes holding the value in two's complement.
  const U128 twos = negative ? ~magnitude + 1 : magnitude;
  int bytes = 1;
  while (bytes < 16) {
    const int shift = 8 * bytes - 1;
    const U128 top = twos >> shift;  // bits from the would-be sign bit up
    const U128 all = (~static_cast<U128>(0)) >> shift;
    if ((!negative && top == 0) || (negative && top == all)) break;
    ++bytes;
  }
  std::array<std::uint8_t, 16> seed{};
  for (int k = 0; k < bytes; ++k) seed[k] = static_cast<std::uint8_t>(twos >> (8 * (bytes - 1 - k)));
  return seed;
}

std::uint32_t JavaMersenneTwister::next(int bits) {
  if (index_ >= kN) {
    int kk = 0;
    auto twist = [&](int a, int b, int c) {
      const std::uint32_t y = (mt_[a] & kUpper) | (mt_[b] & kLower);
      mt_[a] = mt_[c] ^ (y >> 1) ^ ((y & 1u) ? kMatrix : 0u);
    };
    for (; kk < kN - kM; ++kk) twist(kk, kk + 1, kk + kM);
    for (; kk < kN - 1; ++kk) twist(kk, kk + 1, kk + (kM - kN));
    twist(kN - 1, 0, kM - 1);
    index_ = 0;
  }
  std::uint32_t y = mt_[index_++];
  y ^= y >> 11;
  y ^= (y << 7) & 0x9d2c5680u;
  y ^= (y << 15) & 0xefc60000u;
  y ^= y >> 18;
  return y >> (32 - bits);
}

JavaMersenneTwister config_random(const KernelConfig& config) {
  try {
    return JavaMersenneTwister(JavaMersenneTwister::seed_from_config(config.get("random.seed", "1023")));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace rcrs::kernel
