#include "core/compiled_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/errors.h"
#include "core/run_state.h"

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

const BlockRecipe* CompiledModel::recipe(int index) const {
  const auto& recipe = leaves_[index].recipe;
  return recipe ? &*recipe : nullptr;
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

namespace {

SignalSlot CheckElement(SignalSlot slot, int element) {
  if (element >= slot.width) {
    throw CompileError({}, "element " + std::to_string(element) + " of '" + slot.name +
                               "' is past the signal's width " + std::to_string(slot.width) +
                               " (elements count from 0)");
  }
  return slot;
}

}  // namespace

SignalSlot CompiledModel::FindSignal(const std::string& reference, int element) const {
  const auto dot = reference.rfind('.');
  if (dot != std::string::npos) {
    const int leaf = FindBlock(reference.substr(0, dot));
    if (leaf >= 0) {
      const int port = leaves_[leaf].block->FindOutput(reference.substr(dot + 1));
      if (port >= 0) return CheckElement(SlotOf(leaf, port), element);
      throw CompileError({}, "block '" + reference.substr(0, dot) + "' has no output '" +
                                 reference.substr(dot + 1) + "'");
    }
  }
  for (const auto& [name, slot] : aliases_) {
    if (name == reference) return CheckElement(slot, element);
  }
  throw CompileError({}, "no signal '" + reference + "' (write 'block.port', with the block's " +
                             "full name such as 'ctrl/eso.xhat')");
}

std::vector<CompiledModel::NamedIndex> CompiledModel::PerformanceIndices() const {
  std::vector<NamedIndex> indices;
  for (int leaf = 0; leaf < num_blocks(); ++leaf) {
    const Block& block = *leaves_[leaf].block;
    std::vector<int> ports;
    for (int port = 0; port < block.num_outputs(); ++port) {
      if (block.output_port(port).role == OutputRole::kPerformanceIndex) ports.push_back(port);
    }
    for (int port : ports) {
      const SignalSlot slot = SlotOf(leaf, port);
      indices.push_back({ports.size() == 1 ? leaves_[leaf].name : slot.name, slot});
    }
  }
  return indices;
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
        std::string text =
            "block '" + leaf.name + "' output '" + leaf.block->output_port(port).name + "'";
        if (leaf.block->output_port(port).width > 1) {
          text += " element " + std::to_string(local);
        }
        return text;
      }
    }
  }
  return "signal " + std::to_string(offset);
}

namespace {

template <class Steps>
void EvaluateSteps(const Steps& steps, RunState& state) {
  double* signals = state.signal_data();
  for (const auto& step : steps) {
    state.block(step.leaf).CalcOutput(step.port, state.context(step.leaf),
                                      VectorRef(signals + step.offset, step.width));
  }
}

}  // namespace

void CompiledModel::EvaluateOutputs(RunState& state, const Scope& scope) const {
  EvaluateSteps(scope.order, state);
}

void CompiledModel::EvaluateOutputSteps(RunState& state,
                                        const std::vector<OutputStep>& steps) const {
  EvaluateSteps(steps, state);
}

void CompiledModel::EvaluateDerivatives(RunState& state, const Scope& scope,
                                        double* derivatives) const {
  for (int index : scope.stateful_leaves) {
    const BlockSlots& slots = leaves_[index].slots;
    state.block(index).CalcDerivatives(
        state.context(index),
        VectorRef(derivatives + slots.continuous_offset, slots.continuous_size));
  }
}

void CompiledModel::EvaluateZeroCrossings(RunState& state, const Scope& scope,
                                          double* functions) const {
  for (int index : scope.crossing_leaves) {
    const Block& block = state.block(index);
    block.CalcZeroCrossings(
        state.context(index),
        VectorRef(functions + leaves_[index].slots.mode_offset, block.num_zero_crossings()));
  }
}

bool CompiledModel::UpdateDiscreteStates(RunState& state) const {
  // Every update reads the pre-update values, so blocks sampled at the same time see each other's
  // held outputs regardless of their order; the new values are committed together.
  const double time = state.buffers().time;
  std::vector<double>& next = state.discrete_next();
  bool updated = false;
  for (int index : sampled_leaves_) {
    const Block& block = state.block(index);
    if (!IsSampleHit(block.sample_time(), time)) continue;
    const BlockSlots& slots = leaves_[index].slots;
    block.CalcDiscreteUpdate(state.context(index),
                             VectorRef(next.data() + slots.discrete_offset, slots.discrete_size));
    updated = true;
  }
  if (!updated) return false;
  std::vector<double>& discrete = state.discrete_state();
  for (int index : sampled_leaves_) {
    if (!IsSampleHit(state.block(index).sample_time(), time)) continue;
    const BlockSlots& slots = leaves_[index].slots;
    std::copy_n(next.begin() + slots.discrete_offset, slots.discrete_size,
                discrete.begin() + slots.discrete_offset);
  }
  return true;
}

int CompiledModel::FirstNonFiniteOutput(const RunState& state) const {
  const std::vector<double>& signals = state.signals();
  // One sum over the buffer tells whether any signal is non-finite (a sum of finite signals that
  // overflows only costs the search); only then are the ports searched in their order.
  double sum = 0;
  for (double signal : signals) sum += signal;
  if (std::isfinite(sum)) return -1;
  for (const std::vector<OutputStep>* steps : {&whole_.order, &unread_order_}) {
    for (const OutputStep& step : *steps) {
      for (int k = step.offset; k < step.offset + step.width; ++k) {
        if (!std::isfinite(signals[k])) return k;
      }
    }
  }
  return -1;
}

bool CompiledModel::ModesChanged(const RunState& state, int leaf) const {
  const int offset = leaves_[leaf].slots.mode_offset;
  const int count = state.block(leaf).num_zero_crossings();
  const std::vector<double>& modes = state.modes();
  const std::vector<double>& previous = state.previous_modes();
  return !std::equal(modes.begin() + offset, modes.begin() + offset + count,
                     previous.begin() + offset);
}

bool CompiledModel::ResetState(RunState& state, int leaf, double* continuous,
                               double* scratch) const {
  const BlockSlots& slots = leaves_[leaf].slots;
  // Through a copy: the context reads the same state the block writes.
  std::copy_n(continuous + slots.continuous_offset, slots.continuous_size, scratch);
  if (!state.block(leaf).CalcStateReset(state.context(leaf),
                                        VectorRef(scratch, slots.continuous_size))) {
    return false;
  }
  std::copy_n(scratch, slots.continuous_size, continuous + slots.continuous_offset);
  return true;
}

bool CompiledModel::AdvanceWorkspaces(RunState& state) const {
  bool changed = false;
  for (int index : state.workspace_leaves()) {
    changed = state.block(index).AdvanceMajorStep(state.context(index)) || changed;
  }
  return changed;
}

double CompiledModel::NextScheduledTime(const RunState& state, double time) const {
  double next = kNever;
  for (int index : sampled_leaves_) {
    next = std::min(next, NextSampleHit(state.block(index).sample_time(), time));
  }
  for (int index : timed_leaves_) {
    next = std::min(next, state.block(index).NextTimeEvent(time));
  }
  return next;
}

}  // namespace blocksim
