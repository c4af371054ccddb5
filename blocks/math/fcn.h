#pragma once
// Fcn: outputs computed by an expression of its inputs, the time and named constants.
//
//   y = (f_1(u, t, p), ..., f_m(u, t, p))
//
// `expression` lists the m functions separated by top-level commas, in the expression language
// of the diagram's parameters (muParser: + - * / ^, sin, cos, tan, asin, acos, atan, sinh, cosh,
// tanh, exp, log, ln, sqrt, abs, sign, min, max, sum, avg, rint, "c ? a : b"). They read:
//   - each input by its name in `inputs`; an input of width n > 1 by its elements name_1 ..
//     name_n;
//   - t, the time [s];
//   - each name of `constants`, with the value at the same place in `values` (values are
//     evaluated by the loader, so they may be the diagram's parameters).
// The expression is parsed and checked once, when the block is built; each run compiles it once
// more into its own workspace (the variables the parser reads live there, so runs on several
// threads never share them), and an evaluation copies the inputs in and runs the compiled code,
// without allocating. y feeds through from exactly the inputs the expression names.
//
// Ports: inputs as `inputs` names them (widths from `widths`, 1 each by default) -> output y
// (width m; feedthrough from the inputs the expression reads).

#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct FcnSettings {
  std::string expression{};      // required: "x_2, mu*((1 - x_1*x_1)*x_2) - x_1"
  std::string inputs = "u";      // the input names, separated by blanks
  std::vector<double> widths{};  // one per input; empty for width 1 each
  std::string constants{};       // the constant names, separated by blanks
  std::vector<double> values{};  // one per constant
};

class Fcn final : public Block {
 public:
  explicit Fcn(const FcnSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  std::unique_ptr<Workspace> MakeWorkspace() const override;

 private:
  FcnSettings settings_;
  // The expression's variables in the workspace's order: t, then every input element.
  std::vector<std::string> variable_names_;
  std::vector<int> inputs_;
};

}  // namespace blocksim
