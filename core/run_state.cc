#include "core/run_state.h"

#include <algorithm>

#include "core/base/errors.h"
#include "core/base/join_names.h"
#include "core/block_registry.h"

namespace blocksim {
namespace {

bool SameFeedthrough(const Block& a, const Block& b, int port) {
  for (int input = 0; input < a.num_inputs(); ++input) {
    if (a.output_port(port).feedthrough.DependsOn(input) !=
        b.output_port(port).feedthrough.DependsOn(input)) {
      return false;
    }
  }
  return true;
}

// Whether `tuned` can take `compiled`'s place in the compiled layout.
bool SameShape(const Block& compiled, const Block& tuned) {
  if (compiled.num_inputs() != tuned.num_inputs() ||
      compiled.num_outputs() != tuned.num_outputs() ||
      compiled.continuous_state_size() != tuned.continuous_state_size() ||
      compiled.discrete_state_size() != tuned.discrete_state_size() ||
      compiled.num_zero_crossings() != tuned.num_zero_crossings()) {
    return false;
  }
  for (int i = 0; i < compiled.num_inputs(); ++i) {
    if (compiled.input_port(i).width != tuned.input_port(i).width) return false;
  }
  for (int o = 0; o < compiled.num_outputs(); ++o) {
    if (compiled.output_port(o).width != tuned.output_port(o).width ||
        !SameFeedthrough(compiled, tuned, o)) {
      return false;
    }
  }
  return true;
}

}  // namespace

RunState::RunState(const CompiledModel& model)
    : model_(&model),
      tuned_(model.num_blocks()),
      tuned_parameters_(model.num_blocks()),
      x0_(model.continuous_initial_state()),
      xd0_(model.discrete_initial_state()),
      signals_(model.signal_size(), 0.0),
      discrete_(xd0_),
      discrete_next_(xd0_),
      modes_(model.num_zero_crossings(), 0.0),
      previous_modes_(modes_),
      workspaces_(model.num_blocks()),
      contexts_(model.num_blocks(), Context(nullptr, nullptr)) {
  for (int leaf = 0; leaf < model.num_blocks(); ++leaf) {
    blocks_.push_back(&model.block(leaf));
    MakeContext(leaf);
  }
  buffers_->signals = signals_.data();
  buffers_->discrete = discrete_.data();
  buffers_->modes = modes_.data();
  buffers_->previous_modes = previous_modes_.data();
  buffers_->continuous = x0_.data();
}

RunState::RunState(RunState&&) noexcept = default;
RunState& RunState::operator=(RunState&&) noexcept = default;
RunState::~RunState() = default;

void RunState::Reset() {
  std::copy(xd0_.begin(), xd0_.end(), discrete_.begin());
  std::fill(modes_.begin(), modes_.end(), 0.0);
  std::fill(previous_modes_.begin(), previous_modes_.end(), 0.0);
  std::fill(signals_.begin(), signals_.end(), 0.0);
  for (int leaf : workspace_leaves_) workspaces_[leaf]->Reset();
  buffers_->time = 0;
  buffers_->continuous = x0_.data();
}

const Parameters* RunState::parameters(int leaf) const {
  if (tuned_[leaf]) return &tuned_parameters_[leaf];
  const BlockRecipe* recipe = model_->recipe(leaf);
  return recipe ? &recipe->parameters : nullptr;
}

void RunState::SetParameter(const std::string& block, const std::string& parameter,
                            const ParameterValue& value) {
  const int leaf = model_->FindBlock(block);
  const std::string where = "block '" + block + "'";
  if (leaf < 0) {
    throw ParameterError(parameter, "no block '" + block + "' in '" + model_->name() +
                                        "' (write its full name, such as 'ctrl/eso')");
  }
  const BlockRecipe* recipe = model_->recipe(leaf);
  if (!recipe) {
    throw ParameterError(parameter, where + " was built without the registry; its parameters " +
                                        "cannot change from run to run");
  }
  const BlockType& type = *recipe->type;
  const ParameterSpec* spec = nullptr;
  try {
    spec = &type.Parameter(parameter);
  } catch (const ParameterError& e) {
    throw ParameterError(parameter, where + ": " + e.message());
  }
  if (!spec->tunable) {
    throw ParameterError(parameter, where + ": parameter '" + parameter + "' of " + type.name +
                                        " is structural; changing it needs a new compile");
  }
  Parameters given = *parameters(leaf);
  given.Set(parameter, value);
  Parameters complete;
  std::unique_ptr<Block> rebuilt;
  try {
    complete = BlockRegistry::Complete(type, given);
    rebuilt = type.make(complete);
  } catch (const ParameterError& e) {
    throw ParameterError(e.parameter(), where + ": " + e.message());
  }
  if (!SameShape(model_->block(leaf), *rebuilt)) {
    throw ParameterError(parameter, where + ": parameter '" + parameter + "' = " + ToString(value) +
                                        " changes the block's ports or " +
                                        "states; that needs a new compile");
  }
  Install(leaf, std::move(rebuilt), std::move(complete));
}

void RunState::ClearParameters() {
  for (int leaf = 0; leaf < model_->num_blocks(); ++leaf) {
    if (!tuned_[leaf]) continue;
    tuned_[leaf].reset();
    tuned_parameters_[leaf] = {};
    blocks_[leaf] = &model_->block(leaf);
    MakeContext(leaf);
  }
  x0_ = model_->continuous_initial_state();
  xd0_ = model_->discrete_initial_state();
  buffers_->continuous = x0_.data();
}

void RunState::Install(int leaf, std::unique_ptr<Block> block, Parameters parameters) {
  const BlockSlots& slots = model_->slots(leaf);
  const Eigen::VectorXd& x0 = block->continuous_initial_state();
  std::copy(x0.data(), x0.data() + x0.size(), x0_.begin() + slots.continuous_offset);
  const Eigen::VectorXd& xd0 = block->discrete_initial_state();
  std::copy(xd0.data(), xd0.data() + xd0.size(), xd0_.begin() + slots.discrete_offset);
  blocks_[leaf] = block.get();
  tuned_[leaf] = std::move(block);
  tuned_parameters_[leaf] = std::move(parameters);
  MakeContext(leaf);
}

void RunState::MakeContext(int leaf) {
  workspaces_[leaf] = blocks_[leaf]->MakeWorkspace();
  contexts_[leaf] = Context(buffers_.get(), &model_->slots(leaf), workspaces_[leaf].get());
  workspace_leaves_.clear();
  for (int i = 0; i < model_->num_blocks(); ++i) {
    if (workspaces_[i]) workspace_leaves_.push_back(i);
  }
}

}  // namespace blocksim
