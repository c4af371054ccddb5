#pragma once
// GaussianNoise: a sampled source of normally distributed values, each held until the next hit.
//
//   at each sample hit t_k = offset + k * period (k = 0, 1, ...):
//     value = mean + sqrt(variance) * z_k,   z_k ~ N(0, 1) drawn from (seed, k) alone
//   y = value   (mean before the first hit)
//
// The value and the sample counter k are the block's discrete state, and z_k is a pure function
// of (seed, k): the same seed gives the same sequence whatever steps the solver takes, different
// seeds give independent sequences, and the block keeps no hidden generator state.
//
// The draws come from one SplitMix64 stream per block, keyed once from the seed when the block
// is built; z_k is std::normal_distribution fed by the stream's words from position k * 2^32 on
// (the distribution takes a few words a draw, a varying number, so each draw has its own stretch
// of the stream and stays computable alone). A draw costs a few word mixes: no generator is
// seeded per draw.
//
// Ports: output y (width 1, any unit).

#include <cstdint>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct GaussianNoiseSettings {
  double mean = 0;
  double variance = 1;
  std::uint64_t seed = 0;
  double period = 0.1;  // [s]
  double offset = 0;    // [s]
};

class GaussianNoise final : public Block {
 public:
  explicit GaussianNoise(const GaussianNoiseSettings& settings);
  static BlockType Describe();

  // The standard normal draw z_k for sample `index` of the sequence `seed`.
  static double StandardNormal(std::uint64_t seed, std::uint64_t index);

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;

 private:
  // The same draw from the stream's key, Mix64(seed).
  static double StandardNormalOfKey(std::uint64_t key, std::uint64_t index);

  GaussianNoiseSettings settings_;
  double standard_deviation_;
  std::uint64_t stream_key_;
};

}  // namespace blocksim
