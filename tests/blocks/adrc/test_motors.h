#pragma once
// Motor settings for the plant tests: the paper's constants and settings built from constants
// (the settings derive from PmdcConstants, so designated initialisers cannot name them).

#include "blocks/plants/pmdc_motor.h"
#include "blocks/plants/pmdc_motor_brunovsky.h"

namespace blocksim::testing {

// The paper's motor (Section 6), as models/pmdc_drive.xml sets it.
inline PmdcConstants PaperMotor() {
  return {.R = 0.1557, .L = 0.82, .Kb = 1.185, .Kt = 1.1882, .J = 0.2752, .b = 0.3922, .N = 3};
}

// Constants `c` with Coulomb friction `Fc`, x3 relative to c's own b0 = Kt / (L J N).
inline PmdcMotorSettings MotorSettings(const PmdcConstants& c, double Fc) {
  PmdcMotorSettings s;
  static_cast<PmdcConstants&>(s) = c;
  s.Fc = Fc;
  s.b0 = c.InputGain();
  return s;
}

inline PmdcMotorBrunovskySettings BrunovskySettings(const PmdcConstants& c) {
  PmdcMotorBrunovskySettings s;
  static_cast<PmdcConstants&>(s) = c;
  return s;
}

}  // namespace blocksim::testing
