#pragma once
// Han's time-optimal synthesis function fhan (J. Han, "From PID to active disturbance rejection
// control", IEEE Trans. Ind. Electron. 56(3), 2009, eq. (2)). It is the acceleration, bounded by
// r, that drives the double integrator (x1, x2) to the origin in the least time when the motion
// is sampled with period h:
//
//   d  = r h^2,   a0 = h x2,   y = x1 + a0,   a1 = sqrt(d (d + 8 |y|))
//   a2 = a0 + sgn(y) (a1 - d) / 2
//   a  = a0 + y                      for |y| <= d
//        a2                          for |y| >  d
//   fhan = -r a / d                  for |a| <= d
//          -r sgn(a)                 for |a| >  d
//
// fhan is continuous (the branches meet at |y| = d and |a| = d), so a block using it needs no
// zero crossing.

namespace blocksim {

// Requires r > 0 and h > 0.
double Fhan(double x1, double x2, double r, double h);

}  // namespace blocksim
