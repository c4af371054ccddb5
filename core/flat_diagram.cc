#include "core/flat_diagram.h"

namespace blocksim {
namespace {

// Depth first in file order, iteratively.
void Collect(Diagram& root, FlatDiagram& flat) {
  struct Pending {
    Diagram* diagram;
    std::string path;
    size_t next = 0;
  };
  std::vector<Pending> stack{{&root, ""}};
  flat.scopes[""] = &root;
  while (!stack.empty()) {
    Pending& top = stack.back();
    if (top.next == top.diagram->blocks().size()) {
      flat.post_order.emplace_back(top.path, top.diagram);
      stack.pop_back();
      continue;
    }
    Diagram::BlockEntry& entry = top.diagram->mutable_blocks()[top.next++];
    const std::string full_name = JoinPath(top.path, entry.name);
    if (entry.subsystem) {
      flat.scopes[full_name] = entry.subsystem.get();
      flat.subsystem_origin[full_name] = entry.origin;
      stack.push_back({entry.subsystem.get(), full_name});
      continue;
    }
    flat.leaf_index[full_name] = static_cast<int>(flat.leaves.size());
    flat.leaves.push_back({full_name, entry.block.get(), entry.origin, &entry});
  }
}

}  // namespace

std::string JoinPath(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "/" + name;
}

FlatDiagram Flatten(Diagram& diagram) {
  FlatDiagram flat;
  Collect(diagram, flat);
  return flat;
}

}  // namespace blocksim
