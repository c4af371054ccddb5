#pragma once
// UniformNoise: a sampled source of uniformly distributed values, each held until the next hit.
//
//   at each sample hit t_k = offset + k * period (k = 0, 1, ...):
//     value = minimum + (maximum - minimum) w_k,   w_k in [0, 1) drawn from (seed, k) alone
//   y = value   ((minimum + maximum) / 2 before the first hit)
//
// As GaussianNoise, the value and the counter k are the block's discrete state and the draws
// come from one SplitMix64 stream per block, keyed once from the seed: w_k is the top 53 bits of
// the stream's word k over 2^53, so every draw is computable alone, the same seed gives the same
// sequence whatever steps the solver takes, and no generator state is hidden in the block.
//
// Ports: output y (width 1).

#include <cstdint>

#include "core/block.h"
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

class UniformNoise final : public Block {
 public:
  explicit UniformNoise(const UniformNoiseSettings& settings);
  static BlockType Describe();

  // w_k for sample `index` of the sequence `seed`, in [0, 1).
  static double UnitDraw(std::uint64_t seed, std::uint64_t index);

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;

 private:
  UniformNoiseSettings settings_;
  std::uint64_t stream_key_;
};

}  // namespace blocksim
