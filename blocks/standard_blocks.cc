#include "blocks/standard_blocks.h"

namespace blocksim {

const BlockRegistry& StandardBlocks() {
  static const BlockRegistry registry = [] {
    BlockRegistry r;
    RegisterPrimitiveBlocks(r);
    RegisterAdrcBlocks(r);
    return r;
  }();
  return registry;
}

}  // namespace blocksim
