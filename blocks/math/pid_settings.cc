#include "blocks/math/pid_settings.h"

#include "core/base/numbers.h"

namespace blocksim {

PidLaw PidLaw::From(const std::string& type, const PidSettings& s) {
  if (!(s.lower < s.upper)) {
    FailParameter(type, "lower",
                  "must be below upper, got lower = " + FormatNumber(s.lower) +
                      " and upper = " + FormatNumber(s.upper));
  }
  const double scale = s.form == "ideal" ? s.P : 1;
  const AntiWindup anti_windup = s.anti_windup == "back-calculation" ? AntiWindup::kBackCalculation
                                 : s.anti_windup == "clamping"       ? AntiWindup::kClamping
                                                                     : AntiWindup::kNone;
  return {s.P,         scale * s.I, scale * s.D,        s.N, s.b, s.c, s.lower, s.upper,
          anti_windup, s.Kb,        s.tracking == "on", s.Kt};
}

}  // namespace blocksim
