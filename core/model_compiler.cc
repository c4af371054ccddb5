// Flattening and checking a Diagram into a CompiledModel: resolve every connection through
// subsystem boundaries to a leaf output, check names, widths and units, lay out the buffers, and
// sort output ports over direct-feedthrough edges (rejecting algebraic loops).

#include <algorithm>
#include <map>
#include <optional>

#include "core/compiled_model.h"
#include "core/base/errors.h"
#include "core/base/join_names.h"

namespace blocksim {
namespace {

// An output port of a leaf: where every signal comes from.
struct LeafOutput {
  int leaf = -1;
  int port = -1;
};

// A subsystem boundary port as a routing point: "ctrl" + "r".
struct BoundaryKey {
  std::string subsystem;  // full path of the subsystem ("" for the top level)
  std::string port;
  bool inport = true;
  auto operator<=>(const BoundaryKey&) const = default;
};

// What drives a leaf input or a boundary: a leaf output or another boundary.
struct Driver {
  std::optional<LeafOutput> leaf;
  std::optional<BoundaryKey> boundary;
  std::string text;  // the reference as written, for messages
  Origin origin;     // the <connect> that made it
};

std::string Join(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "/" + name;
}

std::string PortList(const Block& block, bool outputs) {
  std::string list;
  const int count = outputs ? block.num_outputs() : block.num_inputs();
  for (int i = 0; i < count; ++i) {
    list += (i ? ", " : "") + (outputs ? block.output_port(i).name : block.input_port(i).name);
  }
  return list.empty() ? "none" : list;
}

std::string BoundaryList(const std::vector<Diagram::Boundary>& ports) {
  return JoinNames(ports, &Diagram::Boundary::name);
}

}  // namespace

class ModelCompiler {
 public:
  CompiledModel Compile(Diagram diagram) {
    model_.name_ = diagram.name();
    Flatten(diagram, "");
    for (const auto& [diagram_path, entry] : pending_connections_) {
      AddConnection(*entry.first, diagram_path, entry.second);
    }
    ResolveInputs();
    LayOutStates();
    SortOutputs();
    ResolveAliases();
    model_.BindContexts();
    return std::move(model_);
  }

 private:
  void Flatten(Diagram& diagram, const std::string& path) {
    scopes_[path] = &diagram;
    for (Diagram::BlockEntry& entry : diagram.mutable_blocks()) {
      const std::string full_name = Join(path, entry.name);
      if (entry.subsystem) {
        subsystem_origin_[full_name] = entry.origin;
        Flatten(*entry.subsystem, full_name);
        continue;
      }
      CompiledModel::Leaf leaf;
      leaf.name = full_name;
      leaf.block = std::move(entry.block);
      leaf.origin = entry.origin;
      leaf_index_[full_name] = static_cast<int>(model_.leaves_.size());
      model_.leaves_.push_back(std::move(leaf));
    }
    for (const Diagram::Connection& connection : diagram.connections()) {
      pending_connections_.push_back({path, {&diagram, connection}});
    }
  }

  // Splits "block.port" at the last '.'; a bare name has an empty block.
  static std::pair<std::string, std::string> SplitReference(const std::string& reference) {
    const auto dot = reference.rfind('.');
    if (dot == std::string::npos) return {"", reference};
    return {reference.substr(0, dot), reference.substr(dot + 1)};
  }

  const Diagram* SubsystemAt(const std::string& full_name) const {
    const auto it = scopes_.find(full_name);
    return it == scopes_.end() ? nullptr : it->second;
  }

  static bool HasBoundary(const std::vector<Diagram::Boundary>& ports, const std::string& name) {
    return std::any_of(ports.begin(), ports.end(),
                       [&](const Diagram::Boundary& b) { return b.name == name; });
  }

  [[noreturn]] void Fail(const Origin& origin, const std::string& message) const {
    throw CompileError(origin, message);
  }

