#pragma once
// Seeds for blocks whose seed parameters a diagram leaves unset. A seed is mixed from the run's
// seed and the parameter's full name ("drive/noise.seed"), so two noise sources draw
// independent sequences while the same run seed always gives the same seeds, on every platform
// (std::hash guarantees neither).
//
//   seed = FNV-1a-64(run_seed as 8 little-endian bytes, then the full name)

#include <cstdint>
#include <optional>
#include <string_view>

#include "core/base/hash64.h"

namespace blocksim {

// `full_name` names the parameter: the block's full name, '.', the parameter's name.
std::uint64_t DeriveBlockSeed(std::uint64_t run_seed, std::string_view full_name);

// A run seed as written in a diagram or on the command line: a whole number in [0, 2^64) with
// no sign, or nullopt.
std::optional<std::uint64_t> ParseSeed(std::string_view text);

}  // namespace blocksim
