#pragma once
// What a block sees during one evaluation: the time, its inputs, its own states and the modes of
// its zero crossings, all as views into the engine's buffers.

#include <vector>

#include "core/eigen_types.h"

namespace blocksim {

// The engine's buffers at the point being evaluated. The engine repoints `continuous` at the
// solver's trial state before each evaluation; the rest live in the compiled model.
struct EvaluationBuffers {
  double time = 0;
  const double* continuous = nullptr;
  const double* discrete = nullptr;
  const double* signals = nullptr;
  const double* modes = nullptr;
  const double* previous_modes = nullptr;  // the modes before the current major step's update
};

// Where one block's inputs and states sit in those buffers, fixed at compilation.
struct BlockSlots {
  std::vector<int> input_offset;
  std::vector<int> input_width;
  int continuous_offset = 0;
  int continuous_size = 0;
  int discrete_offset = 0;
  int discrete_size = 0;
  int mode_offset = 0;
};

class Workspace;

class Context {
 public:
  Context(const EvaluationBuffers* buffers, const BlockSlots* slots, Workspace* workspace = nullptr)
      : buffers_(buffers), slots_(slots), workspace_(workspace) {}

  double time() const { return buffers_->time; }

  ConstVectorRef input(int port) const {
    return ConstVectorRef(buffers_->signals + slots_->input_offset[port],
                          slots_->input_width[port]);
  }
  // The first element of an input; most ports are scalar.
  double input_value(int port) const { return buffers_->signals[slots_->input_offset[port]]; }

  ConstVectorRef continuous_state() const {
    return ConstVectorRef(buffers_->continuous + slots_->continuous_offset,
                          slots_->continuous_size);
  }
  ConstVectorRef discrete_state() const {
    return ConstVectorRef(buffers_->discrete + slots_->discrete_offset, slots_->discrete_size);
  }

  // The side of zero crossing `index` (-1, 0 or +1) held since the start of the current major
  // step. Blocks compute their discontinuous outputs from the mode, not from the live value, so
  // the solver integrates a smooth right-hand side within a step and the engine moves the
  // discontinuity to the located crossing.
  double mode(int index) const { return buffers_->modes[slots_->mode_offset + index]; }
  // During CalcStateReset: the mode of zero crossing `index` before this major step's update, so
  // that a block can tell a rising crossing (-1 to 0 or +1) from a falling one.
  double previous_mode(int index) const {
    return buffers_->previous_modes[slots_->mode_offset + index];
  }

  // The block's workspace for this run (block.h), as the type its MakeWorkspace made.
  template <class W>
  W& workspace() const {
    return static_cast<W&>(*workspace_);
  }

 private:
  const EvaluationBuffers* buffers_;
  const BlockSlots* slots_;
  Workspace* workspace_;
};

}  // namespace blocksim
