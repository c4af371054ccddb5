#pragma once
// A diagram flattened and compiled once: every leaf block with its full name ("ctrl/eso"), one
// contiguous continuous-state vector, one discrete-state vector, one signal buffer in which every
// output port has an offset, and an execution order of output ports sorted over
// direct-feedthrough edges. This is the object the simulator integrates.

#include <memory>
#include <string>
#include <vector>

#include "core/block.h"
#include "core/context.h"
#include "core/diagram.h"

namespace blocksim {

// Where a signal lives in the signal buffer.
struct SignalSlot {
  int offset = 0;
  int width = 1;
  std::string unit;
  std::string name;  // "ctrl/eso.xhat": the output port that drives it
};

class CompiledModel {
 public:
  // Flattens and checks `diagram`; throws CompileError naming blocks and ports, attached to the
  // origin of the block or connection at fault.
  static CompiledModel Compile(Diagram diagram);

  CompiledModel(CompiledModel&&) noexcept;
  CompiledModel& operator=(CompiledModel&&) noexcept;
  ~CompiledModel();

  const std::string& name() const { return name_; }
  int num_blocks() const { return static_cast<int>(leaves_.size()); }
  const Block& block(int index) const { return *leaves_[index].block; }
  const std::string& block_name(int index) const { return leaves_[index].name; }
  // The index of the leaf with that full name, or -1.
  int FindBlock(const std::string& full_name) const;

  int continuous_state_size() const { return static_cast<int>(x0_.size()); }
  int discrete_state_size() const { return static_cast<int>(xd0_.size()); }
  int num_zero_crossings() const { return num_modes_; }
  const std::vector<double>& continuous_initial_state() const { return x0_; }
  const std::vector<double>& discrete_initial_state() const { return xd0_; }

  // Resolves "block.port" (full block name, or a subsystem's outport such as "ctrl.u") to the
  // signal that drives it. Throws CompileError for an unknown reference.
  SignalSlot FindSignal(const std::string& reference) const;

  // "block 'ctrl/eso' state 'xhat2'" for continuous state element `index`; likewise signals.
  std::string DescribeContinuousState(int index) const;
  std::string DescribeSignal(int offset) const;

  // --- Evaluation, used by the simulator; none of these allocates. ---
  EvaluationBuffers& buffers() { return *buffers_; }
  const std::vector<double>& signals() const { return signals_; }
  std::vector<double>& discrete_state() { return discrete_; }
  std::vector<double>& modes() { return modes_; }

  // Every output port, in execution order, at buffers().time and buffers().continuous.
  void EvaluateOutputs();
  // Requires EvaluateOutputs() at the same point.
  void EvaluateDerivatives(double* derivatives);
  void EvaluateZeroCrossings(double* functions);
  // Updates the discrete state of the blocks with a sample hit at buffers().time.
  // Requires EvaluateOutputs() at the same point. Returns whether any block was updated.
  bool UpdateDiscreteStates();
  // The earliest sample hit or block time event strictly after `time`.
  double NextScheduledTime(double time) const;

 private:
  struct Leaf {
    std::string name;
    std::unique_ptr<Block> block;
    Origin origin;
    BlockSlots slots;
    std::vector<int> output_offset;
  };
  struct OutputStep {
    int leaf;
    int port;
    int width;
  };

  CompiledModel() = default;
  friend class ModelCompiler;
  // Points every block's context at the buffers; done once the leaves stop moving.
  void BindContexts();
  SignalSlot SlotOf(int leaf, int port) const;

  std::string name_;
  std::vector<Leaf> leaves_;
  std::vector<Context> contexts_;
  std::vector<OutputStep> order_;
  std::vector<int> stateful_leaves_;
  std::vector<int> sampled_leaves_;
  std::vector<int> crossing_leaves_;
  std::vector<int> timed_leaves_;
  std::vector<double> x0_;
  std::vector<double> xd0_;
  std::vector<double> discrete_;
  std::vector<double> discrete_next_;
  std::vector<double> signals_;
  std::vector<double> modes_;
  int num_modes_ = 0;
  // Subsystem outports ("ctrl.u") and the leaf output that drives each.
  std::vector<std::pair<std::string, SignalSlot>> aliases_;
  // On the heap so that the contexts' pointers to it survive moves of the model.
  std::unique_ptr<EvaluationBuffers> buffers_ = std::make_unique<EvaluationBuffers>();
};

}  // namespace blocksim
