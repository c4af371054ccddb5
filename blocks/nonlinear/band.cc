#include "blocks/nonlinear/band.h"

#include "core/base/numbers.h"
#include "core/parameter_rule.h"

namespace blocksim {

BandBlock::BandBlock(std::string type, double lower, double upper, int width)
    : Block(std::move(type)), lower_(lower), upper_(upper) {
  if (!(lower_ < upper_)) {
    FailParameter(this->type(), "lower",
                  "must be below upper, got lower = " + FormatNumber(lower_) +
                      " and upper = " + FormatNumber(upper_));
  }
  u_ = DeclareInput("u", width);
  DeclareOutput("y", width, "", Feedthrough::All());
  DeclareZeroCrossings(2 * width);
}

void BandBlock::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  CalcBandCrossings(context.input(u_), lower_, upper_, functions);
}

}  // namespace blocksim