  // The source end of a connection written in the diagram at `path`.
  Driver ResolveSource(const Diagram& diagram, const std::string& path,
                       const Diagram::Connection& connection) {
    const auto [block_name, port] = SplitReference(connection.from);
    Driver driver{std::nullopt, std::nullopt, connection.from, connection.origin};
    const std::string where = "connection '" + connection.from + "' -> '" + connection.to + "'";
    if (block_name.empty()) {
      if (!HasBoundary(diagram.inports(), port)) {
        Fail(connection.origin, where + ": '" + port + "' is not a block port ('block.port') " +
                                    "nor an inport of '" + diagram.name() + "' (its inports: " +
                                    BoundaryList(diagram.inports()) + ")");
      }
      driver.boundary = BoundaryKey{path, port, true};
      return driver;
    }
    const std::string full_name = Join(path, block_name);
    if (const auto it = leaf_index_.find(full_name); it != leaf_index_.end()) {
      const Block& block = *model_.leaves_[it->second].block;
      const int index = block.FindOutput(port);
      if (index < 0) {
        Fail(connection.origin, where + ": block '" + full_name + "' (" + block.type() +
                                    ") has no output '" + port + "' (its outputs: " +
                                    PortList(block, true) + ")");
      }
      driver.leaf = LeafOutput{it->second, index};
      return driver;
    }
    if (const Diagram* subsystem = SubsystemAt(full_name)) {
      if (!HasBoundary(subsystem->outports(), port)) {
        Fail(connection.origin, where + ": subsystem '" + full_name + "' has no outport '" + port +
                                    "' (its outports: " + BoundaryList(subsystem->outports()) +
                                    ")");
      }
      driver.boundary = BoundaryKey{full_name, port, false};
      return driver;
    }
    Fail(connection.origin, where + ": no block '" + block_name + "' in '" + diagram.name() + "'");
  }

  void AddConnection(const Diagram& diagram, const std::string& path,
                     const Diagram::Connection& connection) {
    Driver driver = ResolveSource(diagram, path, connection);
    const auto [block_name, port] = SplitReference(connection.to);
    const std::string where = "connection '" + connection.from + "' -> '" + connection.to + "'";
    if (block_name.empty()) {
      if (!HasBoundary(diagram.outports(), port)) {
        Fail(connection.origin, where + ": '" + port + "' is not a block port ('block.port') " +
                                    "nor an outport of '" + diagram.name() + "' (its outports: " +
                                    BoundaryList(diagram.outports()) + ")");
      }
      Drive(BoundaryKey{path, port, false}, std::move(driver), connection.to);
      return;
    }
    const std::string full_name = Join(path, block_name);
    if (const auto it = leaf_index_.find(full_name); it != leaf_index_.end()) {
      const Block& block = *model_.leaves_[it->second].block;
      const int index = block.FindInput(port);
      if (index < 0) {
        Fail(connection.origin, where + ": block '" + full_name + "' (" + block.type() +
                                    ") has no input '" + port + "' (its inputs: " +
                                    PortList(block, false) + ")");
      }
      const auto [existing, inserted] =
          input_drivers_.try_emplace({it->second, index}, std::move(driver));
      if (!inserted) {
        Fail(connection.origin, "input '" + full_name + "." + port + "' is fed twice: by '" +
                                    existing->second.text + "' (" + existing->second.origin.where +
                                    ") and by '" + connection.from + "'");
      }
      return;
    }
    if (const Diagram* subsystem = SubsystemAt(full_name)) {
      if (!HasBoundary(subsystem->inports(), port)) {
        Fail(connection.origin, where + ": subsystem '" + full_name + "' has no inport '" + port +
                                    "' (its inports: " + BoundaryList(subsystem->inports()) + ")");
      }
      Drive(BoundaryKey{full_name, port, true}, std::move(driver), connection.to);
      return;
    }
    Fail(connection.origin, where + ": no block '" + block_name + "' in '" + diagram.name() + "'");
  }

  void Drive(const BoundaryKey& key, Driver driver, const std::string& written) {
    auto [it, inserted] = boundary_drivers_.try_emplace(key, driver);
    if (!inserted) {
      Fail(driver.origin, "'" + written + "' is fed twice: by '" + it->second.text + "' (" +
                              it->second.origin.where + ") and by '" + driver.text + "'");
    }
  }

