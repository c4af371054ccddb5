#pragma once
// Evaluates one block alone, without a diagram: set its inputs, states, modes and time, then ask
// for its outputs, derivatives, discrete update or zero crossings. Used by the block tests and
// by anyone writing a block of their own.
//
// Checked evaluation (SetChecked) also tests the block against its own declarations. Before
// output p is computed, every input that p does not declare as feedthrough and every element of
// the output are set to NaN; afterwards every element must be finite, so a block that reads an
// input it did not declare, or leaves an element unwritten, is caught. Derivatives and the
// discrete update start from NaN and must come back finite; zero crossings must not be NaN (an
// infinite function, a limit at inf, never crosses). The inputs the evaluation may read must be
// finite, so that a NaN can only come from the block. A failed check throws std::logic_error
// naming the block type and what it got wrong.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/block.h"

namespace blocksim {

class BlockHarness {
 public:
  explicit BlockHarness(const Block& block);

  // Checked evaluation (above) for the evaluations that follow.
  BlockHarness& SetChecked(bool checked);
  BlockHarness& SetTime(double time);
  // A port is given by its index or its name; an unknown name throws std::invalid_argument.
  BlockHarness& SetInput(int port, const Eigen::VectorXd& value);
  BlockHarness& SetInput(int port, double value);
  BlockHarness& SetInput(std::string_view port, const Eigen::VectorXd& value);
  BlockHarness& SetInput(std::string_view port, double value);
  BlockHarness& SetContinuousState(const Eigen::VectorXd& state);
  BlockHarness& SetDiscreteState(const Eigen::VectorXd& state);
  BlockHarness& SetMode(int index, double mode);
  // Sets every mode to the sign of its zero-crossing function at the current point, as the engine
  // does at the start of a major step.
  BlockHarness& SetModesFromZeroCrossings();

  Eigen::VectorXd Output(int port) const;
  Eigen::VectorXd Output(std::string_view port) const;
  double OutputValue(int port) const { return Output(port)[0]; }
  double OutputValue(std::string_view port) const { return Output(port)[0]; }
  Eigen::VectorXd Derivatives() const;
  Eigen::VectorXd DiscreteUpdate() const;
  Eigen::VectorXd ZeroCrossings() const;
  // Advances the block's workspace as the engine does at a major step, at the current point;
  // returns whether the block's outputs changed.
  bool AdvanceMajorStep();

 private:
  using Calc = void (Block::*)(const Context&, VectorRef) const;

  // `calc` into `size` values; in checked mode they start as NaN and must come back computed
  // (finite, or also infinite if `infinite_allowed`). `what` and `method` name them in errors.
  Eigen::VectorXd Evaluate(Calc calc, int size, const std::string& what, const std::string& method,
                           bool infinite_allowed) const;
  // The index of the named port; throws std::invalid_argument for an unknown name.
  int InputIndex(std::string_view port) const;
  int OutputIndex(std::string_view port) const;
  // In checked mode, throws std::invalid_argument unless every input is finite except those
  // `skipped` says the evaluation does not read.
  void RequireFiniteInputs(const std::vector<bool>& skipped) const;

  const Block& block_;
  bool checked_ = false;
  std::vector<double> signals_;
  std::vector<double> continuous_;
  std::vector<double> discrete_;
  std::vector<double> modes_;
  BlockSlots slots_;
  EvaluationBuffers buffers_;
  std::unique_ptr<Workspace> workspace_;
  Context context_;
};

}  // namespace blocksim
