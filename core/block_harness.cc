#include "core/block_harness.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/base/numbers.h"
#include "core/sgn.h"

namespace blocksim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Throws std::logic_error for the first element of `values` that is NaN or, unless
// `infinite_allowed`, infinite; `what` names the values and `why` says what that means.
void RequireComputed(const Block& block, const Eigen::VectorXd& values, bool infinite_allowed,
                     const std::string& what, const std::string& why) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i]) || (!infinite_allowed && std::isinf(values[i]))) {
      throw std::logic_error(block.type() + ": element " + std::to_string(i) + " of " + what +
                             " is " + FormatNumber(values[i]) + " " + why);
    }
  }
}

std::string NamesOf(const Block& block, const std::vector<bool>& inputs) {
  std::string names;
  for (int i = 0; i < block.num_inputs(); ++i) {
    if (inputs[i]) names += (names.empty() ? "'" : ", '") + block.input_port(i).name + "'";
  }
  return names.empty() ? "none" : names;
}

}  // namespace

BlockHarness::BlockHarness(const Block& block)
    : block_(block),
      workspace_(block.MakeWorkspace()),
      context_(&buffers_, &slots_, workspace_.get()) {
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

bool BlockHarness::AdvanceMajorStep() { return block_.AdvanceMajorStep(context_); }

BlockHarness& BlockHarness::SetChecked(bool checked) {
  checked_ = checked;
  return *this;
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

BlockHarness& BlockHarness::SetInput(std::string_view port, const Eigen::VectorXd& value) {
  return SetInput(InputIndex(port), value);
}

BlockHarness& BlockHarness::SetInput(std::string_view port, double value) {
  return SetInput(InputIndex(port), value);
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
  const OutputPort& output = block_.output_port(port);
  if (!checked_) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(output.width);
    block_.CalcOutput(port, context_, VectorRef(y.data(), y.size()));
    return y;
  }
  // The inputs the port may not read become NaN in a copy of the signals.
  std::vector<bool> unread(block_.num_inputs());
  std::vector<double> signals = signals_;
  for (int i = 0; i < block_.num_inputs(); ++i) {
    unread[i] = !output.feedthrough.DependsOn(i);
    if (!unread[i]) continue;
    std::fill_n(signals.begin() + slots_.input_offset[i], slots_.input_width[i], kNaN);
  }
  RequireFiniteInputs(unread);
  EvaluationBuffers buffers = buffers_;
  buffers.signals = signals.data();
  const Context context(&buffers, &slots_, workspace_.get());
  Eigen::VectorXd y = Eigen::VectorXd::Constant(output.width, kNaN);
  block_.CalcOutput(port, context, VectorRef(y.data(), y.size()));
  RequireComputed(block_, y, false, "output '" + output.name + "'",
                  "with the inputs it does not declare as feedthrough (" + NamesOf(block_, unread) +
                      ") set to NaN: CalcOutput reads one of them or leaves the element unwritten");
  return y;
}

Eigen::VectorXd BlockHarness::Output(std::string_view port) const {
  return Output(OutputIndex(port));
}

Eigen::VectorXd BlockHarness::Derivatives() const {
  return Evaluate(&Block::CalcDerivatives, block_.continuous_state_size(), "the derivatives",
                  "CalcDerivatives", false);
}

Eigen::VectorXd BlockHarness::DiscreteUpdate() const {
  return Evaluate(&Block::CalcDiscreteUpdate, block_.discrete_state_size(), "the discrete update",
                  "CalcDiscreteUpdate", false);
}

Eigen::VectorXd BlockHarness::ZeroCrossings() const {
  return Evaluate(&Block::CalcZeroCrossings, block_.num_zero_crossings(), "the zero crossings",
                  "CalcZeroCrossings", true);
}

Eigen::VectorXd BlockHarness::Evaluate(Calc calc, int size, const std::string& what,
                                       const std::string& method, bool infinite_allowed) const {
  RequireFiniteInputs(std::vector<bool>(block_.num_inputs(), false));
  Eigen::VectorXd values = Eigen::VectorXd::Constant(size, checked_ ? kNaN : 0);
  (block_.*calc)(context_, VectorRef(values.data(), values.size()));
  if (checked_) {
    RequireComputed(block_, values, infinite_allowed, what,
                    "from finite inputs: " + method + " leaves it unwritten or overflows");
  }
  return values;
}

int BlockHarness::InputIndex(std::string_view port) const {
  const int index = block_.FindInput(port);
  if (index < 0) {
    throw std::invalid_argument(block_.type() + " has no input '" + std::string(port) + "'");
  }
  return index;
}

int BlockHarness::OutputIndex(std::string_view port) const {
  const int index = block_.FindOutput(port);
  if (index < 0) {
    throw std::invalid_argument(block_.type() + " has no output '" + std::string(port) + "'");
  }
  return index;
}

void BlockHarness::RequireFiniteInputs(const std::vector<bool>& skipped) const {
  if (!checked_) return;
  for (int i = 0; i < block_.num_inputs(); ++i) {
    if (skipped[i]) continue;
    for (int k = 0; k < slots_.input_width[i]; ++k) {
      if (!std::isfinite(signals_[slots_.input_offset[i] + k])) {
        throw std::invalid_argument("checked evaluation of " + block_.type() +
                                    " needs finite inputs; input '" + block_.input_port(i).name +
                                    "' is not");
      }
    }
  }
}

}  // namespace blocksim
