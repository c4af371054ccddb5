#pragma once
// When a sampled block's reset input resets its state, judged at each sample hit from the reset
// signal's value at this hit and at the previous one:
//
//   none     never (the block has no reset input)
//   rising   the signal went from <= 0 to > 0 between the two samples
//   level    the signal is nonzero at this sample

#include <string>

#include "core/parameter_rule.h"

namespace blocksim {

enum class ResetTrigger { kNone, kRising, kLevel };

// The trigger a reset parameter names; the parameter's value obeys ResetTriggers().
ResetTrigger ToResetTrigger(const std::string& reset);

// The parameter rule of a reset parameter: one of "none", "rising", "level".
ParameterRule ResetTriggers();

bool ResetFires(ResetTrigger trigger, double previous, double now);

}  // namespace blocksim
