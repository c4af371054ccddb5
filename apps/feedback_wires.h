#pragma once
// Which wires of a diagram level close a loop, so that `blocksim draw` can lay the rest out left
// to right (signal flow) and route these back: a controller before its plant, the measurement
// returning from the plant. A depth-first search from the level's inports and source blocks, in
// file order, marks each wire that reaches a block still on the search path. A subsystem counts
// as one block: its inside is a level of its own.

#include <vector>

#include "core/diagram.h"

namespace blocksim {

// One flag per connection of `diagram`, in order.
std::vector<bool> FeedbackWires(const Diagram& diagram);

}  // namespace blocksim
