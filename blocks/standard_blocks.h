#pragma once
// The registry of every block type blocksim ships, as the loader and the CLI see them.

#include "core/block_registry.h"

namespace blocksim {

// Registers the engine's primitives: sources, math, nonlinear and discrete blocks.
void RegisterPrimitiveBlocks(BlockRegistry& registry);
// Registers the ADRC library: plants, differentiators, observers, feedback laws, indices.
void RegisterAdrcBlocks(BlockRegistry& registry);

// A registry holding both.
const BlockRegistry& StandardBlocks();

}  // namespace blocksim
