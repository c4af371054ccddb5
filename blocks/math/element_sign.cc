#include "blocks/math/element_sign.h"

namespace blocksim {

ElementSignBlock::ElementSignBlock(std::string type, int width) : Block(std::move(type)) {
  u_ = DeclareInput("u", width);
  DeclareOutput("y", width, "", Feedthrough::All());
  DeclareZeroCrossings(width);
}

void ElementSignBlock::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions = context.input(u_);
}

}  // namespace blocksim
