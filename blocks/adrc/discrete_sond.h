#pragma once
// DiscreteSond: the SOND tracking differentiator (sond.h) as a controller sampled every T
// seconds runs it, one forward-Euler step per hit from the reference sampled at that hit:
//
//   z1[k] = z1[k-1] + T z2[k-1]
//   z2[k] = z2[k-1] + T a(z1[k-1] - r[k], z2[k-1])
//   a(e, z2) = -sigma^2 [ a tanh(b e / c) + (1 - a) e ] - sigma z2
//
// with z[-1] = z0, held between hits. Near the target the law is linear with natural frequency
// sigma sqrt(k) and damping 1 / (2 sqrt(k)), k = a b / c + 1 - a; the Euler step follows it
// closely while T sigma sqrt(k) is well below 1 (0.02 at 1 kHz for the paper's set).
//
// Ports: input r; outputs z1 and z2 from the discrete state only.

#include <memory>

#include "blocks/adrc/sond.h"
#include "blocks/discrete/sample_time_settings.h"
#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct DiscreteSondSettings : SondSettings, SampleTimeSettings {};

class DiscreteSond final : public Block {
 public:
  explicit DiscreteSond(const DiscreteSondSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;

 private:
  Sond continuous_;  // the law being stepped
  double period_;
  int reference_;
  int tracked_;
};

}  // namespace blocksim
