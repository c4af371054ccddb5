#pragma once
// Evaluates one block alone, without a diagram: set its inputs, states, modes and time, then ask
// for its outputs, derivatives, discrete update or zero crossings. Used by the block tests and
// by anyone writing a block of their own.

#include <vector>

#include "core/block.h"

namespace blocksim {

class BlockHarness {
 public:
  explicit BlockHarness(const Block& block);

  BlockHarness& SetTime(double time);
  BlockHarness& SetInput(int port, const Eigen::VectorXd& value);
  BlockHarness& SetInput(int port, double value);
  BlockHarness& SetContinuousState(const Eigen::VectorXd& state);
  BlockHarness& SetDiscreteState(const Eigen::VectorXd& state);
  BlockHarness& SetMode(int index, double mode);
  // Sets every mode to the sign of its zero-crossing function at the current point, as the engine
  // does at the start of a major step.
  BlockHarness& SetModesFromZeroCrossings();

  Eigen::VectorXd Output(int port) const;
  double OutputValue(int port) const { return Output(port)[0]; }
  Eigen::VectorXd Derivatives() const;
  Eigen::VectorXd DiscreteUpdate() const;
  Eigen::VectorXd ZeroCrossings() const;

 private:
  const Block& block_;
  std::vector<double> signals_;
  std::vector<double> continuous_;
  std::vector<double> discrete_;
  std::vector<double> modes_;
  BlockSlots slots_;
  EvaluationBuffers buffers_;
  Context context_;
};

}  // namespace blocksim
