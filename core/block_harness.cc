#include "core/block_harness.h"

#include <stdexcept>

#include "core/sgn.h"

namespace blocksim {

BlockHarness::BlockHarness(const Block& block)
    : block_(block), context_(&buffers_, &slots_) {
  int offset = 0;
  for (int i = 0; i < block.num_inputs(); ++i) {
    slots_.input_offset.push_back(offset);
    slots_.input_width.push_back(block.input_port(i).width);
    offset += block.input_port(i).width;
  }
  signals_.assign(offset, 0.0);
  const Eigen::VectorXd& x0 = block.continuous_initial_state();
  continuous_.assign(x0.data(), x0.data() + x0.size());
  const Eigen::VectorXd& xd0 = block.discrete_initial_state();
  discrete_.assign(xd0.data(), xd0.data() + xd0.size());
  modes_.assign(block.num_zero_crossings(), 0.0);
  slots_.continuous_size = block.continuous_state_size();
  slots_.discrete_size = block.discrete_state_size();
  buffers_.signals = signals_.data();
  buffers_.continuous = continuous_.data();
  buffers_.discrete = discrete_.data();
  buffers_.modes = modes_.data();
}

BlockHarness& BlockHarness::SetTime(double time) {
  buffers_.time = time;
  return *this;
}

BlockHarness& BlockHarness::SetInput(int port, const Eigen::VectorXd& value) {
  if (value.size() != slots_.input_width.at(port)) {
    throw std::invalid_argument("input '" + block_.input_port(port).name + "' has width " +
                                std::to_string(slots_.input_width[port]));
  }
  std::copy(value.data(), value.data() + value.size(),
            signals_.begin() + slots_.input_offset[port]);
  return *this;
}

BlockHarness& BlockHarness::SetInput(int port, double value) {
  return SetInput(port, Eigen::VectorXd::Constant(1, value));
}

BlockHarness& BlockHarness::SetContinuousState(const Eigen::VectorXd& state) {
  if (state.size() != static_cast<Eigen::Index>(continuous_.size())) {
    throw std::invalid_argument("continuous state has the wrong size");
  }
  std::copy(state.data(), state.data() + state.size(), continuous_.begin());
  return *this;
}

BlockHarness& BlockHarness::SetDiscreteState(const Eigen::VectorXd& state) {
  if (state.size() != static_cast<Eigen::Index>(discrete_.size())) {
    throw std::invalid_argument("discrete state has the wrong size");
  }
  std::copy(state.data(), state.data() + state.size(), discrete_.begin());
  return *this;
}

BlockHarness& BlockHarness::SetMode(int index, double mode) {
  modes_.at(index) = mode;
  return *this;
}

BlockHarness& BlockHarness::SetModesFromZeroCrossings() {
  const Eigen::VectorXd g = ZeroCrossings();
  for (Eigen::Index i = 0; i < g.size(); ++i) modes_[i] = Sgn(g[i]);
  return *this;
}

Eigen::VectorXd BlockHarness::Output(int port) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(block_.output_port(port).width);
  block_.CalcOutput(port, context_, VectorRef(y.data(), y.size()));
  return y;
}

Eigen::VectorXd BlockHarness::Derivatives() const {
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(block_.continuous_state_size());
  block_.CalcDerivatives(context_, VectorRef(dx.data(), dx.size()));
  return dx;
}

Eigen::VectorXd BlockHarness::DiscreteUpdate() const {
  Eigen::VectorXd next = Eigen::VectorXd::Zero(block_.discrete_state_size());
  block_.CalcDiscreteUpdate(context_, VectorRef(next.data(), next.size()));
  return next;
}

Eigen::VectorXd BlockHarness::ZeroCrossings() const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(block_.num_zero_crossings());
  block_.CalcZeroCrossings(context_, VectorRef(g.data(), g.size()));
  return g;
}

}  // namespace blocksim
