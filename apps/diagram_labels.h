#pragma once
// Graphviz HTML-like labels for `blocksim draw`: a block is a table with its inputs down the left,
// its name, type and key parameters in the middle and its outputs down the right. Port cells are
// named (PORT="i0", "o0") so that edges attach to the port they connect.

#include <string>

#include "apps/diagram_graph.h"

namespace blocksim {

std::string InputPortId(int index);
std::string OutputPortId(int index);

// The label of a block or a closed subsystem, without the enclosing '<' '>'.
std::string NodeLabel(const GraphNode& node);

// An open subsystem's title: its instance name and model file.
std::string ClusterLabel(const GraphCluster& cluster);

// `text` with the characters HTML-like labels reserve written as entities.
std::string EscapeHtml(const std::string& text);

}  // namespace blocksim
