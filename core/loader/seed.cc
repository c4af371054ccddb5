#include "core/loader/seed.h"

#include <charconv>

namespace blocksim {

std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash) {
  constexpr std::uint64_t kPrime = 1099511628211ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kPrime;
  }
  return hash;
}

std::uint64_t DeriveBlockSeed(std::uint64_t run_seed, std::string_view full_name) {
  char seed_bytes[8];
  for (int i = 0; i < 8; ++i) seed_bytes[i] = static_cast<char>((run_seed >> (8 * i)) & 0xFF);
  return Fnv1a64(full_name, Fnv1a64(std::string_view(seed_bytes, 8)));
}

std::optional<std::uint64_t> ParseSeed(std::string_view text) {
  std::uint64_t seed = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || result.ec != std::errc{} || result.ptr != text.data() + text.size()) {
    return std::nullopt;
  }
  return seed;
}

}  // namespace blocksim
