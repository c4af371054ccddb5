#pragma once
// The parameters a PID controller has in either time domain (Pid, DiscretePid), their gains and
// the error signals, declared once. With reference r and measurement y:
//
//   e = r - y                 drives the integral
//   e_p = b r - y             drives the proportional part (set-point weight b)
//   e_d = c r - y             drives the filtered derivative (set-point weight c; c = 0 is
//                             derivative on measurement, c = 1 on error)
//
//   parallel form:  v = P e_p + I int e + D d/dt_N e_d
//   ideal form:     v = P (e_p + I int e + D d/dt_N e_d)
//   u = min(max(v, lower), upper)
//
// where d/dt_N is the derivative through the first-order filter N / (s + N). Anti-windup acts
// on the integral while u is limited: "back-calculation" adds Kb (u - v) to its integrand;
// "clamping" (conditional integration) stops it while the limit is active and e pushes further
// into it. With tracking "on", Kt (track - u) is added to the integrand, so that u follows the
// track input (a bumpless transfer from another controller).

#include <limits>
#include <string>
#include <vector>

#include "core/parameter_table.h"

namespace blocksim {

struct PidSettings {
  std::string form = "parallel";  // "parallel" or "ideal"
  double P = 1;                   // proportional gain
  double I = 0;                   // integral gain [1/s]
  double D = 0;                   // derivative gain [s]
  double N = 100;                 // derivative filter bandwidth [1/s]
  double b = 1;                   // set-point weight of the proportional part
  double c = 1;                   // set-point weight of the derivative part
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  std::string anti_windup = "none";  // "none", "back-calculation" or "clamping"
  double Kb = 1;                     // back-calculation gain [1/s]
  std::string tracking = "off";      // "on" adds the track input
  double Kt = 1;                     // tracking gain [1/s]
  // When the reset input restarts the integral: "none" (no input), or the trigger's choices of
  // each time domain (Pid: rising, falling, either; DiscretePid: rising, level).
  std::string reset = "none";
};

enum class AntiWindup { kNone, kBackCalculation, kClamping };

// The gains of the parallel form that `settings` stands for (ideal: I and D times P), and the
// settings' choices, checked across parameters (lower below upper).
struct PidLaw {
  double kp;
  double ki;
  double kd;
  double n;
  double b;
  double c;
  double lower;
  double upper;
  AntiWindup anti_windup;
  double kb;
  bool tracking;
  double kt;

  // `settings` obeys the table of block type `type`, whose errors name it.
  static PidLaw From(const std::string& type, const PidSettings& settings);

  double Limit(double v) const { return v > upper ? upper : (v < lower ? lower : v); }
  // Whether clamping holds the integral: a limit is active (`side` +1 at upper, -1 at lower, 0
  // at neither) and the integrand Ki e (or its sign) pushes further into it.
  bool Clamps(double side, double integrand) const {
    return anti_windup == AntiWindup::kClamping && side * integrand > 0;
  }
  // The anti-windup and tracking terms of the integrand.
  double Correction(double v, double limited, double track) const {
    return (anti_windup == AntiWindup::kBackCalculation ? kb * (limited - v) : 0) +
           (tracking ? kt * (track - limited) : 0);
  }
};

// The fields of the PID's table, for a settings struct derived from PidSettings.
template <class Settings>
std::vector<ParameterField<Settings>> PidFields() {
  using S = PidSettings;
  return {Field<Settings>("form", &S::form, "", "parallel (gains apart) or ideal (P times all)")
              .Rule(OneOf({"parallel", "ideal"})),
          Field<Settings>("P", &S::P, "", "proportional gain"),
          Field<Settings>("I", &S::I, "1/s", "integral gain"),
          Field<Settings>("D", &S::D, "s", "derivative gain"),
          Field<Settings>("N", &S::N, "1/s", "bandwidth of the derivative filter N / (s + N)")
              .Rule(Positive()),
          Field<Settings>("b", &S::b, "", "set-point weight of the proportional part"),
          Field<Settings>("c", &S::c, "", "set-point weight of the derivative (0: on measurement)"),
          Field<Settings>("lower", &S::lower, "", "lower output limit, below upper (may be -inf)")
              .Rule(NotNan()),
          Field<Settings>("upper", &S::upper, "", "upper output limit, above lower (may be inf)")
              .Rule(NotNan()),
          Field<Settings>("anti_windup", &S::anti_windup, "",
                          "none, back-calculation (gain Kb) or clamping (conditional integration)")
              .Rule(OneOf({"none", "back-calculation", "clamping"})),
          Field<Settings>("Kb", &S::Kb, "1/s", "back-calculation gain").Rule(NonNegative()),
          Field<Settings>("tracking", &S::tracking, "", "on adds the track input (gain Kt)")
              .Rule(OneOf({"off", "on"}))
              .Structural(),
          Field<Settings>("Kt", &S::Kt, "1/s", "tracking gain").Rule(NonNegative())};
}

}  // namespace blocksim
