#pragma once
// UniformNoise: a sampled source of uniformly distributed values, each held until the next hit.
//
//   at each sample hit t_k = offset + k * period (k = 0, 1, ...):
//     value = minimum + (maximum - minimum) w_k,   w_k in [0, 1) drawn from (seed, k) alone
//   y = value   ((minimum + maximum) / 2 before the first hit)
//
// The draws come from the block's SplitMix64 stream (noise_source.h, as GaussianNoise's): w_k is
// the top 53 bits of the stream's word k over 2^53, so every draw is computable alone.
//
// Ports: output y (width 1).

#include <cstdint>

#include "blocks/sources/noise_source.h"
#include "core/block_type.h"

namespace blocksim {

// Requires minimum <= maximum.
struct UniformNoiseSettings {
  double minimum = -1;
  double maximum = 1;
  std::uint64_t seed = 0;
  double period = 0.1;  // [s]
  double offset = 0;    // [s]
};

class UniformNoise final : public NoiseSource {
 public:
  explicit UniformNoise(const UniformNoiseSettings& settings);
  static BlockType Describe();

  // w_k for sample `index` of the sequence `seed`, in [0, 1).
  static double UnitDraw(std::uint64_t seed, std::uint64_t index);

 private:
  double Draw(std::uint64_t key, std::uint64_t index) const override;

  UniformNoiseSettings settings_;
};

}  // namespace blocksim
