#include "core/compiled_model.h"

#include <cmath>
#include <limits>

#include "core/base/errors.h"

namespace blocksim {
namespace {

// Sample hits are computed as offset + k * period, so a hit is recognised up to rounding.
double TimeTolerance(double time) {
  return 64 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(time));
}

bool IsSampleHit(const SampleTime& sample, double time) {
  if (time < sample.offset - TimeTolerance(time)) return false;
  const double k = std::round((time - sample.offset) / sample.period);
  return std::abs(time - (sample.offset + k * sample.period)) <= TimeTolerance(time);
}

double NextSampleHit(const SampleTime& sample, double time) {
  if (time < sample.offset - TimeTolerance(time)) return sample.offset;
  double k = std::floor((time - sample.offset) / sample.period) + 1;
  double hit = sample.offset + k * sample.period;
  if (hit <= time + TimeTolerance(time)) hit = sample.offset + (k + 1) * sample.period;
  return hit;
}

}  // namespace

CompiledModel::CompiledModel(CompiledModel&&) noexcept = default;
CompiledModel& CompiledModel::operator=(CompiledModel&&) noexcept = default;
CompiledModel::~CompiledModel() = default;

void CompiledModel::BindContexts() {
  buffers_->discrete = discrete_.data();
  buffers_->signals = signals_.data();
  buffers_->modes = modes_.data();
  buffers_->continuous = x0_.data();
  contexts_.clear();
  for (const Leaf& leaf : leaves_) contexts_.emplace_back(buffers_.get(), &leaf.slots);
}

int CompiledModel::FindBlock(const std::string& full_name) const {
  for (int i = 0; i < num_blocks(); ++i) {
    if (leaves_[i].name == full_name) return i;
  }
  return -1;
}

SignalSlot CompiledModel::SlotOf(int leaf, int port) const {
  const OutputPort& output = leaves_[leaf].block->output_port(port);
  return {leaves_[leaf].output_offset[port], output.width, output.unit,
          leaves_[leaf].name + "." + output.name};
}

SignalSlot CompiledModel::FindSignal(const std::string& reference) const {
  const auto dot = reference.rfind('.');
  if (dot != std::string::npos) {
    const int leaf = FindBlock(reference.substr(0, dot));
    if (leaf >= 0) {
      const int port = leaves_[leaf].block->FindOutput(reference.substr(dot + 1));
      if (port >= 0) return SlotOf(leaf, port);
      throw CompileError({}, "block '" + reference.substr(0, dot) + "' has no output '" +
                                 reference.substr(dot + 1) + "'");
    }
  }
  for (const auto& [name, slot] : aliases_) {
    if (name == reference) return slot;
  }
  throw CompileError({}, "no signal '" + reference + "' (write 'block.port', with the block's " +
                             "full name such as 'ctrl/eso.xhat')");
}

std::string CompiledModel::DescribeContinuousState(int index) const {
  for (const Leaf& leaf : leaves_) {
    const int local = index - leaf.slots.continuous_offset;
    if (local >= 0 && local < leaf.slots.continuous_size) {
      return "block '" + leaf.name + "' state '" + leaf.block->continuous_state_names()[local] +
             "'";
    }
  }
  return "state " + std::to_string(index);
}

std::string CompiledModel::DescribeSignal(int offset) const {
  for (const Leaf& leaf : leaves_) {
    for (int port = 0; port < leaf.block->num_outputs(); ++port) {
      const int local = offset - leaf.output_offset[port];
      if (local >= 0 && local < leaf.block->output_port(port).width) {
        std::string text = "block '" + leaf.name + "' output '" +
                           leaf.block->output_port(port).name + "'";
        if (leaf.block->output_port(port).width > 1) {
          text += " element " + std::to_string(local);
        }
        return text;
      }
    }
  }
  return "signal " + std::to_string(offset);
}

void CompiledModel::EvaluateOutputs() {
  for (const OutputStep& step : order_) {
    const Leaf& leaf = leaves_[step.leaf];
    leaf.block->CalcOutput(step.port, contexts_[step.leaf],
                           VectorRef(signals_.data() + leaf.output_offset[step.port], step.width));
  }
}

void CompiledModel::EvaluateDerivatives(double* derivatives) {
  for (int index : stateful_leaves_) {
    const Leaf& leaf = leaves_[index];
    leaf.block->CalcDerivatives(
        contexts_[index],
        VectorRef(derivatives + leaf.slots.continuous_offset, leaf.slots.continuous_size));
  }
}

void CompiledModel::EvaluateZeroCrossings(double* functions) {
  for (int index : crossing_leaves_) {
    const Leaf& leaf = leaves_[index];
    leaf.block->CalcZeroCrossings(
        contexts_[index],
        VectorRef(functions + leaf.slots.mode_offset, leaf.block->num_zero_crossings()));
  }
}

bool CompiledModel::UpdateDiscreteStates() {
  // Every update reads the pre-update values, so blocks sampled at the same time see each other's
  // held outputs regardless of their order; the new values are committed together.
  bool updated = false;
  for (int index : sampled_leaves_) {
    const Leaf& leaf = leaves_[index];
    if (!IsSampleHit(leaf.block->sample_time(), buffers_->time)) continue;
    leaf.block->CalcDiscreteUpdate(
        contexts_[index],
        VectorRef(discrete_next_.data() + leaf.slots.discrete_offset, leaf.slots.discrete_size));
    updated = true;
  }
  if (!updated) return false;
  for (int index : sampled_leaves_) {
    const Leaf& leaf = leaves_[index];
    if (!IsSampleHit(leaf.block->sample_time(), buffers_->time)) continue;
    std::copy_n(discrete_next_.begin() + leaf.slots.discrete_offset, leaf.slots.discrete_size,
                discrete_.begin() + leaf.slots.discrete_offset);
  }
  return true;
}

double CompiledModel::NextScheduledTime(double time) const {
  double next = kNever;
  for (int index : sampled_leaves_) {
    next = std::min(next, NextSampleHit(leaves_[index].block->sample_time(), time));
  }
  for (int index : timed_leaves_) {
    next = std::min(next, leaves_[index].block->NextTimeEvent(time));
  }
  return next;
}

}  // namespace blocksim
