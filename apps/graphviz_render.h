#pragma once
// Draws a DiagramGraph with Graphviz: the layered layout `dot`, left to right, and its SVG or
// (cairo) PNG renderer.

#include <string>
#include <vector>

#include "apps/diagram_graph.h"

namespace blocksim {

// Writes `graph` to `path` as `format` ("svg" or "png"). Returns Graphviz's warnings, one per
// line; throws Error with Graphviz's messages when layout or rendering fails.
std::vector<std::string> RenderWithGraphviz(const DiagramGraph& graph, const std::string& format,
                                            const std::string& path);

}  // namespace blocksim
