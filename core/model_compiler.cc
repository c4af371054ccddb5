// Compiling a Diagram into a CompiledModel: flatten it, resolve and check its connections
// (connection_resolver.h), order its output ports (execution_order.h), lay out the buffers, and
// split it into the parts no signal joins.

#include <algorithm>
#include <numeric>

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
      (read[output.leaf][output.port] ? model_.whole_.order : model_.unread_order_)
          .push_back({output.leaf, output.port, leaf.output_offset[output.port],
                      leaf.block->output_port(output.port).width});
    }
    SplitParts(connections.sources);
    JoinStateSpans(model_.whole_);
    for (CompiledModel::Scope& part : model_.parts_) JoinStateSpans(part);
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
      model_.whole_.leaves.push_back(index);
      if (block.continuous_state_size() > 0) model_.whole_.stateful_leaves.push_back(index);
      if (block.discrete_state_size() > 0) model_.sampled_leaves_.push_back(index);
      if (block.num_zero_crossings() > 0) model_.whole_.crossing_leaves.push_back(index);
      if (block.NextTimeEvent(-kNever) != kNever) model_.timed_leaves_.push_back(index);
      if (block.has_state_reset()) model_.reset_leaves_.push_back(index);
    }
    model_.num_modes_ = modes;
    model_.whole_.functions.resize(modes);
    std::iota(model_.whole_.functions.begin(), model_.whole_.functions.end(), 0);
    model_.whole_.resets.resize(model_.reset_leaves_.size());
    std::iota(model_.whole_.resets.begin(), model_.whole_.resets.end(), 0);
  }

  // A block without inputs or continuous states depends on time alone (and on its discrete
  // states and modes, which change where the whole model settles): it joins none of the parts
  // that read it, and its zero-crossing functions (a Step's switch) belong to no part.
  static bool DependsOnTimeAlone(const Block& block) {
    return block.num_inputs() == 0 && block.continuous_state_size() == 0 &&
           !block.has_state_reset();
  }

  // The parts: the leaves joined by connections (union-find), each with the time-alone blocks
  // it reads, and each scope list filtered from the whole model's, in its order.
  void SplitParts(const std::vector<std::vector<LeafOutput>>& sources) {
    const int count = model_.num_blocks();
    std::vector<int> root(count);
    std::iota(root.begin(), root.end(), 0);
    auto find = [&](int leaf) {
      while (root[leaf] != leaf) leaf = root[leaf] = root[root[leaf]];
      return leaf;
    };
    std::vector<char> time_alone(count);
    for (int leaf = 0; leaf < count; ++leaf)
      time_alone[leaf] = DependsOnTimeAlone(model_.block(leaf));
    for (int leaf = 0; leaf < count; ++leaf) {
      for (const LeafOutput& source : sources[leaf]) {
        if (!time_alone[source.leaf]) root[find(source.leaf)] = find(leaf);
      }
    }
    std::vector<int> part_of(count, -1);
    int parts = 0;
    for (int leaf = 0; leaf < count; ++leaf) {
      if (time_alone[leaf]) continue;
      if (part_of[find(leaf)] < 0) part_of[find(leaf)] = parts++;
      part_of[leaf] = part_of[find(leaf)];
    }
    if (parts < 2) return;
    // Per leaf, the parts that evaluate it: its own, or each part that reads a time-alone block.
    std::vector<std::vector<int>> evaluated_by(count);
    for (int leaf = 0; leaf < count; ++leaf) {
      if (part_of[leaf] < 0) continue;
      evaluated_by[leaf] = {part_of[leaf]};
      for (const LeafOutput& source : sources[leaf]) {
        std::vector<int>& readers = evaluated_by[source.leaf];
        if (time_alone[source.leaf] &&
            std::find(readers.begin(), readers.end(), part_of[leaf]) == readers.end()) {
          readers.push_back(part_of[leaf]);
        }
      }
    }
    const CompiledModel::Scope& whole = model_.whole_;
    std::vector<CompiledModel::Scope>& scopes = model_.parts_;
    scopes.resize(parts);
    for (const CompiledModel::OutputStep& step : whole.order) {
      for (int p : evaluated_by[step.leaf]) scopes[p].order.push_back(step);
    }
    for (int leaf : whole.leaves) {
      for (int p : evaluated_by[leaf]) scopes[p].leaves.push_back(leaf);
    }
    for (int leaf : whole.stateful_leaves) scopes[part_of[leaf]].stateful_leaves.push_back(leaf);
    for (int leaf : whole.crossing_leaves) {
      if (time_alone[leaf]) continue;
      CompiledModel::Scope& part = scopes[part_of[leaf]];
      part.crossing_leaves.push_back(leaf);
      const CompiledModel::Leaf& entry = model_.leaves_[leaf];
      for (int k = 0; k < entry.block->num_zero_crossings(); ++k) {
        part.functions.push_back(entry.slots.mode_offset + k);
      }
    }
    for (size_t k = 0; k < model_.reset_leaves_.size(); ++k) {
      scopes[part_of[model_.reset_leaves_[k]]].resets.push_back(static_cast<int>(k));
    }
    model_.function_part_.assign(model_.num_modes_, -1);
    for (int p = 0; p < parts; ++p) {
      for (int function : model_.parts_[p].functions) model_.function_part_[function] = p;
    }
  }

  // The scope's continuous states as spans, one per run of adjacent stateful leaves.
  void JoinStateSpans(CompiledModel::Scope& scope) const {
    for (int leaf : scope.stateful_leaves) {
      const BlockSlots& slots = model_.slots(leaf);
      std::vector<StateSpan>& spans = scope.states;
      if (!spans.empty() && spans.back().offset + spans.back().size == slots.continuous_offset) {
        spans.back().size += slots.continuous_size;
      } else {
        spans.push_back({slots.continuous_offset, slots.continuous_size});
      }
    }
  }

  CompiledModel model_;
};

CompiledModel CompiledModel::Compile(Diagram diagram) {
  return ModelCompiler().Compile(std::move(diagram));
}

}  // namespace blocksim
