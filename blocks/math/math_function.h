#pragma once
// Math: one elementary function, element by element.
//
//   y = f(u)      f = abs, sqrt, exp, log, sin, cos, tanh, sign
//   y = f(u, v)   f = pow (u^v), min, max
//
// The functions with a jump or a kink switch on zero crossings, each output element taken from
// the modes held since the start of the major step: abs and sign on g_i = u_i, min and max on
// g_i = u_i - v_i. sqrt and log of a negative number give NaN, which the engine reports with the
// block's name and the time.
//
// Ports: input u (width n), and v (width n) for pow, min and max -> output y (width n;
// feedthrough from both).

#include <string>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct MathSettings {
  std::string function = "sqrt";
  int width = 1;  // n
};

class MathFunction final : public Block {
 public:
  enum class Function { kAbs, kSqrt, kExp, kLog, kSin, kCos, kTanh, kSign, kPow, kMin, kMax };

  explicit MathFunction(const MathSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  Function function_;
  int u_;
  int v_ = -1;  // pow, min and max only
};

}  // namespace blocksim