  // Follows boundaries until a leaf output; `hops` guards against a boundary that feeds itself.
  LeafOutput Follow(const Driver& driver, const std::string& consumer) const {
    const Driver* current = &driver;
    for (size_t hops = 0; hops <= boundary_drivers_.size(); ++hops) {
      if (current->leaf) return *current->leaf;
      const BoundaryKey& key = *current->boundary;
      const auto it = boundary_drivers_.find(key);
      if (it == boundary_drivers_.end()) {
        const std::string kind = key.inport ? "inport" : "outport";
        const std::string owner = key.subsystem.empty() ? "the top-level diagram" :
                                                          "subsystem '" + key.subsystem + "'";
        const auto origin = subsystem_origin_.find(key.subsystem);
        Fail(origin == subsystem_origin_.end() ? current->origin : origin->second,
             kind + " '" + key.port + "' of " + owner + " is not connected (it feeds '" +
                 consumer + "')");
      }
      current = &it->second;
    }
    Fail(driver.origin, "'" + consumer + "' is fed by a loop of subsystem ports");
  }

  static bool UnitsMatch(const std::string& a, const std::string& b) {
    return a.empty() || b.empty() || a == b;
  }

  void ResolveInputs() {
    int offset = 0;
    for (CompiledModel::Leaf& leaf : model_.leaves_) {
      for (int port = 0; port < leaf.block->num_outputs(); ++port) {
        leaf.output_offset.push_back(offset);
        offset += leaf.block->output_port(port).width;
      }
    }
    model_.signals_.assign(offset, 0.0);
    for (int index = 0; index < model_.num_blocks(); ++index) {
      CompiledModel::Leaf& leaf = model_.leaves_[index];
      const Block& block = *leaf.block;
      for (int port = 0; port < block.num_inputs(); ++port) {
        const InputPort& input = block.input_port(port);
        const std::string consumer = leaf.name + "." + input.name;
        const auto it = input_drivers_.find({index, port});
        if (it == input_drivers_.end()) {
          Fail(leaf.origin, "input '" + consumer + "' of block '" + leaf.name + "' (" +
                                block.type() + ") is not connected");
        }
        const Driver& driver = it->second;
        const LeafOutput source = Follow(driver, consumer);
        const CompiledModel::Leaf& from = model_.leaves_[source.leaf];
        const OutputPort& output = from.block->output_port(source.port);
        const std::string producer = from.name + "." + output.name;
        if (output.width != input.width) {
          Fail(driver.origin, "width mismatch: '" + producer + "' has width " +
                                  std::to_string(output.width) + " but '" + consumer +
                                  "' has width " + std::to_string(input.width));
        }
        if (!UnitsMatch(output.unit, input.unit)) {
          Fail(driver.origin, "unit mismatch: '" + producer + "' is in '" + output.unit +
                                  "' but '" + consumer + "' expects '" + input.unit + "'");
        }
        leaf.slots.input_offset.push_back(from.output_offset[source.port]);
        leaf.slots.input_width.push_back(input.width);
        sources_.push_back({index, port, source});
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
    }
    model_.discrete_ = model_.xd0_;
    model_.discrete_next_ = model_.xd0_;
    model_.modes_.assign(modes, 0.0);
    model_.num_modes_ = modes;
  }

  // Topological order of output ports: an output that feeds through input i of its block comes
  // after the output driving i. A cycle is an algebraic loop, printed port by port.
  void SortOutputs() {
    std::vector<int> first_node;  // node index of (leaf, port 0)
    int nodes = 0;
    for (const CompiledModel::Leaf& leaf : model_.leaves_) {
      first_node.push_back(nodes);
      nodes += leaf.block->num_outputs();
    }
    // Edge: source output node -> dependent output node, labelled with the input it goes through.
    struct Edge {
      int to;
      int leaf;
      int input;
    };
    std::vector<std::vector<Edge>> edges(nodes);
    for (const auto& [leaf, input, source] : sources_) {
      const Block& block = *model_.leaves_[leaf].block;
      for (int port = 0; port < block.num_outputs(); ++port) {
        if (block.output_port(port).feedthrough.DependsOn(input)) {
          edges[first_node[source.leaf] + source.port].push_back(
              {first_node[leaf] + port, leaf, input});
        }
      }
    }
    std::vector<std::pair<int, int>> node_port(nodes);
    for (int leaf = 0; leaf < model_.num_blocks(); ++leaf) {
      for (int port = 0; port < model_.leaves_[leaf].block->num_outputs(); ++port) {
        node_port[first_node[leaf] + port] = {leaf, port};
      }
    }
    // Depth-first post-order, iterative so deep chains cannot overflow the stack.
    enum Mark { kNew, kOpen, kDone };
    std::vector<Mark> mark(nodes, kNew);
    std::vector<int> post_order;
    for (int root = 0; root < nodes; ++root) {
      if (mark[root] != kNew) continue;
      std::vector<std::pair<int, size_t>> stack{{root, 0}};
      mark[root] = kOpen;
      while (!stack.empty()) {
        auto& [node, next] = stack.back();
        if (next < edges[node].size()) {
          const Edge& edge = edges[node][next++];
          if (mark[edge.to] == kOpen) ReportLoop(node, edge, stack, edges, node_port);
          if (mark[edge.to] == kNew) {
            mark[edge.to] = kOpen;
            stack.push_back({edge.to, 0});
          }
        } else {
          mark[node] = kDone;
          post_order.push_back(node);
          stack.pop_back();
        }
      }
    }
    std::reverse(post_order.begin(), post_order.end());
    for (int node : post_order) {
      const auto [leaf, port] = node_port[node];
      model_.order_.push_back(
          {leaf, port, model_.leaves_[leaf].block->output_port(port).width});
    }
  }

  template <class Edge>
  [[noreturn]] void ReportLoop(int from, const Edge& closing,
                               const std::vector<std::pair<int, size_t>>& stack,
                               const std::vector<std::vector<Edge>>& edges,
                               const std::vector<std::pair<int, int>>& node_port) const {
    // The cycle is the part of the DFS stack from `closing.to` to `from`, plus the closing edge.
    auto output_name = [&](int node) {
      const auto [leaf, port] = node_port[node];
      return model_.leaves_[leaf].name + "." +
             model_.leaves_[leaf].block->output_port(port).name;
    };
    auto input_name = [&](int leaf, int input) {
      return model_.leaves_[leaf].name + "." + model_.leaves_[leaf].block->input_port(input).name;
    };
    size_t start = 0;
    while (stack[start].first != closing.to) ++start;
    std::string cycle = output_name(closing.to);
    for (size_t i = start; i < stack.size(); ++i) {
      const int node = stack[i].first;
      const Edge& edge = node == from ? closing : edges[node][stack[i].second - 1];
      cycle += " -> " + input_name(edge.leaf, edge.input) + " -> " + output_name(edge.to);
    }
    Fail(model_.leaves_[node_port[closing.to].first].origin, "algebraic loop: " + cycle);
  }

  void ResolveAliases() {
    for (const auto& [key, driver] : boundary_drivers_) {
      if (key.inport || key.subsystem.empty()) continue;
      const LeafOutput source = Follow(driver, key.subsystem + "." + key.port);
      model_.aliases_.push_back({key.subsystem + "." + key.port, model_.SlotOf(source.leaf,
                                                                               source.port)});
    }
  }

  CompiledModel model_;
  std::map<std::string, const Diagram*> scopes_;
  std::map<std::string, int> leaf_index_;
  std::map<std::string, Origin> subsystem_origin_;
  std::vector<std::pair<std::string, std::pair<const Diagram*, Diagram::Connection>>>
      pending_connections_;
  std::map<std::pair<int, int>, Driver> input_drivers_;  // (leaf, input) -> its one driver
  std::map<BoundaryKey, Driver> boundary_drivers_;
  struct Source {
    int leaf;
    int input;
    LeafOutput source;
  };
  std::vector<Source> sources_;
};

CompiledModel CompiledModel::Compile(Diagram diagram) {
  return ModelCompiler().Compile(std::move(diagram));
}

}  // namespace blocksim
