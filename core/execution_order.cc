#include "core/execution_order.h"

#include <algorithm>
#include <string>

#include "core/base/errors.h"

namespace blocksim {
namespace {

// Edge: source output node -> dependent output node, labelled with the input it goes through.
struct Edge {
  int to;
  int leaf;
  int input;
};

class Sorter {
 public:
  Sorter(const FlatDiagram& flat, const std::vector<std::vector<LeafOutput>>& sources)
      : flat_(flat) {
    int nodes = 0;
    for (const FlatLeaf& leaf : flat.leaves) {
      first_node_.push_back(nodes);
      for (int port = 0; port < leaf.block->num_outputs(); ++port) {
        node_port_.push_back({static_cast<int>(first_node_.size()) - 1, port});
      }
      nodes += leaf.block->num_outputs();
    }
    edges_.resize(nodes);
    for (size_t leaf = 0; leaf < sources.size(); ++leaf) {
      const Block& block = *flat.leaves[leaf].block;
      for (size_t input = 0; input < sources[leaf].size(); ++input) {
        const LeafOutput& source = sources[leaf][input];
        for (int port = 0; port < block.num_outputs(); ++port) {
          if (block.output_port(port).feedthrough.DependsOn(static_cast<int>(input))) {
            edges_[first_node_[source.leaf] + source.port].push_back(
                {first_node_[leaf] + port, static_cast<int>(leaf), static_cast<int>(input)});
          }
        }
      }
    }
  }

  std::vector<LeafOutput> Sort() const {
    // Depth-first post-order, iterative so deep chains cannot overflow the stack.
    enum Mark { kNew, kOpen, kDone };
    const int nodes = static_cast<int>(edges_.size());
    std::vector<Mark> mark(nodes, kNew);
    std::vector<int> post_order;
    for (int root = 0; root < nodes; ++root) {
      if (mark[root] != kNew) continue;
      std::vector<std::pair<int, size_t>> stack{{root, 0}};
      mark[root] = kOpen;
      while (!stack.empty()) {
        auto& [node, next] = stack.back();
        if (next < edges_[node].size()) {
          const Edge& edge = edges_[node][next++];
          if (mark[edge.to] == kOpen) ReportLoop(node, edge, stack);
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
    std::vector<LeafOutput> order;
    for (int node : post_order) order.push_back(node_port_[node]);
    return order;
  }

 private:
  std::string OutputName(int node) const {
    const LeafOutput& output = node_port_[node];
    const FlatLeaf& leaf = flat_.leaves[output.leaf];
    return leaf.name + "." + leaf.block->output_port(output.port).name;
  }
  std::string InputName(int leaf, int input) const {
    return flat_.leaves[leaf].name + "." + flat_.leaves[leaf].block->input_port(input).name;
  }

  [[noreturn]] void ReportLoop(int from, const Edge& closing,
                               const std::vector<std::pair<int, size_t>>& stack) const {
    // The cycle is the part of the DFS stack from `closing.to` to `from`, plus the closing edge.
    size_t start = 0;
    while (stack[start].first != closing.to) ++start;
    std::string cycle = OutputName(closing.to);
    for (size_t i = start; i < stack.size(); ++i) {
      const int node = stack[i].first;
      const Edge& edge = node == from ? closing : edges_[node][stack[i].second - 1];
      cycle += " -> " + InputName(edge.leaf, edge.input) + " -> " + OutputName(edge.to);
    }
    throw CompileError(flat_.leaves[node_port_[closing.to].leaf].origin,
                       "algebraic loop: " + cycle);
  }

  const FlatDiagram& flat_;
  std::vector<int> first_node_;        // node index of (leaf, port 0)
  std::vector<LeafOutput> node_port_;  // the output port of each node
  std::vector<std::vector<Edge>> edges_;
};

}  // namespace

std::vector<LeafOutput> ExecutionOrder(const FlatDiagram& flat,
                                       const std::vector<std::vector<LeafOutput>>& sources) {
  return Sorter(flat, sources).Sort();
}

}  // namespace blocksim
