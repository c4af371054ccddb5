#pragma once
// GaussianNoise: a sampled source of normally distributed values, each held until the next hit.
//
//   at each sample hit t_k = offset + k * period (k = 0, 1, ...):
//     value = mean + sqrt(variance) * z_k,   z_k ~ N(0, 1) drawn from (seed, k) alone
//   y = value   (mean before the first hit)
//
// The draws come from the block's SplitMix64 stream (noise_source.h, as UniformNoise's): z_k is
// std::normal_distribution fed by the stream's words from position k * 2^32 on
// (the distribution takes a few words a draw, a varying number, so each draw has its own stretch
// of the stream and stays computable alone). A draw costs a few word mixes: no generator is
// seeded per draw.
//
// Ports: output y (width 1, any unit).

#include <cstdint>

#include "blocks/sources/noise_source.h"
#include "core/block_type.h"

namespace blocksim {

struct GaussianNoiseSettings {
  double mean = 0;
  double variance = 1;
  std::uint64_t seed = 0;
  double period = 0.1;  // [s]
  double offset = 0;    // [s]
};

class GaussianNoise final : public NoiseSource {
 public:
  explicit GaussianNoise(const GaussianNoiseSettings& settings);
  static BlockType Describe();

  // The standard normal draw z_k for sample `index` of the sequence `seed`.
  static double StandardNormal(std::uint64_t seed, std::uint64_t index);

 private:
  // The same draw from the stream's key, Mix64(seed).
  static double StandardNormalOfKey(std::uint64_t key, std::uint64_t index);
  double Draw(std::uint64_t key, std::uint64_t index) const override;

  GaussianNoiseSettings settings_;
  double standard_deviation_;
};

}  // namespace blocksim
