#pragma once
// A diagram flattened and compiled once: every leaf block with its full name ("ctrl/eso"), the
// layout of one contiguous continuous-state vector, one discrete-state vector and one signal
// buffer in which every output port has an offset, and an execution order of output ports sorted
// over direct-feedthrough edges.
//
// The compiled model is immutable: any number of runs, on any number of threads, share it. What a
// run changes (signals, discrete states, modes, tuned parameters) lives in its RunState
// (run_state.h); the evaluation methods here read the model and write only the state they are
// given.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_recipe.h"
#include "core/context.h"
#include "core/diagram.h"
#include "core/state_span.h"

namespace blocksim {

class RunState;

// Where a signal lives in the signal buffer.
struct SignalSlot {
  int offset = 0;
  int width = 1;
  std::string unit;
  std::string name;  // "ctrl/eso.xhat": the output port that drives it
};

class CompiledModel {
 public:
  // One output port's place in an evaluation.
  struct OutputStep {
    int leaf;
    int port;
    int offset;
    int width;
  };
  // What one evaluation covers: the whole model, or one of its parts (parts()). An evaluation in
  // a scope computes its signals, derivatives and zero-crossing functions only, and leaves the
  // rest of the buffers as they were.
  struct Scope {
    std::vector<OutputStep> order;  // the ports an input reads, in execution order
    std::vector<int> leaves;        // every leaf it evaluates
    std::vector<int> stateful_leaves;
    std::vector<StateSpan> states;  // its continuous states, adjacent leaves' joined
    std::vector<int> crossing_leaves;
    std::vector<int> functions;  // its zero-crossing functions
    std::vector<int> resets;     // its entries in reset_leaves()
  };

  // Flattens and checks `diagram`; throws CompileError naming blocks and ports, attached to the
  // origin of the block or connection at fault.
  static CompiledModel Compile(Diagram diagram);

  CompiledModel(CompiledModel&&) noexcept;
  CompiledModel& operator=(CompiledModel&&) noexcept;
  ~CompiledModel();

  const std::string& name() const { return name_; }
  int num_blocks() const { return static_cast<int>(leaves_.size()); }
  // The block as compiled; a run may have rebuilt it with other parameters (RunState::block).
  const Block& block(int index) const { return *leaves_[index].block; }
  const std::string& block_name(int index) const { return leaves_[index].name; }
  const Origin& block_origin(int index) const { return leaves_[index].origin; }
  // How the leaf was made, or nullptr for a block built in C++ without the registry.
  const BlockRecipe* recipe(int index) const;
  const BlockSlots& slots(int index) const { return leaves_[index].slots; }
  // The index of the leaf with that full name, or -1.
  int FindBlock(const std::string& full_name) const;

  int continuous_state_size() const { return static_cast<int>(x0_.size()); }
  int discrete_state_size() const { return static_cast<int>(xd0_.size()); }
  int signal_size() const { return signal_size_; }
  int num_zero_crossings() const { return num_modes_; }
  const std::vector<double>& continuous_initial_state() const { return x0_; }
  const std::vector<double>& discrete_initial_state() const { return xd0_; }

  // Resolves "block.port" (full block name, or a subsystem's outport such as "ctrl.u") to the
  // signal that drives it. Throws CompileError for an unknown reference, and for an `element`
  // (counted from 0; -1 for the whole signal) past the signal's width.
  SignalSlot FindSignal(const std::string& reference, int element = -1) const;
  // The slot of output `port` of leaf `leaf`.
  SignalSlot SlotOf(int leaf, int port) const;
  // Every output declared a performance index (OutputRole::kPerformanceIndex), in leaf order,
  // named by its block ("itae"), or by block and port ("meter.E") when a block has several.
  struct NamedIndex {
    std::string name;
    SignalSlot slot;
  };
  std::vector<NamedIndex> PerformanceIndices() const;

  // "block 'ctrl/eso' state 'xhat2'" for continuous state element `index`; likewise signals.
  std::string DescribeContinuousState(int index) const;
  std::string DescribeSignal(int offset) const;

