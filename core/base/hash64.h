#pragma once
// 64-bit hashes that give the same words on every platform (std::hash guarantees neither their
// values nor their stability): FNV-1a for text, and SplitMix64's mixing function for words.
//
//   FNV-1a:  h = 14695981039346656037; for each byte c: h = (h ^ c) * 1099511628211
//   Mix64:   z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9; z = (z ^ (z >> 27)) * 0x94d049bb133111eb;
//            z ^ (z >> 31)
//
// Mix64 is the finaliser of SplitMix64 (Steele, Lea and Flood, 2014): a bijection on 64-bit
// words in which every output bit depends on every input bit. SplitMix64 seeded with s returns
// Mix64(s + (i + 1) * kGoldenGamma) as its i-th word, so any word of its sequence is computable
// alone.

#include <cstdint>
#include <string_view>

namespace blocksim {

inline constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;
inline constexpr std::uint64_t kFnvPrime = 1099511628211ull;
// 2^64 / golden ratio, rounded to odd: SplitMix64's increment.
inline constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ull;

// 64-bit FNV-1a of `bytes`, continuing from `hash`.
constexpr std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash = kFnvOffsetBasis) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnvPrime;
  }
  return hash;
}

// FNV-1a of `word` as its 8 little-endian bytes, continuing from `hash`: the same on every
// platform, whatever its byte order.
constexpr std::uint64_t Fnv1a64Word(std::uint64_t word, std::uint64_t hash = kFnvOffsetBasis) {
  for (int i = 0; i < 8; ++i) {
    hash ^= (word >> (8 * i)) & 0xFF;
    hash *= kFnvPrime;
  }
  return hash;
}

constexpr std::uint64_t Mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The i-th word (from 0) of SplitMix64 seeded with `seed`.
constexpr std::uint64_t SplitMix64Word(std::uint64_t seed, std::uint64_t i) {
  return Mix64(seed + (i + 1) * kGoldenGamma);
}

}  // namespace blocksim
