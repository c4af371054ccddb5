#include "blocks/math/reset_crossing.h"

namespace blocksim {

ResetCrossing::ResetCrossing(const std::string& direction)
    : rising_(direction == "rising" || direction == "either"),
      falling_(direction == "falling" || direction == "either") {}

ParameterRule ResetCrossing::Directions() { return OneOf({"none", "rising", "falling", "either"}); }

bool ResetCrossing::Fired(const Context& context, int crossing) const {
  const double before = context.previous_mode(crossing);
  const double now = context.mode(crossing);
  return (rising_ && before < 0 && now >= 0) || (falling_ && before > 0 && now <= 0);
}

}  // namespace blocksim
