#pragma once
// The shape UniformNoise and GaussianNoise share: a sampled source whose value at hit k,
// t_k = offset + k * period, is a pure function of (seed, k), held until the next hit.
//
// The value and the counter k are the block's discrete state, and the draws come from one
// SplitMix64 stream per block, keyed once from the seed when the block is built (Mix64(seed), so
// that neighbouring seeds start at unrelated points of SplitMix64's sequence). The same seed
// gives the same sequence whatever steps the solver takes, different seeds give independent
// sequences, and the block keeps no hidden generator state.
//
// Ports: output y (width 1; no feedthrough).

#include <cstdint>
#include <string>

#include "core/block.h"

namespace blocksim {

class NoiseSource : public Block {
 public:
  void CalcOutput(int port, const Context& context, VectorRef output) const final;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const final;

 protected:
  // y is `before` until the first hit.
  NoiseSource(std::string type, std::uint64_t seed, double before, SampleTime sample_time);

  // The value of draw `index` from the block's stream, keyed `key` = Mix64(seed).
  virtual double Draw(std::uint64_t key, std::uint64_t index) const = 0;

 private:
  std::uint64_t stream_key_;
};

}  // namespace blocksim
