#include "apps/diagram_graph.h"

#include <map>

#include "apps/feedback_wires.h"
#include "apps/key_parameters.h"
#include "core/base/errors.h"

namespace blocksim {
namespace {

using BlockEntry = Diagram::BlockEntry;

// The loader's origins are "file:line:column"; a subsystem keeps no other trace of its file.
std::string FileOf(const Origin& origin) {
  std::string where = origin.where;
  for (int part = 0; part < 2; ++part) {
    const size_t colon = where.rfind(':');
    if (colon == std::string::npos) return origin.where;
    where.resize(colon);
  }
  return where;
}

// The model file a subsystem was read from: where its first element was written, or its name
// for a subsystem built in C++ (no origins).
std::string ModelFile(const Diagram& subsystem) {
  std::vector<const Origin*> origins;
  for (const auto& port : subsystem.inports()) origins.push_back(&port.origin);
  for (const auto& port : subsystem.outports()) origins.push_back(&port.origin);
  for (const auto& block : subsystem.blocks()) origins.push_back(&block.origin);
  for (const Origin* origin : origins) {
    if (!origin->where.empty()) return FileOf(*origin);
  }
  return subsystem.name();
}

const BlockEntry* FindBlock(const Diagram& diagram, const std::string& name) {
  for (const BlockEntry& entry : diagram.blocks()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

// The width of the signal at `from`, looking through subsystem outports to the block that drives
// them; 0 when it is not known inside `diagram` (a subsystem's own inport, an unknown name).
int SourceWidth(const Diagram& diagram, const std::string& from) {
  const size_t dot = from.rfind('.');
  if (dot == std::string::npos) return 0;
  const BlockEntry* entry = FindBlock(diagram, from.substr(0, dot));
  if (!entry) return 0;
  const std::string port = from.substr(dot + 1);
  if (entry->block) {
    const int index = entry->block->FindOutput(port);
    return index < 0 ? 0 : entry->block->output_port(index).width;
  }
  for (const Diagram::Connection& inside : entry->subsystem->connections()) {
    if (inside.to == port) return SourceWidth(*entry->subsystem, inside.from);
  }
  return 0;
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

class GraphBuilder {
 public:
  GraphBuilder(const LoadedDiagram& loaded, const BlockRegistry& registry) : registry_(registry) {
    for (const BlockInstance& instance : loaded.blocks) instances_[instance.full_name] = &instance;
    graph_.title = loaded.name + " (" + loaded.path + ")";
  }

  DiagramGraph Build(const Diagram& diagram, int depth) {
    AddLevel(diagram, "", -1, depth);
    return std::move(graph_);
  }

 private:
  struct End {
    int node;
    int port;
  };

  // `prefix` is the enclosing subsystem's full name and '/', empty at the top.
  void AddLevel(const Diagram& diagram, const std::string& prefix, int cluster, int levels_left) {
    for (const BlockEntry& entry : diagram.blocks()) {
      const std::string full_name = prefix + entry.name;
      if (entry.block) {
        AddNode(Leaf(entry, full_name, cluster));
      } else if (levels_left > 0) {
        Open(*entry.subsystem, entry.name, full_name, cluster, levels_left - 1);
      } else {
        AddNode(Closed(*entry.subsystem, entry.name, full_name, cluster));
      }
    }
    const std::vector<bool> feedback = FeedbackWires(diagram);
    for (size_t i = 0; i < diagram.connections().size(); ++i) {
      const Diagram::Connection& connection = diagram.connections()[i];
      const End from = Resolve(diagram, prefix, connection, connection.from, true);
      const End to = Resolve(diagram, prefix, connection, connection.to, false);
      const int width = SourceWidth(diagram, connection.from);
      graph_.edges.push_back({.from_node = from.node,
                              .from_port = from.port,
                              .to_node = to.node,
                              .to_port = to.port,
                              .label = width > 1 ? "[" + std::to_string(width) + "]" : "",
                              .feedback = feedback[i]});
    }
  }

  GraphNode Leaf(const BlockEntry& entry, const std::string& full_name, int cluster) const {
    GraphNode node = Box(GraphNode::Kind::kBlock, full_name, entry.name, cluster);
    node.type = entry.block->type();
    const auto instance = instances_.find(full_name);
    const BlockType* type = registry_.Find(node.type);
    if (instance != instances_.end() && type) {
      node.details = KeyParameters(instance->second->parameters, *type);
    }
    for (int i = 0; i < entry.block->num_inputs(); ++i) {
      node.inputs.push_back(entry.block->input_port(i).name);
    }
    for (int i = 0; i < entry.block->num_outputs(); ++i) {
      node.outputs.push_back(entry.block->output_port(i).name);
    }
    return node;
  }

  static GraphNode Closed(const Diagram& subsystem, const std::string& name,
                          const std::string& full_name, int cluster) {
    GraphNode node = Box(GraphNode::Kind::kSubsystem, full_name, name, cluster);
    node.type = ModelFile(subsystem);
    for (const auto& port : subsystem.inports()) node.inputs.push_back(port.name);
    for (const auto& port : subsystem.outports()) node.outputs.push_back(port.name);
    return node;
  }

  void Open(const Diagram& subsystem, const std::string& name, const std::string& full_name,
            int parent, int levels_left) {
    const int cluster = static_cast<int>(graph_.clusters.size());
    graph_.clusters.push_back(
        {.id = full_name, .name = name, .file = ModelFile(subsystem), .parent = parent});
    for (const auto& port : subsystem.inports()) {
      AddNode(Box(GraphNode::Kind::kInport, full_name + "." + port.name, port.name, cluster));
    }
    for (const auto& port : subsystem.outports()) {
      AddNode(Box(GraphNode::Kind::kOutport, full_name + "." + port.name, port.name, cluster));
    }
    AddLevel(subsystem, full_name + "/", cluster, levels_left);
  }

  static GraphNode Box(GraphNode::Kind kind, std::string id, std::string name, int cluster) {
    GraphNode node;
    node.kind = kind;
    node.id = std::move(id);
    node.name = std::move(name);
    node.cluster = cluster;
    return node;
  }

  void AddNode(GraphNode node) {
    node_index_[node.id] = static_cast<int>(graph_.nodes.size());
    graph_.nodes.push_back(std::move(node));
  }

  // A connection end in `diagram`: a block's port, an open subsystem's port node, or (a bare
  // name) one of the diagram's own port nodes.
  End Resolve(const Diagram& diagram, const std::string& prefix,
              const Diagram::Connection& connection, const std::string& reference,
              bool source) const {
    const size_t dot = reference.rfind('.');
    if (dot == std::string::npos) {
      // prefix ends in '/': "nleso/" and "r" make the port node "nleso.r".
      const std::string own_port = prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1);
      const GraphNode::Kind kind = source ? GraphNode::Kind::kInport : GraphNode::Kind::kOutport;
      const auto node = node_index_.find(own_port + "." + reference);
      if (own_port.empty() || node == node_index_.end() ||
          graph_.nodes[node->second].kind != kind) {
        throw Error(connection.origin,
                    "'" + reference + "' is no " + (source ? "inport" : "outport") + " of " +
                        (own_port.empty() ? "the diagram" : "'" + own_port + "'"));
      }
      return {node->second, -1};
    }
    const std::string block = reference.substr(0, dot);
    const std::string port = reference.substr(dot + 1);
    if (!FindBlock(diagram, block)) {
      throw Error(connection.origin, "no block named '" + block + "' for '" + reference + "'");
    }
    const auto box = node_index_.find(prefix + block);
    if (box != node_index_.end()) {
      const GraphNode& node = graph_.nodes[box->second];
      const int index = IndexOf(source ? node.outputs : node.inputs, port);
      if (index >= 0) return {box->second, index};
    } else if (const auto port_node = node_index_.find(prefix + reference);
               port_node != node_index_.end() &&
               graph_.nodes[port_node->second].kind ==
                   (source ? GraphNode::Kind::kOutport : GraphNode::Kind::kInport)) {
      return {port_node->second, -1};
    }
    throw Error(connection.origin, "'" + block + "' has no " + (source ? "output" : "input") +
                                       " named '" + port + "'");
  }

  const BlockRegistry& registry_;
  std::map<std::string, const BlockInstance*> instances_;
  std::map<std::string, int> node_index_;
  DiagramGraph graph_;
};

}  // namespace

DiagramGraph BuildDiagramGraph(const LoadedFile& file, const BlockRegistry& registry, int depth) {
  return GraphBuilder(file.loaded, registry).Build(file.diagram, depth);
}

}  // namespace blocksim
