#pragma once
// The block reference, generated from the registry: the listing of `blocksim blocks`, one block's
// description (summary, equations, ports, states, zero crossings, parameters with their rules,
// example), and the whole of docs/blocks.md, grouped by category. Ports and states are read from
// a block built with its example parameters, so the reference cannot drift from the code.

#include <string>

#include "core/block_registry.h"

namespace blocksim {

enum class DocStyle { kText, kMarkdown };

// One line per type: name, category, summary; in category order.
std::string ListBlockTypes(const BlockRegistry& registry);

// One block type, as a terminal text or as a markdown section.
std::string DescribeBlockType(const BlockType& type, DocStyle style);

// docs/blocks.md.
std::string BlocksMarkdown(const BlockRegistry& registry);

}  // namespace blocksim
