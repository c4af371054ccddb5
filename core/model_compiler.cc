// Compiling a Diagram into a CompiledModel: flatten it, resolve and check its connections
// (connection_resolver.h), order its output ports (execution_order.h), and lay out the buffers.

#include "core/compiled_model.h"
#include "core/connection_resolver.h"
#include "core/execution_order.h"
#include "core/flat_diagram.h"

namespace blocksim {

class ModelCompiler {
 public:
  CompiledModel Compile(Diagram diagram) {
    const FlatDiagram flat = Flatten(diagram);
    const ResolvedConnections connections = ResolveConnections(flat);
    const std::vector<LeafOutput> order = ExecutionOrder(flat, connections.sources);
    model_.name_ = diagram.name();
    TakeLeaves(flat);
    LayOutSignals(connections.sources);
    LayOutStates();
    const std::vector<std::vector<char>> read = ReadPorts(connections.sources);
    for (const LeafOutput& output : order) {
      const CompiledModel::Leaf& leaf = model_.leaves_[output.leaf];
      (read[output.leaf][output.port] ? model_.order_ : model_.unread_order_)
          .push_back({output.leaf, output.port, leaf.output_offset[output.port],
                      leaf.block->output_port(output.port).width});
    }
    for (const auto& [name, output] : connections.outports) {
      model_.aliases_.emplace_back(name, model_.SlotOf(output.leaf, output.port));
    }
    return std::move(model_);
  }

 private:
  // Per leaf and output port: whether an input reads it.
  std::vector<std::vector<char>> ReadPorts(const std::vector<std::vector<LeafOutput>>& sources) {
    std::vector<std::vector<char>> read;
    for (const CompiledModel::Leaf& leaf : model_.leaves_) {
      read.emplace_back(leaf.block->num_outputs(), 0);
    }
    for (const std::vector<LeafOutput>& inputs : sources) {
      for (const LeafOutput& source : inputs) read[source.leaf][source.port] = 1;
    }
    return read;
  }

  void TakeLeaves(const FlatDiagram& flat) {
    for (const FlatLeaf& leaf : flat.leaves) {
      model_.leaves_.push_back({leaf.name,
                                std::move(leaf.entry->block),
                                std::move(leaf.entry->recipe),
                                leaf.origin,
                                {},
                                {}});
    }
  }

  void LayOutSignals(const std::vector<std::vector<LeafOutput>>& sources) {
    int offset = 0;
    for (CompiledModel::Leaf& leaf : model_.leaves_) {
      for (int port = 0; port < leaf.block->num_outputs(); ++port) {
        leaf.output_offset.push_back(offset);
        offset += leaf.block->output_port(port).width;
      }
    }
    model_.signal_size_ = offset;
    for (size_t index = 0; index < model_.leaves_.size(); ++index) {
      CompiledModel::Leaf& leaf = model_.leaves_[index];
      for (int port = 0; port < leaf.block->num_inputs(); ++port) {
        const LeafOutput& source = sources[index][port];
        leaf.slots.input_offset.push_back(model_.leaves_[source.leaf].output_offset[source.port]);
        leaf.slots.input_width.push_back(leaf.block->input_port(port).width);
      }
    }
  }

  void LayOutStates() {
    int x = 0, xd = 0, modes = 0;
    for (int index = 0; index < model_.num_blocks(); ++index) {
      CompiledModel::Leaf& leaf = model_.leaves_[index];
      const Block& block = *leaf.block;
      leaf.slots.continuous_offset = x;
      leaf.slots.continuous_size = block.continuous_state_size();
      leaf.slots.discrete_offset = xd;
      leaf.slots.discrete_size = block.discrete_state_size();
      leaf.slots.mode_offset = modes;
      const Eigen::VectorXd& x0 = block.continuous_initial_state();
      model_.x0_.insert(model_.x0_.end(), x0.data(), x0.data() + x0.size());
      const Eigen::VectorXd& xd0 = block.discrete_initial_state();
      model_.xd0_.insert(model_.xd0_.end(), xd0.data(), xd0.data() + xd0.size());
      x += block.continuous_state_size();
      xd += block.discrete_state_size();
      modes += block.num_zero_crossings();
      if (block.continuous_state_size() > 0) model_.stateful_leaves_.push_back(index);
      if (block.discrete_state_size() > 0) model_.sampled_leaves_.push_back(index);
      if (block.num_zero_crossings() > 0) model_.crossing_leaves_.push_back(index);
      if (block.NextTimeEvent(-kNever) != kNever) model_.timed_leaves_.push_back(index);
      if (block.has_state_reset()) model_.reset_leaves_.push_back(index);
    }
    model_.num_modes_ = modes;
  }

  CompiledModel model_;
};

CompiledModel CompiledModel::Compile(Diagram diagram) {
  return ModelCompiler().Compile(std::move(diagram));
}

}  // namespace blocksim
