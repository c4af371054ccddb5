#pragma once
// Counter-based random numbers for studies. Every number is a pure function of a key and an
// index, with no generator state, so any run of a study is computable alone and is the same
// however the runs are split across threads, shards or machines. Only integer arithmetic and
// one exact scaling are involved, so keys, words, uniforms and permutations are identical on
// every platform.
//
//   key(seed, purpose, name) = Mix64(FNV-1a(name, FNV-1a(purpose, 0, FNV-1a(seed))))
//                              (the seed as its 8 little-endian bytes, 0 a NUL byte)
//   word(key, i)             = SplitMix64Word(key, i) = Mix64(key + (i + 1) * kGoldenGamma)
//   unit(w)                  = (floor(w / 2^12) + 1/2) * 2^-52, in [2^-53, 1 - 2^-53]
//
// unit() keeps 52 random bits so that the half-step offset is exact: the result is never 0 or
// 1, and 1 - unit(w) is exact too. (With 53 bits the offset rounds, and the largest word gives
// exactly 1.)
//
// PermuteIndex(key, n, i) is a keyed pseudo-random permutation of [0, n). It runs a 4-round
// Feistel network on 2h bits, h = max(1, ceil(bit_width(n - 1) / 2)), split into halves L, R:
//   round j = 0..3:  (L, R) -> (R, L ^ (Mix64(R ^ word(key, j)) mod 2^h))
// which is a bijection of [0, 4^h) for any round function (four rounds of a pseudo-random one
// make a strong pseudo-random permutation: Luby and Rackoff, 1988). Cycle walking makes it one
// of [0, n): the network is applied again while the result is n or more. Walking along the
// network's cycle from an i < n stops at the next element of that cycle below n, and distinct
// i stop at distinct elements, so the walk permutes [0, n); since 4^h < 4n, it takes fewer
// than 4 passes on average.

#include <cstdint>
#include <string_view>

namespace blocksim {

std::uint64_t StreamKey(std::uint64_t seed, std::string_view purpose, std::string_view name);

double UnitInterval(std::uint64_t word);

// `n` at least 1, `i` below n.
std::uint64_t PermuteIndex(std::uint64_t key, std::uint64_t n, std::uint64_t i);

}  // namespace blocksim
