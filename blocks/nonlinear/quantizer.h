#pragma once
// Quantizer: rounds its input to a multiple of the quantum.
//
//   y = q * round(u / q)      (halves round away from zero)
//
// The level k = round(u / q) is held in the block's workspace and changes only at major steps;
// two zero crossings per element watch the edges of the held level, g_(2i) = u_i - q (k + 1/2)
// and g_(2i+1) = u_i - q (k - 1/2), so the engine lands a major step on every jump and no solver
// step straddles one.
//
// Ports: input u (width n) -> output y (width n; feedthrough from u).

#include "blocks/workspace_block.h"
#include "core/block_type.h"

namespace blocksim {

struct QuantizerSettings {
  double quantum = 0.5;  // q
  int width = 1;         // n
};

class Quantizer final : public WorkspaceBlock {
 public:
  explicit Quantizer(const QuantizerSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  bool AdvanceMajorStep(const Context& context) const override;

 private:
  double HeldLevel(const Context& context, Eigen::Index i) const;

  QuantizerSettings settings_;
  int u_;
};

}  // namespace blocksim
