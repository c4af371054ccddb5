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
  GaussianNoiseSettings settings_;
  double standard_deviation_;
};

}  // namespace blocksim
