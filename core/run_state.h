#pragma once
// Everything one run of a compiled model changes: the signal buffer, the discrete states, the
// modes of the zero crossings, the blocks' workspaces and contexts, and the blocks rebuilt with
// this run's values of tunable parameters. Each simulator owns one; the compiled model it reads is
// shared.
//
// Tuning rebuilds a leaf from its recipe (block_recipe.h) with the new value and keeps it only
// if it has the compiled block's shape (ports, widths, states, zero crossings), so the compiled
// layout stays valid. Structural parameters (widths, orders) need a new compile.

#include <memory>
#include <string>
#include <vector>

#include "core/compiled_model.h"
#include "core/context.h"
#include "core/parameters.h"

namespace blocksim {

class RunState {
 public:
  // The initial state of `model`, which must outlive the run state.
  explicit RunState(const CompiledModel& model);
  RunState(RunState&&) noexcept;
  RunState& operator=(RunState&&) noexcept;
  ~RunState();

  const CompiledModel& model() const { return *model_; }

  // Back to the initial state: initial discrete states, modes 0, signals 0, workspaces reset.
  // Tuned parameters stay.
  void Reset();

  // Sets tunable parameter `parameter` of leaf `block` (its full name, "ctrl/eso") for this run.
  // Throws ParameterError naming the block and parameter for an unknown block or parameter, a
  // structural parameter, a block without a recipe, or a value its rules reject.
  void SetParameter(const std::string& block, const std::string& parameter,
                    const ParameterValue& value);
  // The compiled parameters again, for every leaf.
  void ClearParameters();

  // The block as this run evaluates it, and the parameters it was built from (nullptr without a
  // recipe).
  const Block& block(int leaf) const { return *blocks_[leaf]; }
  const Parameters* parameters(int leaf) const;

  // x(0) with this run's tuned initial states.
  const std::vector<double>& continuous_initial_state() const { return x0_; }

  // --- The buffers the compiled model evaluates into. ---
  EvaluationBuffers& buffers() { return *buffers_; }
  const Context& context(int leaf) const { return contexts_[leaf]; }
  // The leaves that have a workspace (Block::MakeWorkspace), in leaf order.
  const std::vector<int>& workspace_leaves() const { return workspace_leaves_; }
  const std::vector<double>& signals() const { return signals_; }
  double* signal_data() { return signals_.data(); }
  std::vector<double>& discrete_state() { return discrete_; }
  std::vector<double>& discrete_next() { return discrete_next_; }
  std::vector<double>& modes() { return modes_; }
  const std::vector<double>& modes() const { return modes_; }
  std::vector<double>& previous_modes() { return previous_modes_; }
  const std::vector<double>& previous_modes() const { return previous_modes_; }

 private:
  void Install(int leaf, std::unique_ptr<Block> block, Parameters parameters);
  // The context of `leaf` over a fresh workspace of its current block.
  void MakeContext(int leaf);

  const CompiledModel* model_;
  std::vector<const Block*> blocks_;
  std::vector<std::unique_ptr<Block>> tuned_;  // per leaf; null where the compiled one serves
  std::vector<Parameters> tuned_parameters_;   // per leaf; empty where not tuned
  std::vector<double> x0_;
  std::vector<double> xd0_;
  std::vector<double> signals_;
  std::vector<double> discrete_;
  std::vector<double> discrete_next_;
  std::vector<double> modes_;
  std::vector<double> previous_modes_;
  // On the heap so that the contexts' pointers to it survive moves of the run state.
  std::unique_ptr<EvaluationBuffers> buffers_ = std::make_unique<EvaluationBuffers>();
  std::vector<std::unique_ptr<Workspace>> workspaces_;  // per leaf; null for most
  std::vector<int> workspace_leaves_;
  std::vector<Context> contexts_;
};

}  // namespace blocksim
