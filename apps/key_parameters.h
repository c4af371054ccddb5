#pragma once
// The few parameters worth printing in a block's box in `blocksim draw`: those the diagram sets
// to something other than the type's default, in the author's order, each short ("w0=35").

#include <string>
#include <vector>

#include "core/block_registry.h"
#include "core/parameters.h"

namespace blocksim {

// A value as a label shows it: numbers to 4 significant digits, integers whole, vectors of more
// than 4 elements cut short with "...", text unquoted.
std::string ShortValue(const ParameterValue& value, ParameterKind kind);

// At most `limit` "name=value" lines for the parameters of `given` that differ from the defaults
// of `type`; when more differ, a last line "+N more" says how many were left out.
std::vector<std::string> KeyParameters(const Parameters& given, const BlockType& type,
                                       int limit = 3);

}  // namespace blocksim
