#pragma once
// What `blocksim draw` pictures, as plain data: the boxes, their ports, the wires and the open
// subsystems of a loaded diagram, independent of Graphviz (graphviz_render.h draws it).
//
// A subsystem within the requested depth is open: a cluster holding its blocks, with one small
// node per inport and outport where the wires from outside meet the wires inside. Deeper
// subsystems are closed: one box with the subsystem's ports. Every connection of the drawn levels
// is one edge.

#include <climits>
#include <string>
#include <vector>

#include "core/block_registry.h"
#include "core/loader/loaded_diagram.h"

namespace blocksim {

inline constexpr int kAllLevels = INT_MAX;

struct GraphNode {
  enum class Kind { kBlock, kSubsystem, kInport, kOutport };
  Kind kind = Kind::kBlock;
  // Unique in the graph: a block's full name ("nleso/eso"); an open subsystem's port as the
  // enclosing diagram refers to it ("nleso.r"), which no block name can be.
  std::string id;
  std::string name;                  // "eso", or the port's name
  std::string type;                  // "Nleso"; a closed subsystem's model file
  std::vector<std::string> details;  // key parameters
  std::vector<std::string> inputs;   // port names, top to bottom
  std::vector<std::string> outputs;
  int cluster = -1;  // the open subsystem it is drawn in (index in DiagramGraph::clusters), or -1
};

// An open subsystem.
struct GraphCluster {
  std::string id;    // the subsystem's full name
  std::string name;  // its instance name
  std::string file;  // its model file, as the loader found it
  int parent = -1;   // the enclosing cluster, or -1; always listed before its children
};

struct GraphEdge {
  int from_node = 0;
  int from_port = -1;  // index into the node's outputs; -1 for an inport node
  int to_node = 0;
  int to_port = -1;       // index into the node's inputs; -1 for an outport node
  std::string label;      // the signal's width when it is a vector ("[3]"), else empty
  bool feedback = false;  // closes a loop at its level (feedback_wires.h)
};

struct DiagramGraph {
  std::string title;  // the diagram's name and file
  std::vector<GraphNode> nodes;
  std::vector<GraphCluster> clusters;
  std::vector<GraphEdge> edges;
};

// Opens subsystems down to `depth` levels (0: every top-level subsystem is a closed box). Throws
// Error at the connection's origin for a wire to a block or port that does not exist.
DiagramGraph BuildDiagramGraph(const LoadedFile& file, const BlockRegistry& registry,
                               int depth = kAllLevels);

}  // namespace blocksim
