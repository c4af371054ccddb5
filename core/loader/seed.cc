#include "core/loader/seed.h"

#include <charconv>

namespace blocksim {

std::uint64_t DeriveBlockSeed(std::uint64_t run_seed, std::string_view full_name) {
  return Fnv1a64(full_name, Fnv1a64Word(run_seed));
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