  // The whole model as one scope.
  const Scope& whole() const { return whole_; }
  // The parts of the model that no signal path joins, when there are several (none otherwise):
  // independent loops in one diagram. A block that depends on time alone (no inputs, no
  // continuous state: a Step, a Constant, a sampled noise) joins no parts; it is evaluated in
  // each part that reads it. Every continuous state belongs to exactly one part, and every
  // zero-crossing function to one part or, for a block of time alone, to none; an event of a
  // part can be located and stepped past in that part alone (docs/engine.md, "Events local to
  // their part").
  const std::vector<Scope>& parts() const { return parts_; }
  // The part of zero-crossing function `function` when there are parts, or -1 for a function
  // of time alone.
  int part_of_function(int function) const { return function_part_[function]; }

  // --- Evaluation of a run, at state.buffers().time and .continuous; none allocates. ---
  // Every output port of `scope` that an input reads, in execution order: what the blocks'
  // derivatives, updates and crossing functions see. The ports no input reads (logged signals,
  // performance indices, ports left open) keep their last values until EvaluateOutputSteps.
  void EvaluateOutputs(RunState& state, const Scope& scope) const;
  // The output ports no input reads, in execution order.
  const std::vector<OutputStep>& unread_outputs() const { return unread_order_; }
  // Some of them (`steps`, in execution order). Requires EvaluateOutputs() of the whole model at
  // the same point.
  void EvaluateOutputSteps(RunState& state, const std::vector<OutputStep>& steps) const;
  // The derivatives of the states of `scope`, into their places in `derivatives`; requires
  // EvaluateOutputs() of the scope at the same point. Likewise the zero-crossing functions.
  void EvaluateDerivatives(RunState& state, const Scope& scope, double* derivatives) const;
  void EvaluateZeroCrossings(RunState& state, const Scope& scope, double* functions) const;
  // Updates the discrete state of the blocks with a sample hit at the state's time. Requires
  // EvaluateOutputs() at the same point. Returns whether any block was updated.
  bool UpdateDiscreteStates(RunState& state) const;
  // The offset of the first non-finite signal in execution order (the read ports, then the
  // unread ones), or -1: the output that made a NaN or an infinity from finite inputs.
  int FirstNonFiniteOutput(const RunState& state) const;
  // The leaves that declare a reset map (Block::CalcStateReset).
  const std::vector<int>& reset_leaves() const { return reset_leaves_; }
  // Whether any zero crossing of `leaf` changed mode in this major step's update.
  bool ModesChanged(const RunState& state, int leaf) const;
  // Applies the reset map of `leaf` to its slice of `continuous`, through `scratch` (the size of
  // the continuous state). Requires EvaluateOutputs() at the state's point. Returns whether the
  // state jumped.
  bool ResetState(RunState& state, int leaf, double* continuous, double* scratch) const;
  // Lets every block with a workspace advance it at a major step (Block::AdvanceMajorStep).
  // Requires EvaluateOutputs() at the same point. Returns whether any block's outputs changed.
  bool AdvanceWorkspaces(RunState& state) const;
  // The earliest sample hit or block time event strictly after `time`.
  double NextScheduledTime(const RunState& state, double time) const;

 private:
  struct Leaf {
    std::string name;
    std::unique_ptr<const Block> block;
    std::optional<BlockRecipe> recipe;
    Origin origin;
    BlockSlots slots;
    std::vector<int> output_offset;
  };
  CompiledModel() = default;
  friend class ModelCompiler;

  std::string name_;
  std::vector<Leaf> leaves_;
  Scope whole_;
  std::vector<Scope> parts_;
  std::vector<int> function_part_;
  std::vector<OutputStep> unread_order_;  // the ports no input reads
  std::vector<int> sampled_leaves_;
  std::vector<int> timed_leaves_;
  std::vector<int> reset_leaves_;
  std::vector<double> x0_;
  std::vector<double> xd0_;
  int signal_size_ = 0;
  int num_modes_ = 0;
  // Subsystem outports ("ctrl.u") and the leaf output that drives each.
  std::vector<std::pair<std::string, SignalSlot>> aliases_;
};

}  // namespace blocksim
