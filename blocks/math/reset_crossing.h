#pragma once
// The reset input of a continuous block (Integrator, Pid). The trigger r is one of the block's
// zero crossings, g = r, and the block's reset map (core/block.h, CalcStateReset) jumps its state
// at the event where that crossing's mode passed zero in the chosen direction:
//
//   rising   from below zero to zero or above
//   falling  from above zero to zero or below
//   either   both
//
// The engine locates the crossing, so the jump lands on it and the solver restarts from it.
// Sampled blocks judge their reset at sample hits instead (blocks/discrete/reset_trigger.h).

#include <string>

#include "core/context.h"
#include "core/parameter_rule.h"

namespace blocksim {

class ResetCrossing {
 public:
  // `direction` obeys Directions(); "none" never fires (the block has no reset input).
  explicit ResetCrossing(const std::string& direction);

  // The rule of a reset parameter: one of "none", "rising", "falling", "either".
  static ParameterRule Directions();

  bool enabled() const { return rising_ || falling_; }

  // Whether the trigger, the block's zero crossing `crossing`, fired at this event.
  bool Fired(const Context& context, int crossing) const;

 private:
  bool rising_;
  bool falling_;
};

}  // namespace blocksim
