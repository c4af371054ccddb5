#include "blocks/discrete/reset_trigger.h"

namespace blocksim {

ResetTrigger ToResetTrigger(const std::string& reset) {
  if (reset == "rising") return ResetTrigger::kRising;
  if (reset == "level") return ResetTrigger::kLevel;
  return ResetTrigger::kNone;
}

ParameterRule ResetTriggers() { return OneOf({"none", "rising", "level"}); }

bool ResetFires(ResetTrigger trigger, double previous, double now) {
  switch (trigger) {
    case ResetTrigger::kRising:
      return previous <= 0 && now > 0;
    case ResetTrigger::kLevel:
      return now != 0;
    case ResetTrigger::kNone:
      break;
  }
  return false;
}

}  // namespace blocksim
