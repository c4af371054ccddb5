#include "core/study/counter_random.h"

#include <algorithm>
#include <bit>
#include <utility>

#include "core/base/hash64.h"

namespace blocksim {

std::uint64_t StreamKey(std::uint64_t seed, std::string_view purpose, std::string_view name) {
  const std::uint64_t hash =
      Fnv1a64(std::string_view("\0", 1), Fnv1a64(purpose, Fnv1a64Word(seed)));
  return Mix64(Fnv1a64(name, hash));
}

double UnitInterval(std::uint64_t word) {
  return (static_cast<double>(word >> 12) + 0.5) * 0x1p-52;
}

std::uint64_t PermuteIndex(std::uint64_t key, std::uint64_t n, std::uint64_t i) {
  const int half = std::max(1, (static_cast<int>(std::bit_width(n - 1)) + 1) / 2);
  const std::uint64_t mask = (std::uint64_t{1} << half) - 1;
  std::uint64_t x = i;
  do {
    std::uint64_t left = x >> half;
    std::uint64_t right = x & mask;
    for (std::uint64_t round = 0; round < 4; ++round) {
      left ^= Mix64(right ^ SplitMix64Word(key, round)) & mask;
      std::swap(left, right);
    }
    x = (left << half) | right;
  } while (x >= n);
  return x;
}

}  // namespace blocksim
