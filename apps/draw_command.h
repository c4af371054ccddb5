#pragma once
// `blocksim draw FILE -o diagram.svg|png [--depth N]`: a picture of the block diagram itself,
// laid out by Graphviz.

#include <ostream>
#include <string>

#include "apps/diagram_graph.h"
#include "core/block_registry.h"

namespace blocksim {

struct DrawOptions {
  std::string file;
  std::string output;  // the extension, .svg or .png, picks the format
  int depth = kAllLevels;
};

// Returns 0, or 1 when the diagram cannot be loaded or the image not written; writes nothing
// then. Graphviz's warnings go to `err`.
int DrawCommand(const DrawOptions& options, const BlockRegistry& registry, std::ostream& out,
                std::ostream& err);

}  // namespace blocksim
