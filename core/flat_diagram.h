#pragma once
// A diagram's leaves listed depth first in file order, with their full names ("ctrl/eso"), and
// the nested diagrams by their full path: the view that connection resolution and execution
// ordering work on. It refers into the Diagram, which must outlive it; nesting of any depth is
// walked without recursion.

#include <map>
#include <string>
#include <vector>

#include "core/block.h"
#include "core/diagram.h"

namespace blocksim {

struct FlatLeaf {
  std::string name;
  const Block* block;
  Origin origin;
  Diagram::BlockEntry* entry;  // where the leaf is held, for compilation to take it
};

// An output port of a leaf: where every signal comes from.
struct LeafOutput {
  int leaf = -1;
  int port = -1;
};

struct FlatDiagram {
  std::vector<FlatLeaf> leaves;
  std::map<std::string, int> leaf_index;           // by full name
  std::map<std::string, const Diagram*> scopes;    // "" is the top level
  std::map<std::string, Origin> subsystem_origin;  // by full path
  // Every diagram with its full path, each after the subsystems it holds.
  std::vector<std::pair<std::string, const Diagram*>> post_order;
};

FlatDiagram Flatten(Diagram& diagram);

// "ctrl" + "eso" -> "ctrl/eso"; a top-level name has no prefix.
std::string JoinPath(const std::string& prefix, const std::string& name);

}  // namespace blocksim
